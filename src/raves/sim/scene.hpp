#pragma once
// A simulated world: analytic primitives (each in its own local frame), their materials, the lights and the
// sky. World frame: z up, ground at z = 0. Moving primitives carry a velocity and are displaced by
// velocity * t at time t (seconds from the image exposure).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "raves/sim/texture.hpp"

namespace raves::sim {

enum class Shape : std::uint8_t {
  Quad,       ///< local z = 0, |x| <= size.x, |y| <= size.y; two-sided; uv = local (x, y)
  Box,        ///< |local| <= size (half extents); uv = the face's in-plane local coordinates
  Cylinder,   ///< axis local z, radius size.x, 0 <= z <= size.z, angles within [arc_begin, arc_end]; open
              ///< cylinders (curved walls) are two-sided and have no caps; uv = (arc length, z)
  Ellipsoid,  ///< radii size; uv = (longitude * size.x, z)
};

struct Primitive {
  Shape shape = Shape::Box;
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();  ///< world from local
  Eigen::Vector3f position = Eigen::Vector3f::Zero();      ///< local origin in the world
  Eigen::Vector3f size = Eigen::Vector3f::Ones();
  float arc_begin = -3.14159265f, arc_end = 3.14159265f;
  bool caps = true;  ///< cylinders only
  int material = 0;
  Eigen::Vector3f velocity = Eigen::Vector3f::Zero();  ///< metres per second, for movers
};

struct PointLight {
  Eigen::Vector3f position;
  Eigen::Vector3f power;  ///< linear RGB radiant intensity (irradiance at 1 m, facing)
};

struct Scene {
  std::string kind;  ///< "indoor", "outdoor", "semi-structured"
  std::vector<Primitive> primitives;  ///< static ones go into the acceleration structure
  std::vector<Primitive> movers;      ///< tested one by one at the ray's time
  std::vector<Material> materials;
  std::vector<std::string> labels;    ///< one per static primitive: what it depicts ("car", "pole", ...)

  bool has_sun = false;
  Eigen::Vector3f sun_direction = Eigen::Vector3f::UnitZ();  ///< unit, towards the sun
  Eigen::Vector3f sun_colour = Eigen::Vector3f::Zero();
  std::vector<PointLight> lights;
  Eigen::Vector3f ambient = Eigen::Vector3f::Constant(0.1f);  ///< sky or room ambient irradiance
  bool has_sky = false;       ///< rays that hit nothing see a sky (else black)
  std::uint64_t sky_seed = 0;

  int addMaterial(const Material& m) {
    materials.push_back(m);
    return int(materials.size()) - 1;
  }
  void add(const Primitive& p, const std::string& label) {
    primitives.push_back(p);
    labels.push_back(label);
  }
};

/// Axis-aligned world bounds of a primitive at time zero.
void primitiveBounds(const Primitive& p, Eigen::Vector3f& lo, Eigen::Vector3f& hi);

/// Rotation about world z by `yaw` radians (placements on the ground).
Eigen::Matrix3f yawRotation(float yaw);
/// A rotation whose local z axis is `axis` (unit), with local x as close to `hint` as possible.
Eigen::Matrix3f frameWithZ(const Eigen::Vector3f& axis, const Eigen::Vector3f& hint = Eigen::Vector3f::UnitZ());

}  // namespace raves::sim
