// codrive.read_track and codrive.tracks: a track file as the commands read it, as arrays along
// its centre line, and the bundled tracks (`codrive tracks`).
#include <pybind11/stl.h>

#include <memory>
#include <optional>

#include "bindings.hpp"
#include "bundled_tracks.hpp"
#include "convert.hpp"
#include "report/map_json.hpp"
#include "track/reference_path.hpp"
#include "track/track_file_info.hpp"

namespace py = pybind11;

namespace codrive::python {

namespace {

/// A track as read: the file (what the commands take as track=), the centre line sampled at its
/// spline's knots and closed at s = length, and a cone map's cones and map report.
struct Track {
  std::string file;
  double track_margin_m = 0.0;
  std::shared_ptr<const track::ReferencePath> path;
  std::optional<track::ConeMap> cones;
  std::vector<double> s_m, x_m, y_m, heading_rad, kappa_1pm, width_left_m, width_right_m;
};

Track readTrack(const std::string& argument, double track_margin_m) {
  Track t;
  t.file = app::resolveTrackArgument(argument);
  t.track_margin_m = track_margin_m;
  track::TrackOptions options;
  options.safety_margin_m = track_margin_m;
  t.path = std::make_shared<const track::ReferencePath>(track::loadTrack(t.file, options, &t.cones));
  const track::ReferencePath& p = *t.path;
  t.s_m = p.knots();
  t.s_m.push_back(p.length());
  for (const double s : t.s_m) {
    const Eigen::Vector2d xy = p.position(s);
    t.x_m.push_back(xy.x());
    t.y_m.push_back(xy.y());
    t.heading_rad.push_back(p.heading(s));
    t.kappa_1pm.push_back(p.curvature(s));
    t.width_left_m.push_back(p.widthLeft(s));
    t.width_right_m.push_back(p.widthRight(s));
  }
  return t;
}

py::array_t<double> positions(const std::vector<track::Cone>& cones) {
  py::array_t<double> a({static_cast<py::ssize_t>(cones.size()), py::ssize_t{2}});
  auto out = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < cones.size(); ++i) {
    out(i, 0) = cones[i].position.x();
    out(i, 1) = cones[i].position.y();
  }
  return a;
}

py::object conesOf(const Track& t) {
  if (!t.cones) return py::none();
  // by the side they bound, in the colours of the Formula Student rules (as cones.csv)
  return py::dict(py::arg("blue") = positions(t.cones->left), py::arg("yellow") = positions(t.cones->right),
                  py::arg("big_orange") = positions(t.cones->big_orange));
}

py::list bundledTracks() {
  py::list list;
  for (const app::BundledTrack& b : app::bundledTracks())
    list.append(py::dict(py::arg("name") = b.name, py::arg("file") = b.file, py::arg("path") = b.path,
                         py::arg("kind") = track::trackKind(track::inspectTrackFile(b.path).format),
                         py::arg("source") = b.source, py::arg("licence") = b.licence));
  return list;
}

}  // namespace

void bindTrack(py::module_& m) {
  py::class_<Track>(m, "Track",
                    "A track as codrive reads it (read_track). Passed as track= (or map=) to the other functions, it "
                    "stands for its file, as os.fspath(track) gives it.")
      .def_readonly("file", &Track::file, "the track file")
      .def_property_readonly("name", [](const Track& t) { return t.path->name(); }, "the file's stem")
      .def_property_readonly("length", [](const Track& t) { return t.path->length(); }, "lap length [m]")
      .def_property_readonly("clockwise", [](const Track& t) { return t.path->clockwise(); })
      .def_readonly("track_margin", &Track::track_margin_m, "taken off both widths [m]")
      .def_property_readonly("s_m", [](const Track& t) { return toArray(t.s_m); },
                             "arc length of each sample [m]: the spline's knots, the last at length (the loop closed)")
      .def_property_readonly("x_m", [](const Track& t) { return toArray(t.x_m); })
      .def_property_readonly("y_m", [](const Track& t) { return toArray(t.y_m); })
      .def_property_readonly("heading_rad", [](const Track& t) { return toArray(t.heading_rad); },
                             "direction of the centre line (0 = +x, counter-clockwise)")
      .def_property_readonly("kappa_1pm", [](const Track& t) { return toArray(t.kappa_1pm); },
                             "curvature [1/m], > 0 turning left")
      .def_property_readonly("width_left_m", [](const Track& t) { return toArray(t.width_left_m); },
                             "to the left edge, less track_margin [m]")
      .def_property_readonly("width_right_m", [](const Track& t) { return toArray(t.width_right_m); })
      .def_property_readonly("notes", [](const Track& t) { return t.path->notes(); },
                             "what building the track changed of the file's, one sentence each")
      .def_property_readonly(
          "map", [](const Track& t) { return t.path->mapReport() ? toPython(report::mapReportJson(*t.path->mapReport())) : py::none(); },
          "a cone map's report (tro.json's map section: cones read and used, repairs, gaps); None for a centre line")
      .def_property_readonly("cones", &conesOf,
                             "a cone map's cones as (N, 2) arrays of x, y [m]: blue (left boundary), yellow (right), "
                             "big_orange (start); None for a centre line")
      .def("__fspath__", [](const Track& t) { return t.file; })
      .def("__repr__", [](const Track& t) {
        return "<codrive.Track " + t.path->name() + ", " + std::to_string(t.path->length()) + " m>";
      });
  m.def("read_track", [](const py::object& track, double track_margin) {
          const std::string argument =
              track.is_none() ? std::string() : py::module_::import("os").attr("fspath")(track).cast<std::string>();
          return withoutGil([&] { return readTrack(argument, track_margin); });
        },
        py::arg("track") = py::none(), py::arg("track_margin") = 0.0,
        "Reads a track as the commands do: a file (centre-line CSV, cone CSV or cone YAML) or a bundled track's "
        "name (tracks()); None is the default track. track_margin [m] is taken off both widths (0: the file's "
        "geometry, as `codrive tracks` reads it). Bad input raises codrive.InputError.");
  m.def("tracks", &bundledTracks, "The bundled tracks, as `codrive tracks` lists them: dicts of name (for track=), "
                                  "file, path, kind, source and licence.");
}

}  // namespace codrive::python
