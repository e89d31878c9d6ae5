#pragma once
// The one exception type for bad input: its message names the file (or option) and says what is wrong,
// so the command line can print it as a single line.
#include <stdexcept>
#include <string>

namespace raves {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& source, const std::string& reason) : std::runtime_error(source + ": " + reason) {}
};

}  // namespace raves
