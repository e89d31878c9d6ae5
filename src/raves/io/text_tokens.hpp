#pragma once
// Small text helpers shared by the header parsers (PCD, PLY) and the calibration-text readers.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace raves::io_detail {

std::vector<std::string_view> splitWhitespace(std::string_view text);
std::string_view trim(std::string_view text);
std::string toLower(std::string_view text);
bool startsWith(std::string_view text, std::string_view prefix);

/// The whole token as a number (accepts nan / inf), or nothing.
std::optional<double> parseDouble(std::string_view token);
/// The whole token as a non-negative integer no larger than `max`, or nothing.
std::optional<unsigned long long> parseUnsigned(std::string_view token, unsigned long long max);

}  // namespace raves::io_detail
