#pragma once
// How a pose is judged over every (cloud, image) pair of one rig: the alignment of LiDAR edges with image edges,
// on the search's sample at the search's three blurs and on the held-out edges (which no refinement fits) at the
// middle and finest, and, where every cloud has intensity, the mutual information of intensity and grey.
#include <memory>
#include <vector>

#include "raves/calib/alignment_score.hpp"
#include "raves/calib/intensity_information.hpp"
#include "raves/calib/pair_evidence.hpp"

namespace raves {

/// Holds pointers into the evidence, which must outlive it.
struct RigJudges {
  RigJudges(const std::vector<std::unique_ptr<PairEvidence>>& evidence, const std::vector<const ImageU8*>& images,
            const CameraModel& camera);

  std::vector<ScoredEdges> search_coarse, search_middle, search_fine, held_out_middle, held_out_fine;
  std::vector<IntensityInformation> information;  ///< one per pair
  bool informed = false;                          ///< every pair's information is usable

  /// The pairs' mean information at T (bits; a pair seeing too few points counts 0).
  double informationBits(const Eigen::Isometry3d& T_camera_lidar) const;
};

}  // namespace raves
