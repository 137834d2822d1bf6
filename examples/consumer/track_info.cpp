// Reads the bundled default track and car from the installed package and prints the track's
// length and tightest bend, and what the planning model says of the car at the apex of it.
// CODRIVE_DATA_DIR comes with codrive::core: the installed data, PREFIX/share/codrive.
#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.hpp"
#include "model/bicycle_model.hpp"
#include "model/vehicle_params.hpp"
#include "track/reference_path.hpp"

namespace cm = codrive::model;

int main() try {
  const std::string data = CODRIVE_DATA_DIR;
  // The centre line as an arc-length spline (smoothed and resampled as codrive drives it).
  const codrive::track::ReferencePath track = codrive::track::loadTrack(data + "/data/tracks/default_circuit.csv");

  // The tightest bend: the largest |curvature| on a 0.1 m grid.
  double s_apex = 0.0, kappa_max = 0.0;
  for (double s = 0.0; s < track.length(); s += 0.1)
    if (std::abs(track.curvature(s)) > std::abs(kappa_max)) s_apex = s, kappa_max = track.curvature(s);
  std::printf("track %s: length %.1f m, max curvature %.4f 1/m (radius %.1f m) at s = %.1f m\n",
              track.name().c_str(), track.length(), std::abs(kappa_max), 1.0 / std::abs(kappa_max), s_apex);

  // The planning model once: the car on the centre line at 10 m/s, steered to the bend's
  // kinematic angle, coasting. x_dot shows how it starts into the bend.
  const cm::VehicleParams car = cm::loadVehicleParams(data + "/config/vehicle.yaml");
  cm::State x = cm::State::Zero();
  x(cm::X::kVx) = 10.0;
  x(cm::X::kDelta) = std::atan(car.wheelbase_m() * kappa_max);
  const cm::State x_dot = cm::timeDerivative<double>(car, x, cm::Input::Zero(), kappa_max);
  std::printf("model at 10 m/s, delta %.3f rad: yaw acceleration %.2f rad/s^2, progress %.2f m/s\n",
              x(cm::X::kDelta), x_dot(cm::X::kR), cm::progressRate(x, kappa_max));
  return 0;
} catch (const codrive::InputError& e) {  // a bad or missing file: names it and the line at fault
  std::fprintf(stderr, "track_info: %s\n", e.what());
  return 2;
}
