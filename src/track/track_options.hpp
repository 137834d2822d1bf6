#pragma once
// How a track file or raw centre line is turned into a ReferencePath.
#include "track/cone_map_repair.hpp"

namespace codrive::track {

/// The room the racing stack keeps free at each track edge [m], unless told otherwise
/// (--track-margin): the cone's radius (about 0.1 m) plus the full stack's tracking error on the
/// four-wheel car (0.5 m). The planning problems (TRO, MPC-Curv) and the lap monitor all use it.
inline constexpr double kStackTrackMargin_m = 0.6;

struct TrackOptions {
  /// Subtracted from both widths [m] (e.g. kStackTrackMargin_m). >= 0; 0 keeps the file's
  /// geometry.
  double safety_margin_m = 0.0;
  /// Where the track is narrower than this [m] (the rules' narrowest track, Formula Student:
  /// 3 m), the safety margin gives way so that the room left is what it is on a track this wide,
  /// down to half the margin (a mapping run's noise narrows a 3 m track by tenths of a metre, and
  /// the car would not fit its own margins). 0: the margin holds everywhere.
  double narrow_track_width_m = 3.0;
  /// Smoothing of the centre line and widths: a cut-off wavelength [m]. A ripple of this
  /// wavelength is halved, shorter ripples (survey noise, the kinks between cones) are removed,
  /// longer shapes are kept. A circle of radius R gains a curvature bias of
  /// (smoothing / (2 pi R))^4 (2.6e-4 at R = 10 m with the default). 0 interpolates the samples.
  double smoothing = 8.0;
  /// Knot spacing of the final arc-length spline [m].
  double resample_spacing_m = 0.5;
  /// How a cone map's errors are repaired (cone maps only).
  MapRepairSettings map_repair;
};

}  // namespace codrive::track
