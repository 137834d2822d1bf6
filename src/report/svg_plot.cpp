#include "report/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace codrive::report {

namespace {
double niceStep(double range) {
  const double raw = range / 6.0;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * mag) return m * mag;
  return 10.0 * mag;
}
}  // namespace

std::string renderSvg(const Chart& c) {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const Series& s : c.series)
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      x0 = std::min(x0, s.x[i]), x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]), y1 = std::max(y1, s.y[i]);
    }
  if (!(x1 > x0)) x0 = 0, x1 = 1;
  if (!(y1 > y0)) y0 = 0, y1 = 1;
  const double ml = 60, mr = 140, mt = 30, mb = 45;
  const double pw = c.width_px - ml - mr, ph = c.height_px - mt - mb;
  double sx = pw / (x1 - x0), sy = ph / (y1 - y0);
  if (c.equal_axes) sx = sy = std::min(sx, sy);
  auto X = [&](double v) { return ml + (v - x0) * sx; };
  auto Y = [&](double v) { return mt + ph - (v - y0) * sy; };
  std::ostringstream o;
  o.precision(5);
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << c.width_px << "' height='" << c.height_px
    << "' font-family='sans-serif' font-size='11'>\n<rect width='100%' height='100%' fill='white'/>\n";
  o << "<text x='" << ml << "' y='18' font-size='13' font-weight='bold'>" << c.title << "</text>\n";
  for (double t = std::ceil(x0 / niceStep(x1 - x0)) * niceStep(x1 - x0); t <= x1; t += niceStep(x1 - x0))
    o << "<line x1='" << X(t) << "' y1='" << mt << "' x2='" << X(t) << "' y2='" << mt + ph
      << "' stroke='#eee'/><text x='" << X(t) << "' y='" << mt + ph + 14 << "' text-anchor='middle'>" << t << "</text>\n";
  for (double t = std::ceil(y0 / niceStep(y1 - y0)) * niceStep(y1 - y0); t <= y1; t += niceStep(y1 - y0))
    o << "<line x1='" << ml << "' y1='" << Y(t) << "' x2='" << ml + pw << "' y2='" << Y(t)
      << "' stroke='#eee'/><text x='" << ml - 5 << "' y='" << Y(t) + 4 << "' text-anchor='end'>" << t << "</text>\n";
  o << "<rect x='" << ml << "' y='" << mt << "' width='" << pw << "' height='" << ph << "' fill='none' stroke='#888'/>\n";
  o << "<text x='" << ml + pw / 2 << "' y='" << c.height_px - 8 << "' text-anchor='middle'>" << c.x_label << "</text>\n";
  o << "<text transform='translate(14," << mt + ph / 2 << ") rotate(-90)' text-anchor='middle'>" << c.y_label << "</text>\n";
  int legend = 0;
  for (const Series& s : c.series) {
    if (s.points) {
      for (std::size_t i = 0; i < s.x.size(); i += std::max<std::size_t>(1, s.x.size() / 3000))
        o << "<circle cx='" << X(s.x[i]) << "' cy='" << Y(s.y[i]) << "' r='1.2' fill='" << s.colour << "' fill-opacity='0.5'/>";
      o << "\n";
    } else {
      o << "<polyline fill='none' stroke='" << s.colour << "' stroke-width='1.4' points='";
      for (std::size_t i = 0; i < s.x.size(); ++i) o << X(s.x[i]) << ',' << Y(s.y[i]) << ' ';
      o << "'/>\n";
    }
    o << "<rect x='" << ml + pw + 12 << "' y='" << mt + 8 + 16 * legend << "' width='12' height='3' fill='" << s.colour
      << "'/><text x='" << ml + pw + 28 << "' y='" << mt + 12 + 16 * legend << "'>" << s.label << "</text>\n";
    ++legend;
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace codrive::report
