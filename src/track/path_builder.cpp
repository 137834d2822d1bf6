#include "track/path_builder.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/angles.hpp"
#include "core/error.hpp"
#include "track/inner_width_clip.hpp"
#include "track/planar_spline.hpp"
#include "track/polyline.hpp"
#include "track/text_input.hpp"

namespace codrive::track {
namespace {

constexpr double kRepeatedSample_m = 1e-3;           // consecutive samples closer than this repeat
constexpr double kArcLengthTolerance = 1e-7;    // |segment length / knot gap - 1| at the end
constexpr int kMaxArcLengthIterations = 30;
constexpr double kOutlierGapFactor = 50.0;      // gap / median gap that marks an outlier ...
constexpr double kOutlierGapFloor_m = 100.0;    // ... when also longer than this
constexpr double kMaxKnots = 4e5;               // length / resample spacing (100 km at 0.25 m)
// A hairpin turns by half a turn: an inner width beyond the radius along more of a bend than
// that is no local artefact of the centre line but widths that do not fit it (a circle narrower
// than the file's width), refused rather than clipped.
constexpr double kMaxClippedTurn_rad = core::kPi;

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

/// Where a raw sample came from: its file line, or its index when not from a file.
class Locator {
 public:
  explicit Locator(const RawTrack& raw) : raw_(raw) {}
  int line(std::size_t i) const {
    return i < raw_.line.size() ? raw_.line[i] : 0;
  }
  std::string point(std::size_t i) const {
    std::ostringstream s;
    if (line(i) > 0) s << "point on line " << line(i);
    else if (raw_.file.empty()) s << "sample " << i;
    else s << "centre point";  // derived from cones: no single line
    if (i < raw_.centre.size()) s << " (" << raw_.centre[i].x() << ", " << raw_.centre[i].y() << ")";
    return s.str();
  }
  [[noreturn]] void fail(std::size_t i, const std::string& what) const {
    throw InputError(raw_.file, line(i), what);
  }
  [[noreturn]] void fail(const std::string& what) const { throw InputError(raw_.file, 0, what); }

