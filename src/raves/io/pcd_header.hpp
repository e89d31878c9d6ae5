#pragma once
// The text header of a PCD v0.7 file, shared by the writer and by the bag module's copies of recorded clouds
// (internal).
#include <cstddef>
#include <string>
#include <vector>

#include "raves/io/scalar_type.hpp"

namespace raves::io_detail {

struct PcdFieldSpec {
  std::string name;
  ScalarType type;
  std::size_t count = 1;
};

/// The header of an unorganised cloud (WIDTH `points`, HEIGHT 1) whose DATA line reads `data` ("binary", ...).
std::string pcdHeader(const std::vector<PcdFieldSpec>& fields, std::size_t points, const char* data);

}  // namespace raves::io_detail
