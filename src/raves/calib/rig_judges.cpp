#include "raves/calib/rig_judges.hpp"

#include <algorithm>

namespace raves {

RigJudges::RigJudges(const std::vector<std::unique_ptr<PairEvidence>>& evidence,
                     const std::vector<const ImageU8*>& images, const CameraModel& camera) {
  for (std::size_t i = 0; i < evidence.size(); ++i) {
    const PairEvidence& e = *evidence[i];
    search_coarse.push_back({&e.search_sample, &e.scorers.coarse});
    search_middle.push_back({&e.search_sample, &e.scorers.middle});
    search_fine.push_back({&e.search_sample, &e.scorers.fine});
    held_out_middle.push_back({&e.held_out_sample, &e.scorers.middle});
    held_out_fine.push_back({&e.held_out_sample, &e.scorers.fine});
    information.emplace_back(e.cloud, *images[i], camera);
  }
  informed = std::all_of(information.begin(), information.end(),
                         [](const IntensityInformation& i) { return i.usable(); });
}

double RigJudges::informationBits(const Eigen::Isometry3d& T) const {
  double sum = 0.0;
  for (const IntensityInformation& i : information) sum += i.bits(T).value_or(0.0);
  return sum / double(information.size());
}

}  // namespace raves