 private:
  const RawTrack& raw_;
};

struct Samples {
  std::vector<Eigen::Vector2d> p;
  std::vector<double> wl, wr, margin;
  std::vector<std::size_t> source;  // index into the raw samples
  std::vector<std::string> notes;   // where the safety margin gave way
};

/// The safety margin at a sample of track width width_m: the full margin, or where the track is
/// narrower than the rules' (TrackOptions::narrow_track_width_m) what leaves the room of a track
/// that wide, never below half the margin.
double marginAt(double width_m, const TrackOptions& o) {
  const double m = o.safety_margin_m;
  if (!(width_m < o.narrow_track_width_m)) return m;
  return std::max(0.5 * m, m - 0.5 * (o.narrow_track_width_m - width_m));
}

/// One note per stretch of samples where the margin gave way, at its narrowest sample.
void noteNarrowStretches(const RawTrack& raw, const TrackOptions& o, const Locator& at, Samples& s) {
  const std::size_t n = s.margin.size();
  std::vector<bool> narrow(n);
  for (std::size_t i = 0; i < n; ++i) narrow[i] = s.margin[i] < o.safety_margin_m;
  if (std::all_of(narrow.begin(), narrow.end(), [](bool b) { return b; })) {
    s.notes.push_back("the whole track is narrower than " + fmt(o.narrow_track_width_m) + " m: the safety margin gives way");
    return;
  }
  auto width = [&](std::size_t i) { return raw.width_left_m[s.source[i]] + raw.width_right_m[s.source[i]]; };
  std::size_t first = 0;  // start the walk after a wide sample so that no stretch wraps
  while (narrow[first]) ++first;
  for (std::size_t k = 1; k <= n; ++k) {
    std::size_t i = (first + k) % n;
    if (!narrow[i]) continue;
    std::size_t worst = i, count = 0;
    for (; narrow[i]; i = (i + 1) % n, ++k, ++count)
      if (width(i) < width(worst)) worst = i;
    s.notes.push_back("the track is " + fixed(width(worst), 2) + " m wide near the " + at.point(s.source[worst]) +
                      ", narrower than " + fmt(o.narrow_track_width_m) + " m: the safety margin gives way to " +
                      fixed(s.margin[worst], 2) + " m there (" + std::to_string(count) + " samples)");
  }
}

Samples checkedSamples(const RawTrack& raw, const TrackOptions& options, const Locator& at) {
  const std::size_t n_raw = raw.centre.size();
  if (raw.width_left_m.size() != n_raw || raw.width_right_m.size() != n_raw)
    at.fail("centre line and widths differ in length (" + std::to_string(n_raw) + ", " +
            std::to_string(raw.width_left_m.size()) + ", " +
            std::to_string(raw.width_right_m.size()) + ")");
  for (std::size_t i = 0; i < n_raw; ++i) {
    const auto& p = raw.centre[i];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) at.fail(i, at.point(i) + ": non-finite coordinate");
    if (std::abs(p.x()) > kMaxCoordinate_m || std::abs(p.y()) > kMaxCoordinate_m)
      at.fail(i, at.point(i) + ": absurd coordinate (|x| or |y| > 1e6 m)");
    for (double w : {raw.width_left_m[i], raw.width_right_m[i]}) {
      if (!std::isfinite(w)) at.fail(i, at.point(i) + ": non-finite width");
      if (w <= 0.0) at.fail(i, at.point(i) + ": non-positive width " + fmt(w) + " m");
      if (w > kMaxWidth_m) at.fail(i, at.point(i) + ": absurd width " + fmt(w) + " m");
    }
  }
  std::size_t n = n_raw;
  // A repeated closing point is tolerated.
  while (n > 1 && (raw.centre[n - 1] - raw.centre[0]).norm() < kRepeatedSample_m) --n;
  if (n < 4)
    at.fail("fewer than 4 distinct centre-line points (" + std::to_string(n) + ")");
  for (std::size_t i = 1; i < n; ++i)
    if ((raw.centre[i] - raw.centre[i - 1]).norm() < kRepeatedSample_m)
      at.fail(i, at.point(i) + " duplicates the previous point");

  Samples s;
  for (std::size_t i = 0; i < n; ++i) {
    const double margin_m = marginAt(raw.width_left_m[i] + raw.width_right_m[i], options);
    s.p.push_back(raw.centre[i]);
    s.wl.push_back(raw.width_left_m[i] - margin_m);
    s.wr.push_back(raw.width_right_m[i] - margin_m);
    s.margin.push_back(margin_m);
    s.source.push_back(i);
    if (s.wl.back() <= 0.0 || s.wr.back() <= 0.0)
      at.fail(i, at.point(i) + ": width minus the safety margin of " + fmt(margin_m) + " m is not positive");
  }
  // Closed loop: the last point must join the first about as closely as neighbours do.
  std::vector<double> gaps;
  for (std::size_t i = 0; i + 1 < n; ++i) gaps.push_back((s.p[i + 1] - s.p[i]).norm());
  const double max_gap = *std::max_element(gaps.begin(), gaps.end());
  std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
  const double median = gaps[gaps.size() / 2];
  // One point far from its neighbours is an outlier (or the data has a hole), not a track.
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double gap = (s.p[i + 1] - s.p[i]).norm();
    if (gap > std::max(kOutlierGapFactor * median, kOutlierGapFloor_m))
      at.fail(i + 1, at.point(i + 1) + " is " + fmt(gap) + " m from the previous point, " +
                         "neighbouring points are " + fmt(median) + " m apart (an outlier?)");
  }
  const double closing = (s.p.back() - s.p.front()).norm();
  if (closing > std::max(4.0 * median, 1.5 * max_gap))
    at.fail(n - 1, "loop not closed: the last point is " + fmt(closing) +
                       " m from the first, neighbouring points are " + fmt(median) + " m apart");
  if (const auto hit = findSelfIntersection(s.p))
    at.fail(hit->second, "centre line crosses itself: the segment after the " +
                             at.point(hit->second) + " crosses the one after the " +
                             at.point(hit->first));
  noteNarrowStretches(raw, options, at, s);
  return s;
}

