// readPointCloud: picks the reader by the file's extension.
#include "raves/io/point_cloud_io.hpp"

#include "raves/core/error.hpp"
#include "raves/io/cloud_readers.hpp"
#include "raves/io/text_tokens.hpp"

namespace raves {

PointCloud readPointCloud(const std::filesystem::path& path, const CloudReadOptions& options,
                          CloudReadReport* report) {
  const std::string ext = io_detail::toLower(path.extension().string());
  PointCloud cloud;
  if (ext == ".pcd") cloud = io_detail::readPcd(path, report);
  else if (ext == ".ply") cloud = io_detail::readPly(path, report);
  else if (ext == ".bin") cloud = io_detail::readBin(path, options.bin_fields, report);
  else throw InputError(path.string(), "unknown point cloud extension '" + ext + "' (expected .pcd, .ply or .bin)");
  cloud.checkConsistent();
  return cloud;
}

}  // namespace raves
