// codrive_trackgen: writes the bundled tracks of data/tracks.
//   codrive_trackgen [OUT_DIR]   (default: data/tracks)
// default_circuit.csv: a Formula-Student-like clockwise circuit (two hairpins, a chicane,
// straights) built from straights and clothoid-arc-clothoid turns, closed exactly by solving
// for the lengths of the last two straights. circle_r15.csv: a counter-clockwise circle.
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "core/angles.hpp"
#include "core/error.hpp"
#include "curvature_profile.hpp"
#include "track/centreline_csv.hpp"
#include "track/reference_path.hpp"

namespace {

using codrive::core::kPi;
using codrive::trackgen::CurvatureProfile;

constexpr double kCircuitWidth_m = 2.0;  // each side of the centre line
constexpr double kSpacing_m = 1.0;

/// The circuit with the last two straights (west-east return and south-north back straight)
/// of the given lengths. Headings at those straights are exact multiples of 90 degrees.
CurvatureProfile circuit(double back_straight_m, double return_straight_m) {
  const double deg = kPi / 180.0;
  CurvatureProfile c;
  c.straight(25.0);                    // second half of the main straight, from (0, 0) east
  c.turn(-90.0 * deg, 12.0, 6.0);      // turn 1, now south
  c.straight(20.0);
  c.turn(-180.0 * deg, 6.0, 4.0);      // hairpin right, now north
  c.straight(10.0);
  c.turn(180.0 * deg, 6.0, 4.0);       // hairpin left, now south
  c.straight(25.0);
  c.turn(-90.0 * deg, 10.0, 5.0);      // now west
  c.straight(15.0);
  c.turn(45.0 * deg, 9.0, 4.0);        // chicane
  c.turn(-90.0 * deg, 9.0, 4.0);
  c.turn(45.0 * deg, 9.0, 4.0);
  c.straight(15.0);
  c.turn(-90.0 * deg, 12.0, 6.0);      // now north
  c.straight(back_straight_m);
  c.turn(-90.0 * deg, 12.0, 6.0);      // now east
  c.straight(return_straight_m);       // first half of the main straight, back to (0, 0)
  return c;
}

std::vector<Eigen::Vector2d> closedCircuit(double& length_m, double& min_radius_m) {
  // The end point moves linearly with both straight lengths (north and east), so one
  // correction closes the loop; a second pass confirms it.
  double back = 0.0, ret = 0.0;
  Eigen::Vector2d end;
  for (int pass = 0; pass < 3; ++pass) {
    circuit(back, ret).sample(kSpacing_m, &end);
    back -= end.y();
    ret -= end.x();
  }
  const CurvatureProfile c = circuit(back, ret);
  double heading = 0.0;
  std::vector<Eigen::Vector2d> points = c.sample(kSpacing_m, &end, &heading);
  if (back <= 0.0 || ret <= 0.0 || end.norm() > 1e-6 || std::abs(heading + 2.0 * kPi) > 1e-9)
    throw std::runtime_error("circuit does not close");
  std::printf("default_circuit: back straight %.3f m, return straight %.3f m\n", back, ret);
  length_m = c.length();
  min_radius_m = c.minRadius();
  return points;
}

std::vector<Eigen::Vector2d> circle(double radius_m) {
  const auto count = static_cast<int>(std::round(2.0 * kPi * radius_m / kSpacing_m));
  std::vector<Eigen::Vector2d> points;
  for (int k = 0; k < count; ++k) {  // from (0, 0) heading +x, counter-clockwise
    const double a = 2.0 * kPi * k / count;
    points.emplace_back(radius_m * std::sin(a), radius_m - radius_m * std::cos(a));
  }
  return points;
}

void writeAndCheck(const std::string& path, const std::vector<Eigen::Vector2d>& points,
                   double width_m) {
  const std::vector<double> widths(points.size(), width_m);
  codrive::track::writeCentreLineCsv(path, points, widths, widths);
  const auto reference = codrive::track::loadTrack(path);  // the loader's validation
  double kappa_max = 0.0;
  for (double s = 0.0; s < reference.length(); s += 0.1)
    kappa_max = std::max(kappa_max, std::abs(reference.curvature(s)));
  std::printf("%s: %zu points, length %.3f m, min radius %.3f m, %s\n", path.c_str(),
              points.size(), reference.length(), 1.0 / kappa_max,
              reference.clockwise() ? "clockwise" : "counter-clockwise");
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string dir = argc > 1 ? argv[1] : "data/tracks";
    std::filesystem::create_directories(dir);
    double length = 0.0, min_radius = 0.0;
    const auto circuit_points = closedCircuit(length, min_radius);
    std::printf("default_circuit: designed length %.3f m, min radius %.3f m\n", length, min_radius);
    writeAndCheck(dir + "/default_circuit.csv", circuit_points, kCircuitWidth_m);
    writeAndCheck(dir + "/circle_r15.csv", circle(15.0), 2.0);
    return 0;
  } catch (const codrive::InputError& e) {
    std::fprintf(stderr, "codrive_trackgen: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "codrive_trackgen: error: %s\n", e.what());
    return 3;
  }
}