PlanarSpline fit(const std::vector<double>& t, const std::vector<Eigen::Vector2d>& p, double period,
                 double lambda) {
  std::vector<double> x(p.size()), y(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    x[i] = p[i].x();
    y[i] = p[i].y();
  }
  return {core::PeriodicSpline::smooth(t, x, period, lambda),
          core::PeriodicSpline::smooth(t, y, period, lambda)};
}

/// Interpolating spline through `points` whose parameter is its arc length: the knots are
/// moved to the cumulative segment lengths until both agree.
PlanarSpline arcLengthSpline(const std::vector<Eigen::Vector2d>& points, double length,
                             const Locator& at) {
  const std::size_t n = points.size();
  std::vector<double> knots(n);
  for (std::size_t j = 0; j < n; ++j) knots[j] = length * static_cast<double>(j) / n;
  double period = length;
  for (int it = 0; it < kMaxArcLengthIterations; ++it) {
    const PlanarSpline curve = fit(knots, points, period, 0.0);
    std::vector<double> seg(n);
    double worst = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      seg[j] = curve.segmentLength(j);
      const double gap = (j + 1 < n ? knots[j + 1] : period) - knots[j];
      worst = std::max(worst, std::abs(seg[j] / gap - 1.0));
    }
    if (worst < kArcLengthTolerance) return curve;
    if (!std::all_of(seg.begin(), seg.end(), [](double l) { return l > 0.0 && std::isfinite(l); }))
      break;
    for (std::size_t j = 1; j < n; ++j) knots[j] = knots[j - 1] + seg[j - 1];
    period = knots[n - 1] + seg[n - 1];
  }
  at.fail("centre line cannot be parameterised by arc length (degenerate geometry)");
}

}  // namespace

void checkOptions(const TrackOptions& o) {
  if (!std::isfinite(o.safety_margin_m) || o.safety_margin_m < 0.0 || o.safety_margin_m > 100.0)
    throw InputError("", 0, "safety_margin_m must be in [0, 100] m, got " + fmt(o.safety_margin_m));
  if (!std::isfinite(o.narrow_track_width_m) || o.narrow_track_width_m < 0.0 || o.narrow_track_width_m > 100.0)
    throw InputError("", 0, "narrow_track_width_m must be in [0, 100] m, got " + fmt(o.narrow_track_width_m));
  if (!std::isfinite(o.smoothing) || o.smoothing < 0.0 || o.smoothing > 1000.0)
    throw InputError("", 0, "smoothing must be in [0, 1000] m, got " + fmt(o.smoothing));
  if (!std::isfinite(o.resample_spacing_m) || o.resample_spacing_m < 0.01 ||
      o.resample_spacing_m > 100.0)
    throw InputError("", 0,
                     "resample_spacing_m must be in [0.01, 100] m, got " + fmt(o.resample_spacing_m));
}

