#pragma once
// A small horizontal bar chart as inline SVG (no scripts, no external files), for the HTML report.
#include <optional>
#include <string>
#include <vector>

namespace raves {

struct Bar {
  std::string label;
  double value = 0.0;
  bool warn = false;  ///< drawn in the warning colour
};

/// Bars scaled to the largest value (or to `threshold` if larger, drawn as a dashed line labelled with it).
std::string svgBarChart(const std::vector<Bar>& bars, const std::string& unit,
                        std::optional<double> threshold = std::nullopt, int width = 560);

/// Escapes &, <, >, " and ' for HTML text and attributes.
std::string htmlEscape(const std::string& text);

}  // namespace raves
