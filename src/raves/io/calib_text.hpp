#pragma once
// "KEY: n n n ..." calibration text, the form of KITTI's calib/*.txt and OpenCalib's calib.txt (internal).
#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

namespace raves::io_detail {

using CalibText = std::map<std::string, std::vector<double>>;

/// Every line whose values are all numbers, by key; lines of other forms are ignored.
CalibText parseCalibText(const std::string& text);
/// `key` as a rows x cols matrix (row-major); InputError naming `source` when absent or of another size.
Eigen::MatrixXd calibMatrix(const CalibText& calib, const std::string& key, int rows, int cols,
                            const std::string& source);
/// Whether `key` is present with exactly `n` values.
bool hasCalibEntry(const CalibText& calib, const std::string& key, std::size_t n);

/// KITTI object calibration: has P2 (3x4) and Tr_velo_to_cam (or the odometry's Tr).
bool isKittiCalib(const CalibText& calib);
/// OpenCalib calib.txt: K (3x3) and T (3x4).
bool isOpenCalibText(const CalibText& calib);

}  // namespace raves::io_detail