namespace {

/// The samples' smoothing spline over their chord-length parameter, its arc lengths and where
/// the lap starts on it.
struct SmoothCentre {
  std::vector<double> t;    // each sample's chord-length parameter
  PlanarSpline curve;
  std::vector<double> cum;  // arc length at each sample's parameter, the lap at the end
  double length = 0.0;
  double s0 = 0.0;          // arc length of the start/finish
};

SmoothCentre smoothCentre(const Samples& samples, const RawTrack& raw, const TrackOptions& options, double lambda,
                          const Locator& at) {
  const std::size_t n = samples.p.size();
  SmoothCentre c;
  c.t.assign(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) c.t[i] = c.t[i - 1] + (samples.p[i] - samples.p[i - 1]).norm();
  const double chord_period = c.t[n - 1] + (samples.p[0] - samples.p[n - 1]).norm();
  c.curve = fit(c.t, samples.p, chord_period, lambda);
  c.cum = c.curve.cumulativeLengths();
  c.length = c.cum.back();
  if (!(c.length > 0.25 * chord_period))
    at.fail("smoothing of " + fmt(options.smoothing) + " m collapses the centre line");
  if (c.length > kMaxLapLength_m)
    at.fail("lap of " + fmt(c.length) + " m is longer than any track (at most " + fmt(kMaxLapLength_m) + " m)");
  c.s0 = raw.start ? c.curve.arcLengthAt(c.curve.closestParameter(*raw.start), c.cum) : 0.0;
  return c;
}

/// Equal-arc-length points of the smooth centre, from its start/finish.
std::vector<Eigen::Vector2d> resampledFromStart(const SmoothCentre& c, const TrackOptions& options, const Locator& at) {
  if (c.length / options.resample_spacing_m > kMaxKnots)
    at.fail("lap of " + fmt(c.length) + " m is too long for a resample spacing of " +
            fmt(options.resample_spacing_m) + " m");
  const auto count = static_cast<std::size_t>(std::max(8.0, std::round(c.length / options.resample_spacing_m)));
  std::vector<Eigen::Vector2d> resampled(count);
  for (std::size_t j = 0; j < count; ++j) {
    const double sigma = core::wrapPeriodic(c.s0 + c.length * static_cast<double>(j) / count, c.length);
    resampled[j] = c.curve.position(c.curve.parameterAtArcLength(sigma, c.cum));
  }
  return resampled;
}

struct WidthSample {
  double s, wl, wr, margin;
  std::size_t index;  // the raw sample it came from
};

/// Widths at each sample's arc length on the final centre, corrected for how far smoothing
/// moved the centre sideways so that the edges stay where the file puts them; sorted by s.
std::vector<WidthSample> widthSamples(const Samples& samples, const SmoothCentre& c, double final_length,
                                      const Locator& at) {
  const double scale = final_length / c.length;
  std::vector<WidthSample> ws;
  for (std::size_t i = 0; i < samples.p.size(); ++i) {
    const Eigen::Vector2d on = c.curve.position(c.t[i]);
    const Eigen::Vector2d tangent = c.curve.derivative(c.t[i]).normalized();
    const double offset = (samples.p[i] - on).dot(Eigen::Vector2d(-tangent.y(), tangent.x()));
    const double s = core::wrapPeriodic((c.cum[i] - c.s0) * scale, final_length);
    ws.push_back({s, samples.wl[i] + offset, samples.wr[i] - offset, samples.margin[i], samples.source[i]});
    if (ws.back().wl <= 0.0 || ws.back().wr <= 0.0)
      at.fail(samples.source[i], at.point(samples.source[i]) + " (s = " + fmt(s) +
                                     " m): smoothing moves the centre line beyond the track edge");
  }
  std::sort(ws.begin(), ws.end(), [](const WidthSample& a, const WidthSample& b) { return a.s < b.s; });
  return ws;
}

/// The distinct width samples as columns for the splines.
struct WidthColumns {
  std::vector<double> s, left, right, margin;
};
WidthColumns widthColumns(const std::vector<WidthSample>& ws, double final_length, const Locator& at) {
  WidthColumns w;
  for (const auto& x : ws) {
    if (!w.s.empty() && x.s - w.s.back() < 1e-9) continue;
    w.s.push_back(x.s);
    w.left.push_back(x.wl);
    w.right.push_back(x.wr);
    w.margin.push_back(x.margin);
  }
  if (w.s.size() < 4 || !(w.s.back() < final_length)) at.fail("too few distinct centre-line points for the widths");
  return w;
}

/// A place on the built path, named by s and the nearest input sample.
class PathLocator {
 public:
  PathLocator(const Locator& at, const std::vector<WidthSample>& ws, const ReferencePath& path)
      : at_(at), ws_(ws), path_(path) {}
  std::size_t nearestSource(double s) const {
    std::size_t best = ws_.front().index;
    double best_d = INFINITY;
    for (const auto& w : ws_) {
      const double d = std::abs(path_.deltaS(s, w.s));
      if (d < best_d) {
        best_d = d;
        best = w.index;
      }
    }
    return best;
  }
  [[noreturn]] void fail(double s, const std::string& what) const {
    const std::size_t i = nearestSource(s);
    at_.fail(i, "at s = " + fmt(s) + " m (near the " + at_.point(i) + "): " + what);
  }

