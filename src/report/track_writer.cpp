#include "report/track_writer.hpp"

#include <cmath>
#include <filesystem>

#include "report/output_file.hpp"
#include "track/cone_map.hpp"
#include "track/track_format.hpp"

namespace codrive::report {

void writeTrackCsv(const track::ReferencePath& track, const std::string& path) {
  std::ofstream out = openOutput(path);
  out.precision(6);
  out << "s_m,x_m,y_m,left_x_m,left_y_m,right_x_m,right_y_m\n";
  const double length_m = track.length();
  const int n = std::max(8, static_cast<int>(std::ceil(length_m)));
  for (int i = 0; i <= n; ++i) {
    const double s = length_m * i / n;
    const Eigen::Vector2d c = track.position(s);
    const Eigen::Vector2d l = track.toCartesian(s, track.widthLeft(s) + track.marginAt(s));
    const Eigen::Vector2d r = track.toCartesian(s, -(track.widthRight(s) + track.marginAt(s)));
    out << s << ',' << c.x() << ',' << c.y() << ',' << l.x() << ',' << l.y() << ',' << r.x() << ',' << r.y() << '\n';
  }
}

void writeConesCsv(const track::ConeMap& cones, const std::string& path) {
  std::ofstream out = openOutput(path);
  out.precision(6);
  out << "tag,x_m,y_m\n";
  auto put = [&out](const char* tag, const std::vector<track::Cone>& list) {
    for (const track::Cone& c : list) out << tag << ',' << c.position.x() << ',' << c.position.y() << '\n';
  };
  // by the side they bound, in the colours of the Formula Student rules
  put("blue", cones.left);
  put("yellow", cones.right);
  put("big_orange", cones.big_orange);
}

void writeTrackFiles(const track::ReferencePath& track, const std::optional<track::ConeMap>& cones,
                     const std::string& dir) {
  writeTrackCsv(track, dir + "/track.csv");
  // a stale cones.csv from an earlier run on a cone map would draw the wrong cones
  if (cones) writeConesCsv(*cones, dir + "/cones.csv");
  else std::filesystem::remove(dir + "/cones.csv");
}

}  // namespace codrive::report
