#pragma once
// Progress of long stages: one rewritten line on a terminal, one line per stage otherwise; silent with --quiet.
#include <string>

namespace raves::cli {

class Progress {
 public:
  Progress();
  void update(const std::string& stage, double fraction);
  void finish();

 private:
  bool terminal_;
  bool enabled_;
  std::string stage_;
  int last_percent_ = -1;
};

}  // namespace raves::cli