 private:
  const Locator& at_;
  const std::vector<WidthSample>& ws_;
  const ReferencePath& path_;  // the path being built (its widths may be clipped later)
};

/// The knots and the midpoints between them: where the geometry is checked.
std::vector<double> checkGrid(const std::vector<double>& knots, double final_length) {
  std::vector<double> grid;
  for (std::size_t j = 0; j < knots.size(); ++j)
    for (double s : {knots[j], 0.5 * (knots[j] + (j + 1 < knots.size() ? knots[j + 1] : final_length))})
      grid.push_back(s);
  return grid;
}

/// Curvature and widths on the grid, each finite and positive.
WidthProfile profileOn(const ReferencePath& path, const std::vector<double>& grid, double length_m,
                       const PathLocator& where) {
  WidthProfile profile;
  profile.length_m = length_m;
  for (double s : grid) {
    const double kappa = path.curvature(s), wl = path.widthLeft(s), wr = path.widthRight(s);
    if (!std::isfinite(kappa)) where.fail(s, "curvature is not finite");
    if (!(wl > 0.0) || !(wr > 0.0)) where.fail(s, "width is not positive after smoothing");
    profile.s_m.push_back(s);
    profile.kappa_radpm.push_back(kappa);
    profile.left_m.push_back(wl);
    profile.right_m.push_back(wr);
  }
  return profile;
}

/// One note per clipped inner width; a clip along more than a hairpin's turn is refused.
std::vector<std::string> clipNotes(const std::vector<InnerWidthClip>& clips, const std::vector<double>& grid,
                                   const TrackOptions& options, const Locator& at, const PathLocator& where) {
  std::vector<std::string> notes;
  for (const InnerWidthClip& c : clips) {
    const double s = grid[c.worst];
    const std::string side = c.left ? "left" : "right";
    if (c.violating_turn_rad > kMaxClippedTurn_rad)
      where.fail(s, side + " width " + fmt(c.width_m) + " m exceeds the radius of curvature " + fmt(c.radius_m) +
                        " m on the inner side (the normals cross) for " + fmt(c.violating_m) + " m, along which the "
                        "centre line turns by " + fmt(c.violating_turn_rad) + " rad, more than a hairpin: the widths do not "
                        "fit the line");
    notes.push_back(side + " width clipped from " + fixed(c.width_m, 2) + " m to " + fixed(c.clipped_m, 2) +
                    " m at s = " + fixed(s, 1) + " m (near the " + at.point(where.nearestSource(s)) +
                    "): the radius of curvature there is " + fixed(c.radius_m, 2) + " m" +
                    (options.safety_margin_m > 0.0
                         ? " (widths less the safety margin of " + fmt(options.safety_margin_m) + " m)"
                         : ""));
  }
  return notes;
}

/// The last checks on the finished path: no inner width reaches the radius of curvature, and the
/// centre line does not cross itself.
void checkFinished(const ReferencePath& path, const std::vector<double>& grid, const PathLocator& where) {
  for (double s : grid) {
    const double kappa = path.curvature(s), wl = path.widthLeft(s), wr = path.widthRight(s);
    const double inner = kappa > 0.0 ? wl : wr;
    if (inner * std::abs(kappa) >= 1.0)
      where.fail(s, std::string(kappa > 0.0 ? "left" : "right") + " width " + fmt(inner) +
                        " m exceeds the radius of curvature " + fmt(1.0 / std::abs(kappa)) +
                        " m on the inner side (the normals cross)");
  }
  const auto& knots = path.knots();
  std::vector<Eigen::Vector2d> polygon;
  for (double s : knots) polygon.push_back(path.position(s));
  if (const auto hit = findSelfIntersection(polygon))
    where.fail(knots[hit->second], "centre line crosses itself (again at s = " + fmt(knots[hit->first]) + " m)");
}

}  // namespace

