#pragma once
// Weighted, robust Levenberg-Marquardt on SE(3) over point and line factors (the paper's Eq. 7:
// xi = (J^T W J)^-1 J^T W e, iterated), with the feature-distribution weights and a Huber kernel.
#include <Eigen/Geometry>
#include <vector>

#include "raves/calib/distribution.hpp"
#include "raves/calib/factors.hpp"

namespace raves {

struct FactorSet {
  std::vector<PointFactor> points;
  std::vector<LineFactor> lines;
  std::size_t size() const { return points.size() + lines.size(); }
};

struct OptimiserOptions {
  int max_iterations = 30;
  double huber_px = 2.0;              ///< residuals beyond this many pixels are down-weighted linearly
  bool distribution_weights = true;   ///< off: every feature weighs 1 (the paper's ablation)
  double step_tolerance = 1e-9;       ///< stop when the update is this small (radians / metres)
  bool rotation_only = false;         ///< hold the translation (of the camera centre) fixed
};

struct OptimisationResult {
  Eigen::Isometry3d T_camera_lidar = Eigen::Isometry3d::Identity();
  Matrix6d hessian = Matrix6d::Zero();   ///< J^T W J at the solution (weights and kernel included)
  Matrix6d covariance = Matrix6d::Zero();
  double initial_cost = 0.0, final_cost = 0.0;
  double rms_px = 0.0;                   ///< weighted RMS of the residuals at the solution
  int iterations = 0;
  std::size_t active = 0;                ///< factors that project into the image at the solution
  DistributionAnalysis analysis;         ///< at the solution, over the active factors
  std::vector<Linearization> linearizations;  ///< of the active factors, in analysis order
  std::vector<FeatureKind> kinds;             ///< kind of each active factor
  std::vector<int> pairs;                     ///< (cloud, image) pair of each active factor
};

OptimisationResult optimise(const FactorSet& factors, const CameraModel& camera, const Eigen::Isometry3d& initial,
                            const OptimiserOptions& options = {});

}  // namespace raves
