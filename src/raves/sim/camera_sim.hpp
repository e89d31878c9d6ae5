#pragma once
// The simulated cameras and their image formation: ray casting through the camera model (so the image has
// exactly the model's lens distortion), sun or room lights with hard shadows, hemispherical ambient, sky and
// haze, then auto-exposure, vignetting, shot and read noise, gamma and 8-bit quantisation. Edges (a change of
// primitive or a strong change of brightness between neighbours) are anti-aliased with 2 x 2 supersampling.
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "raves/core/camera.hpp"
#include "raves/core/image.hpp"
#include "raves/sim/ray_caster.hpp"

namespace raves::sim {

enum class CameraKind { Pinhole, Fullframe, Fisheye };

CameraKind parseCameraKind(const std::string& name);  ///< "pinhole", "fullframe", "fisheye"; InputError otherwise
std::string cameraKindName(CameraKind kind);

/// pinhole: 1280 x 720, 70 deg horizontal, mild radial-tangential distortion; fullframe: 6000 x 4000
/// (24 MP, a 35 mm lens on a full-frame sensor); fisheye: 1280 x 1024 equidistant, 190 deg image circle.
/// `image_scale` resizes; `width`, when given, wins and sets the scale to width / native width.
std::unique_ptr<CameraModel> makeCamera(CameraKind kind, double image_scale = 1.0, std::optional<int> width = std::nullopt);

struct CameraSimOptions {
  bool noise = true;       ///< shot and read noise
  bool vignetting = true;
  double exposure_ev = 0;  ///< offset from auto-exposure, in stops
  std::uint64_t seed = 0;
  double time = 0;         ///< exposure time (where the movers are)
};

/// A BGR image of the scene seen by `camera` at `T_world_camera` (camera frame: x right, y down, z forward).
ImageU8 renderImage(const RayCaster& caster, const CameraModel& camera, const Eigen::Isometry3d& T_world_camera,
                    const CameraSimOptions& options);

}  // namespace raves::sim
