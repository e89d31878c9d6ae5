#include "raves/io/pcd_header.hpp"

namespace raves::io_detail {

std::string pcdHeader(const std::vector<PcdFieldSpec>& fields, std::size_t points, const char* data) {
  std::string names, sizes, types, counts;
  for (const PcdFieldSpec& f : fields) {
    const char type = f.type.kind == ScalarType::Float ? 'F' : f.type.kind == ScalarType::Unsigned ? 'U' : 'I';
    names.append(" ").append(f.name);
    sizes.append(" ").append(std::to_string(f.type.size));
    types.append(" ").push_back(type);
    counts.append(" ").append(std::to_string(f.count));
  }
  return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS" + names + "\nSIZE" + sizes + "\nTYPE" + types +
         "\nCOUNT" + counts + "\nWIDTH " + std::to_string(points) + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " +
         std::to_string(points) + "\nDATA " + data + "\n";
}

}  // namespace raves::io_detail
