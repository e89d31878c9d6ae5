#pragma once
// Rays and their hits, shared by the ray caster and the primitive intersection routines.
#include <Eigen/Core>

namespace raves::sim {

struct Ray {
  Eigen::Vector3f origin;
  Eigen::Vector3f direction;  ///< unit
  float time = 0.0f;          ///< seconds from the image exposure: where the movers are
};

struct Hit {
  float distance = 0.0f;
  Eigen::Vector3f normal;  ///< unit, world frame, facing the ray's origin
  Eigen::Vector2f uv;      ///< texture coordinates in metres
  int material = 0;
  int primitive = 0;       ///< static index, or primitives.size() + mover index
};

}  // namespace raves::sim