// A function-try-block: a spline refusing degenerate geometry becomes an InputError too.
ReferencePath buildReferencePath(const RawTrack& raw, const TrackOptions& options) try {
  checkOptions(options);
  const Locator at(raw);
  const Samples samples = checkedSamples(raw, options, at);
  const double lambda = core::PeriodicSpline::lambdaForWavelength(options.smoothing);

  // 1. Smoothing spline over the chord-length parameter; 2. equal-arc-length samples from the
  //    start/finish; 3. the interpolating spline through them, parameter = arc length.
  const SmoothCentre smooth = smoothCentre(samples, raw, options, lambda, at);
  const PlanarSpline centre = arcLengthSpline(resampledFromStart(smooth, options, at), smooth.length, at);
  const double final_length = centre.period();

  // 4. Widths and the margin in effect, smoothed alike.
  const std::vector<WidthSample> ws = widthSamples(samples, smooth, final_length, at);
  const WidthColumns w = widthColumns(ws, final_length, at);
  ReferencePath path(raw.name, centre.x, centre.y, core::PeriodicSpline::smooth(w.s, w.left, final_length, lambda),
                     core::PeriodicSpline::smooth(w.s, w.right, final_length, lambda));
  path.map_report_ = raw.map;
  path.notes_ = samples.notes;
  path.constant_margin_m_ = options.safety_margin_m;
  if (std::any_of(w.margin.begin(), w.margin.end(), [&](double m) { return m != options.safety_margin_m; }))
    path.margin_ = core::PeriodicSpline::smooth(w.s, w.margin, final_length, lambda);

  // 5. Geometry checks on the result, located by s (and the nearest input line).
  const PathLocator where(at, ws, path);
  const std::vector<double> grid = checkGrid(path.knots(), final_length);
  WidthProfile profile = profileOn(path, grid, final_length, where);
  // 6. An inner width reaching the radius of curvature in a bend (a hairpin's cones closer to
  //    its apex than the smoothed centre line's radius) is clipped to a share of the radius,
  //    interpolated on the check grid so that the clipped widths hold wherever it is checked.
  const std::vector<InnerWidthClip> clips = clipInnerWidths(profile);
  if (!clips.empty()) {
    const std::vector<std::string> notes = clipNotes(clips, grid, options, at, where);
    const bool left = std::any_of(clips.begin(), clips.end(), [](const InnerWidthClip& c) { return c.left; });
    const bool right = std::any_of(clips.begin(), clips.end(), [](const InnerWidthClip& c) { return !c.left; });
    if (left) path.width_left_ = core::PeriodicSpline::interpolate(grid, profile.left_m, final_length);
    if (right) path.width_right_ = core::PeriodicSpline::interpolate(grid, profile.right_m, final_length);
    path.notes_.insert(path.notes_.end(), notes.begin(), notes.end());
  }
  checkFinished(path, grid, where);
  return path;
} catch (const std::invalid_argument& e) {
  throw InputError(raw.file, 0, std::string("degenerate centre line (") + e.what() + ")");
}

}  // namespace codrive::track
