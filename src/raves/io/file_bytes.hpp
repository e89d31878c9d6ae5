#pragma once
// Whole-file reads and writes that report failures as InputError (internal to the io module).
#include <filesystem>
#include <string>
#include <string_view>

namespace raves::io_detail {

/// The file's bytes. Throws InputError when it is missing, a directory or unreadable.
std::string readFileBytes(const std::filesystem::path& path);
/// Replaces the file with `bytes`. Throws InputError when it cannot be written.
void writeFileBytes(const std::filesystem::path& path, std::string_view bytes);

}  // namespace raves::io_detail
