#pragma once
// A small SVG chart writer for the report's figures: lines and point clouds on linear axes.
#include <string>
#include <vector>

namespace codrive::report {

struct Series {
  std::string label;
  std::string colour;               ///< CSS colour
  std::vector<double> x, y;
  bool points = false;              ///< scatter instead of a polyline
};

struct Chart {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  bool equal_axes = false;          ///< same scale on x and y (track maps, g-g diagrams)
  int width_px = 720, height_px = 360;
};

std::string renderSvg(const Chart& chart);

}  // namespace codrive::report
