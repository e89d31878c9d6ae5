#include "raves/report/svg_bar_chart.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace raves {

std::string htmlEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string svgBarChart(const std::vector<Bar>& bars, const std::string& unit, std::optional<double> threshold,
                        int width) {
  constexpr int kRow = 24, kLabel = 170, kValue = 90;
  const int plot = width - kLabel - kValue;
  double top = threshold.value_or(0.0);
  for (const auto& b : bars) top = std::max(top, b.value);
  if (top <= 0.0) top = 1.0;
  const int height = kRow * int(bars.size()) + 8;
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
    << "\" role=\"img\" class=\"chart\">";
  char value[64];
  for (std::size_t i = 0; i < bars.size(); ++i) {
    const int y = int(i) * kRow + 4;
    const double w = std::max(1.0, plot * std::max(0.0, bars[i].value) / top);
    // Unitless bars are counts: print them whole.
    if (unit.empty())
      std::snprintf(value, sizeof value, "%.0f", bars[i].value);
    else
      std::snprintf(value, sizeof value, "%.3g %s", bars[i].value, unit.c_str());
    s << "<text x=\"" << kLabel - 6 << "\" y=\"" << y + 15 << "\" text-anchor=\"end\">" << htmlEscape(bars[i].label)
      << "</text><rect x=\"" << kLabel << "\" y=\"" << y + 3 << "\" width=\"" << w << "\" height=\"" << kRow - 8
      << "\" fill=\"" << (bars[i].warn ? "#d9534f" : "#4a90d9") << "\"/><text x=\"" << kLabel + w + 6 << "\" y=\""
      << y + 15 << "\">" << htmlEscape(value) << "</text>";
  }
  if (threshold) {
    const double x = kLabel + plot * *threshold / top;
    std::snprintf(value, sizeof value, "%.3g %s", *threshold, unit.c_str());
    s << "<line x1=\"" << x << "\" y1=\"0\" x2=\"" << x << "\" y2=\"" << height
      << "\" stroke=\"#d9534f\" stroke-dasharray=\"4 3\"/><title>warning threshold " << htmlEscape(value)
      << "</title>";
  }
  s << "</svg>";
  return s.str();
}

}  // namespace raves
