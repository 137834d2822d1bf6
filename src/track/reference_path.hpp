#pragma once
// The track's centre line as a closed, C2, arc-length-parameterised curve with widths, and the
// Frenet frame on it. Immutable after construction: every query is const, allocation-free and
// safe to call from several threads.
#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

#include "core/periodic_spline.hpp"
#include "track/cone_map.hpp"
#include "track/cone_map_repair.hpp"
#include "track/frenet_pose.hpp"
#include "track/text_input.hpp"
#include "track/track_options.hpp"

namespace codrive::track {

struct RawTrack;

class ReferencePath {
 public:
  const std::string& name() const { return name_; }  ///< file stem, e.g. "fsg2019_cones"
  double length() const { return length_; }           ///< lap length [m]
  double wrap(double s) const;                        ///< into [0, length)
  double deltaS(double s_from, double s_to) const;    ///< shortest signed arc distance [m]

  Eigen::Vector2d position(double s) const;
  double heading(double s) const;              ///< [rad], atan2 of the tangent
  double curvature(double s) const;            ///< [1/m], > 0 turning left
  double curvatureDerivative(double s) const;  ///< dkappa/ds [1/m^2]
  double widthLeft(double s) const;            ///< N_L [m] > 0
  double widthRight(double s) const;           ///< N_R [m] > 0
  /// The safety margin taken off both widths at s [m] (TrackOptions::safety_margin_m, less
  /// where a narrow track made it give way): the real edges are the widths plus this.
  double marginAt(double s) const { return margin_ ? margin_->value(s) : constant_margin_m_; }

  /// Point at arc length s, offset n to the left.
  Eigen::Vector2d toCartesian(double s, double n) const;
  /// Global projection: the nearest point of the whole centre line.
  FrenetPose project(double x, double y, double psi = 0.0) const;
  /// Local projection: the nearest point in the neighbourhood of s_guess (damped Newton);
  /// falls back to the global search if the refinement does not converge.
  FrenetPose project(double x, double y, double psi, double s_guess) const;

  bool clockwise() const { return clockwise_; }
  /// For a track made from cones: what the map builder found and did.
  const std::optional<MapReport>& mapReport() const { return map_report_; }
  /// Arc lengths of the spline knots (about resample_spacing_m apart), starting at 0.
  const std::vector<double>& knots() const { return x_.knots(); }
  /// What the builder changed of the file's track to make it usable, one sentence each (e.g.
  /// a width clipped in a hairpin); empty when it is as the file has it.
  const std::vector<std::string>& notes() const { return notes_; }

 private:
  friend ReferencePath buildReferencePath(const RawTrack& raw, const TrackOptions& options);
  ReferencePath(std::string name, core::PeriodicSpline x, core::PeriodicSpline y,
                core::PeriodicSpline width_left, core::PeriodicSpline width_right);

  /// Refines the foot point from s; returns false if it does not converge.
  bool refine(const Eigen::Vector2d& p, double& s) const;
  FrenetPose frenet(const Eigen::Vector2d& p, double psi, double s) const;

  std::string name_;
  core::PeriodicSpline x_, y_;                    // centre line, parameter = arc length
  core::PeriodicSpline width_left_, width_right_;
  double length_ = 0.0;
  bool clockwise_ = false;
  std::vector<Eigen::Vector2d> samples_;          // centre line at the knots (global search)
  double max_knot_gap_m_ = 0.0;
  std::optional<MapReport> map_report_;
  std::vector<std::string> notes_;
  double constant_margin_m_ = 0.0;                // the margin where it is the same everywhere,
  std::optional<core::PeriodicSpline> margin_;    // else as smoothed as the widths
};

/// Reads a track file of any supported format (chosen by content): centre-line CSV, cone CSV or
/// cone YAML (fssim or PacSim layout). Bad input -> codrive::InputError(file, line, what).
/// cones: when given, set to the file's cone map as read (nullopt for a centre line), so a
/// caller that needs the cones too reads the file once.
ReferencePath loadTrack(const std::string& path, const TrackOptions& options = {},
                        std::optional<ConeMap>* cones = nullptr);

/// A track file read once: its text, and its cone map when it is one (as read, before any
/// repair). Bad input -> codrive::InputError as loadTrack.
struct TrackFile {
  TextFile text;
  std::optional<ConeMap> cones;
};
TrackFile readTrackFile(const std::string& path);
/// The track of a file read once (loadTrack of its path, without reading it again).
ReferencePath buildTrack(const TrackFile& file, const TrackOptions& options = {});

/// The cone map of a track file, as read (before any repair); nullopt for a centre-line file.
/// Bad input -> codrive::InputError as loadTrack.
std::optional<ConeMap> readConeMapFile(const std::string& path);

/// The track a cone map makes (the map builder repairs it; mapReport() says how).
ReferencePath trackFromCones(const ConeMap& map, const TrackOptions& options = {});

/// Builds a path from raw centre-line samples (closed loop in driving order, widths to the
/// edges). Bad samples -> codrive::InputError("", 0, what) with the sample index and s.
ReferencePath makeReferencePath(std::vector<Eigen::Vector2d> centre, std::vector<double> wl,
                                std::vector<double> wr, const std::string& name,
                                const TrackOptions& options = {});

}  // namespace codrive::track
