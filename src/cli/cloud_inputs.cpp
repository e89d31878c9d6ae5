#include "cloud_inputs.hpp"

#include <glob.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>

#include "raves/core/error.hpp"

namespace raves::cli {
namespace {

bool isCloudFile(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  return std::filesystem::is_regular_file(path) && (ext == ".pcd" || ext == ".ply" || ext == ".bin");
}

std::vector<std::string> globbed(const std::string& pattern) {
  glob_t matches{};
  std::vector<std::string> out;
  if (::glob(pattern.c_str(), 0, nullptr, &matches) == 0)
    for (std::size_t i = 0; i < matches.gl_pathc; ++i) out.emplace_back(matches.gl_pathv[i]);
  ::globfree(&matches);
  return out;  // glob sorts its matches
}

}  // namespace

std::vector<std::string> expandCloudArguments(const std::vector<std::string>& arguments) {
  std::vector<std::string> files;
  for (const std::string& argument : arguments) {
    std::vector<std::string> found;
    if (std::filesystem::is_directory(argument)) {
      for (const auto& entry : std::filesystem::directory_iterator(argument))
        if (isCloudFile(entry.path())) found.push_back(entry.path().string());
      std::sort(found.begin(), found.end());
    } else if (argument.find_first_of("*?[") != std::string::npos && !std::filesystem::exists(argument)) {
      for (const std::string& match : globbed(argument))
        if (isCloudFile(match)) found.push_back(match);
    } else {
      files.push_back(argument);  // a plain file: the reader reports it when missing
      continue;
    }
    if (found.empty()) throw InputError(argument, "no .pcd, .ply or .bin point cloud files match");
    files.insert(files.end(), found.begin(), found.end());
  }
  return files;
}

std::vector<PointCloud> readClouds(const std::vector<std::string>& paths, const CloudReadOptions& read) {
  std::vector<PointCloud> clouds;
  for (const std::string& path : paths) {
    CloudReadReport report;
    clouds.push_back(readPointCloud(path, read, &report));
    if (report.dropped_non_finite > 0) spdlog::info("{}: dropped {} non-finite points", path, report.dropped_non_finite);
  }
  return clouds;
}

}  // namespace raves::cli
