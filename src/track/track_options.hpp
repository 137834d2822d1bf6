#pragma once
// How a track file or raw centre line is turned into a ReferencePath.

namespace codrive::track {

struct TrackOptions {
  /// Subtracted from both widths [m] (e.g. half the car width plus a margin). >= 0.
  double safety_margin_m = 0.0;
  /// Smoothing of the centre line and widths: a cut-off wavelength [m]. A ripple of this
  /// wavelength is halved, shorter ripples (survey noise, the kinks between cones) are removed,
  /// longer shapes are kept. A circle of radius R gains a curvature bias of
  /// (smoothing / (2 pi R))^4 (2.6e-4 at R = 10 m with the default). 0 interpolates the samples.
  double smoothing = 8.0;
  /// Knot spacing of the final arc-length spline [m].
  double resample_spacing_m = 0.5;
};

}  // namespace codrive::track
