#pragma once
// A checkerboard's known geometry, as given on the command line: inner corners COLSxROWS and the square size,
// optionally the outer board size (the printed pattern is assumed centred on the board).
#include <Eigen/Core>
#include <optional>
#include <string>

namespace raves {

struct CheckerboardSpec {
  int cols = 0, rows = 0;  ///< inner corners along the board's width and height
  double square_m = 0.0;
  std::optional<Eigen::Vector2d> board_size_m;  ///< outer width x height; absent: fitted to the points
};

/// "8x6:0.07" (inner corners and square size). Throws InputError naming `source` on anything else.
CheckerboardSpec parseCheckerboardSpec(const std::string& text, const std::string& source = "--checkerboard");
/// "0.767x0.626" (metres). Throws InputError naming `source`.
Eigen::Vector2d parseBoardSize(const std::string& text, const std::string& source = "--board-size");

}  // namespace raves
