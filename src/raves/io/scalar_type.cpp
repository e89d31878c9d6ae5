#include "raves/io/scalar_type.hpp"

namespace raves::io_detail {

std::optional<ScalarType> pcdScalarType(char type, unsigned long long size) {
  const bool integer_size = size == 1 || size == 2 || size == 4 || size == 8;
  switch (type) {
    case 'F': case 'f':
      if (size == 4 || size == 8) return ScalarType{ScalarType::Float, int(size)};
      return std::nullopt;
    case 'U': case 'u':
      if (integer_size) return ScalarType{ScalarType::Unsigned, int(size)};
      return std::nullopt;
    case 'I': case 'i':
      if (integer_size) return ScalarType{ScalarType::Signed, int(size)};
      return std::nullopt;
    default: return std::nullopt;
  }
}

std::optional<ScalarType> plyScalarType(std::string_view n) {
  if (n == "char" || n == "int8") return ScalarType{ScalarType::Signed, 1};
  if (n == "uchar" || n == "uint8") return ScalarType{ScalarType::Unsigned, 1};
  if (n == "short" || n == "int16") return ScalarType{ScalarType::Signed, 2};
  if (n == "ushort" || n == "uint16") return ScalarType{ScalarType::Unsigned, 2};
  if (n == "int" || n == "int32") return ScalarType{ScalarType::Signed, 4};
  if (n == "uint" || n == "uint32") return ScalarType{ScalarType::Unsigned, 4};
  if (n == "float" || n == "float32") return ScalarType{ScalarType::Float, 4};
  if (n == "double" || n == "float64") return ScalarType{ScalarType::Float, 8};
  return std::nullopt;
}

}  // namespace raves::io_detail
