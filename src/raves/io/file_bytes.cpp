#include "raves/io/file_bytes.hpp"

#include <fstream>
#include <system_error>

#include "raves/core/error.hpp"

namespace raves::io_detail {

std::string readFileBytes(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path.string(), "no such file");
  if (std::filesystem::is_directory(path, ec)) throw InputError(path.string(), "is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot open for reading");
  // The size comes from the file system, so the buffer is bounded by what is really on disk.
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(path.string(), "cannot determine the file size");
  std::string bytes(size, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  if (static_cast<std::uintmax_t>(in.gcount()) != size) throw InputError(path.string(), "read failed");
  return bytes;
}

void writeFileBytes(const std::filesystem::path& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(path.string(), "cannot open for writing");
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw InputError(path.string(), "write failed");
}

}  // namespace raves::io_detail
