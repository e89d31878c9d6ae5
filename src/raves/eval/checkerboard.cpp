#include "raves/eval/checkerboard.hpp"

#include <regex>

#include "raves/core/error.hpp"

namespace raves {

CheckerboardSpec parseCheckerboardSpec(const std::string& text, const std::string& source) {
  static const std::regex form(R"(\s*(\d+)\s*x\s*(\d+)\s*:\s*([0-9]*\.?[0-9]+(?:[eE][-+]?\d+)?)\s*)");
  std::smatch m;
  if (!std::regex_match(text, m, form))
    throw InputError(source, "expected COLSxROWS:SQUARE_M (inner corners and square size), e.g. 8x6:0.07, got '" +
                                 text + "'");
  CheckerboardSpec spec;
  spec.cols = std::stoi(m[1]);
  spec.rows = std::stoi(m[2]);
  spec.square_m = std::stod(m[3]);
  if (spec.cols < 2 || spec.rows < 2 || spec.cols > 100 || spec.rows > 100)
    throw InputError(source, "a board needs 2 to 100 inner corners each way");
  if (!(spec.square_m > 0.0 && spec.square_m < 10.0)) throw InputError(source, "square size must be in (0, 10) m");
  return spec;
}

Eigen::Vector2d parseBoardSize(const std::string& text, const std::string& source) {
  static const std::regex form(R"(\s*([0-9]*\.?[0-9]+)\s*x\s*([0-9]*\.?[0-9]+)\s*)");
  std::smatch m;
  if (!std::regex_match(text, m, form)) throw InputError(source, "expected WIDTHxHEIGHT in metres, got '" + text + "'");
  const Eigen::Vector2d size(std::stod(m[1]), std::stod(m[2]));
  if (!(size.minCoeff() > 0.0 && size.maxCoeff() < 20.0)) throw InputError(source, "board size must be in (0, 20) m");
  return size;
}

}  // namespace raves
