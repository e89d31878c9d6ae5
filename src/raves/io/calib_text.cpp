#include "raves/io/calib_text.hpp"

#include "raves/core/error.hpp"
#include "raves/io/text_tokens.hpp"

namespace raves::io_detail {

CalibText parseCalibText(const std::string& text) {
  CalibText calib;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string_view line(text.data() + pos, end - pos);
    pos = end + 1;
    const std::size_t colon = line.find(':');
    if (colon == std::string_view::npos) continue;
    const std::string_view key = trim(line.substr(0, colon));
    if (key.empty() || key.find_first_of(" \t") != std::string_view::npos) continue;
    std::vector<double> values;
    bool numeric = true;
    for (const auto token : splitWhitespace(line.substr(colon + 1))) {
      const auto v = parseDouble(token);
      if (!v) {
        numeric = false;
        break;
      }
      values.push_back(*v);
    }
    if (numeric && !values.empty()) calib.emplace(std::string(key), std::move(values));
  }
  return calib;
}

bool hasCalibEntry(const CalibText& calib, const std::string& key, std::size_t n) {
  const auto it = calib.find(key);
  return it != calib.end() && it->second.size() == n;
}

Eigen::MatrixXd calibMatrix(const CalibText& calib, const std::string& key, int rows, int cols,
                            const std::string& source) {
  const auto it = calib.find(key);
  if (it == calib.end()) throw InputError(source, "no '" + key + ":' line");
  if (it->second.size() != std::size_t(rows * cols))
    throw InputError(source, "'" + key + "' has " + std::to_string(it->second.size()) + " values, expected " +
                                 std::to_string(rows * cols));
  Eigen::MatrixXd m(rows, cols);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) m(r, c) = it->second[std::size_t(r * cols + c)];
  if (!m.allFinite()) throw InputError(source, "'" + key + "' has non-finite values");
  return m;
}

bool isKittiCalib(const CalibText& calib) {
  return calib.count("P2") && (calib.count("Tr_velo_to_cam") || calib.count("Tr"));
}

bool isOpenCalibText(const CalibText& calib) { return calib.count("K") && calib.count("T"); }

}  // namespace raves::io_detail
