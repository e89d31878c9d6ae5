#pragma once
// Base64 (RFC 4648, with padding), for images embedded in HTML as data: URIs.
#include <string>
#include <string_view>

namespace raves {

std::string base64Encode(std::string_view bytes);

}  // namespace raves
