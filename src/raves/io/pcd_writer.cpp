// PCD v0.7 writer in all three encodings; what readPcd reads back exactly.
#include <liblzf/lzf.h>

#include <cstring>
#include <stdexcept>

#include "raves/core/error.hpp"
#include "raves/io/cloud_columns.hpp"
#include "raves/io/file_bytes.hpp"
#include "raves/io/pcd_header.hpp"
#include "raves/io/point_cloud_io.hpp"

namespace raves {

namespace {

std::string header(const std::vector<io_detail::OutColumn>& columns, std::size_t n, const char* data) {
  std::vector<io_detail::PcdFieldSpec> fields;
  for (const auto& col : columns) fields.push_back({col.name, col.type});
  return io_detail::pcdHeader(fields, n, data);
}

/// binary_compressed: the columns one after another (struct of arrays), LZF-compressed, behind two sizes.
std::string compressedBody(const std::vector<io_detail::OutColumn>& columns, std::size_t n,
                           const std::filesystem::path& path) {
  std::string raw;
  for (const auto& col : columns) raw += io_detail::packRecords({col}, n);
  if (raw.size() > 0xffffffffu) throw InputError(path.string(), "cloud too large for binary_compressed PCD");
  // LZF never grows data by more than about 1/32; the margin covers that and tiny inputs.
  std::string compressed(raw.size() + raw.size() / 16 + 64, '\0');
  unsigned size = raw.empty() ? 0 : lzf_compress(raw.data(), unsigned(raw.size()), compressed.data(), unsigned(compressed.size()));
  if (!raw.empty() && size == 0) throw std::logic_error("lzf_compress: output buffer too small");
  const std::uint32_t sizes[2] = {size, std::uint32_t(raw.size())};
  std::string body(8, '\0');
  std::memcpy(body.data(), sizes, 8);
  return body + compressed.substr(0, size);
}

}  // namespace

void writePcd(const std::filesystem::path& path, const PointCloud& cloud, PcdEncoding encoding) {
  cloud.checkConsistent();
  const auto columns = io_detail::cloudColumns(cloud, true);
  const std::size_t n = cloud.size();
  std::string out;
  switch (encoding) {
    case PcdEncoding::Ascii:
      out = header(columns, n, "ascii");
      for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t c = 0; c < columns.size(); ++c) {
          if (c) out += ' ';
          io_detail::appendText(out, columns[c], i);
        }
        out += '\n';
      }
      break;
    case PcdEncoding::Binary: out = header(columns, n, "binary") + io_detail::packRecords(columns, n); break;
    case PcdEncoding::BinaryCompressed:
      out = header(columns, n, "binary_compressed") + compressedBody(columns, n, path);
      break;
  }
  io_detail::writeFileBytes(path, out);
}

}  // namespace raves
