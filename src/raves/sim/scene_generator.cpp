#include "raves/sim/scene_generator.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "raves/core/error.hpp"

namespace raves::sim {
namespace {

using V3 = Eigen::Vector3f;
constexpr float kPi = std::numbers::pi_v<float>;

// Places primitives and invents materials, all from one generator so a seed fixes the whole scene.
class Builder {
 public:
  Builder(Scene& scene, Rng& rng) : s_(scene), rng_(rng) {}

  float u(float lo, float hi) { return float(rng_.uniform(lo, hi)); }
  bool chance(double p) { return rng_.chance(p); }
  int integer(int lo, int hi) { return rng_.integer(lo, hi); }

  // ---- materials (linear RGB albedo; reflectivity at 905 nm) ----
  int material(Pattern pattern, V3 a, V3 b, float scale, float reflectivity, float gain, float param = 0.5f,
               float grain = 0.08f) {
    Material m;
    m.pattern = pattern;
    m.colour_a = a;
    m.colour_b = b;
    m.scale = scale;
    m.param = param;
    m.grain = grain;
    m.seed = rng_.next();
    m.reflectivity = reflectivity;
    m.reflectivity_gain = gain;
    return s_.addMaterial(m);
  }
  V3 jitter(V3 c, float amount = 0.15f) {
    return c.cwiseProduct(V3(1 + u(-amount, amount), 1 + u(-amount, amount), 1 + u(-amount, amount)));
  }
  V3 paint() {  // car paints and furniture: saturated or neutral
    static const V3 palette[] = {{0.6f, 0.05f, 0.04f}, {0.05f, 0.1f, 0.35f}, {0.7f, 0.7f, 0.68f}, {0.03f, 0.03f, 0.03f},
                                 {0.3f, 0.32f, 0.33f}, {0.55f, 0.45f, 0.1f}, {0.1f, 0.3f, 0.12f}, {0.8f, 0.8f, 0.8f}};
    return jitter(palette[integer(0, 7)], 0.1f);
  }
  int poster() {
    // Print is often invisible to the LiDAR (gain 0) or of opposite contrast (gain > 0 for dark ink on a
    // dark-reflecting paper): both occur on real posters and keep a method from trusting intensity = grey.
    const float gain = chance(0.4) ? 0.0f : chance(0.5) ? -0.4f : 0.35f;
    if (chance(0.5))
      return material(Pattern::Text, jitter(V3(0.8f, 0.78f, 0.7f)), paint() * 0.5f, u(0.02f, 0.06f), 0.5f, gain,
                      u(0.3f, 0.6f), 0.03f);
    return material(Pattern::Noise, paint(), paint(), u(0.05f, 0.3f), 0.45f, gain, 0.5f, 0.1f);
  }
  int retroSign() {
    Material m;
    m.pattern = Pattern::Text;
    m.colour_a = jitter(chance(0.5) ? V3(0.75f, 0.75f, 0.7f) : V3(0.05f, 0.3f, 0.08f), 0.1f);
    m.colour_b = V3(0.02f, 0.02f, 0.02f);
    m.scale = u(0.06f, 0.12f);
    m.param = 0.5f;
    m.seed = rng_.next();
    m.reflectivity = 2.5f;  // retro-reflective sheeting
    m.reflectivity_gain = -1.5f;
    m.retro = true;
    return s_.addMaterial(m);
  }

  // ---- primitives ----
  static Primitive primitive(Shape shape, const Eigen::Matrix3f& R, V3 position, V3 size, int mat) {
    Primitive p;
    p.shape = shape;
    p.rotation = R;
    p.position = position;
    p.size = size;
    p.material = mat;
    return p;
  }
  void box(V3 centre, V3 half, float yaw, int mat, const char* label) {
    s_.add(primitive(Shape::Box, yawRotation(yaw), centre, half, mat), label);
  }
  void quad(V3 centre, const Eigen::Matrix3f& R, float hx, float hy, int mat, const char* label) {
    s_.add(primitive(Shape::Quad, R, centre, V3(hx, hy, 0), mat), label);
  }
  void cylinder(V3 base, V3 axis, float r, float h, int mat, const char* label, bool caps = true,
                float arc_begin = -kPi, float arc_end = kPi) {
    Primitive p = primitive(Shape::Cylinder, frameWithZ(axis, V3::UnitX()), base, V3(r, r, h), mat);
    p.caps = caps;
    p.arc_begin = arc_begin;
    p.arc_end = arc_end;
    s_.add(p, label);
  }
  void ellipsoid(V3 centre, V3 radii, float yaw, int mat, const char* label) {
    s_.add(primitive(Shape::Ellipsoid, yawRotation(yaw), centre, radii, mat), label);
  }
  // Upright things on walls: local z = `normal` (horizontal), local y up, local x along the wall.
  static Eigen::Matrix3f wallFrame(V3 normal) {
    Eigen::Matrix3f R;
    R.col(2) = normal.normalized();
    R.col(1) = V3::UnitZ();
    R.col(0) = R.col(1).cross(R.col(2));
    return R;
  }

  // ---- compound objects ----
  void car(V3 ground_centre, float yaw, int body_mat) {
    const float L = u(3.9f, 4.8f), W = u(1.7f, 1.9f), H = u(0.7f, 0.85f);
    const Eigen::Matrix3f R = yawRotation(yaw);
    const int glass_mat = material(Pattern::Noise, V3(0.03f, 0.04f, 0.05f), V3(0.12f, 0.14f, 0.16f), 0.8f, 0.04f, 0.0f);
    const int tyre_mat = material(Pattern::Solid, V3(0.02f, 0.02f, 0.02f), V3::Zero(), 1.0f, 0.04f, 0.0f);
    const int plate_mat = retroSign();
    box(ground_centre + V3(0, 0, 0.35f + H / 2), V3(L / 2, W / 2, H / 2), yaw, body_mat, "car");
    box(ground_centre + R * V3(-0.2f, 0, 0) + V3(0, 0, 0.35f + H + 0.28f), V3(L * 0.27f, W * 0.45f, 0.28f), yaw,
        glass_mat, "car window");
    for (float sx : {-1.0f, 1.0f})
      for (float sy : {-1.0f, 1.0f})
        cylinder(ground_centre + R * V3(sx * L * 0.32f, sy * W / 2, 0.33f), R * V3(0, sy, 0), 0.33f, 0.12f, tyre_mat,
                 "wheel");
    // Number plates at both ends: small and very bright to the LiDAR.
    for (float sx : {-1.0f, 1.0f})
      quad(ground_centre + R * V3(sx * (L / 2 + 0.01f), 0, 0.55f), frameWithZ(R * V3(sx, 0, 0), V3::UnitZ()), 0.05f,
           0.26f, plate_mat, "number plate");
  }
  void tree(V3 base, float height, int bark, int leaves) {
    const float trunk = u(0.12f, 0.25f);
    cylinder(base, V3::UnitZ(), trunk, height * 0.6f, bark, "tree trunk");
    const int blobs = integer(3, 6);
    for (int i = 0; i < blobs; ++i) {
      const float r = height * u(0.18f, 0.3f);
      ellipsoid(base + V3(u(-0.6f, 0.6f), u(-0.6f, 0.6f), height * u(0.6f, 0.85f)), V3(r, r, r * u(0.7f, 1.0f)),
                u(0, 2 * kPi), leaves, "tree crown");
    }
  }
  void pole(V3 base, float height, int mat, bool with_sign) {
    cylinder(base, V3::UnitZ(), u(0.04f, 0.08f), height, mat, "pole");
    if (!with_sign) return;
    const float yaw = u(0, 2 * kPi);
    const V3 normal(std::cos(yaw), std::sin(yaw), 0);
    const V3 centre = base + V3(0, 0, height - 0.4f) + normal * 0.08f;
    if (chance(0.5))
      quad(centre, wallFrame(normal), u(0.3f, 0.5f), u(0.2f, 0.35f), retroSign(), "sign");
    else
      cylinder(centre, normal, u(0.3f, 0.4f), 0.02f, retroSign(), "sign");
  }

  Scene& s_;
  Rng& rng_;
};

void outdoor(Builder& b, GeneratedScene& out) {
  Scene& s = b.s_;
  const bool parking = b.chance(0.4);
  const int asphalt = b.material(Pattern::Noise, V3(0.09f, 0.09f, 0.09f), V3(0.2f, 0.2f, 0.19f), 0.5f, 0.12f, 0.1f, 0.5f, 0.2f);
  b.quad(V3(0, 0, 0), Eigen::Matrix3f::Identity(), 200, 200, asphalt, "ground");
  // Lane or bay markings: paint is brighter than asphalt for both sensors (glass beads make it retro-ish).
  const int marking = b.material(Pattern::Stripes, V3(0.75f, 0.75f, 0.7f), V3(0.75f, 0.75f, 0.7f), 1.0f, 0.7f, 0.0f);
  const int kerb = b.material(Pattern::Noise, V3(0.35f, 0.34f, 0.32f), V3(0.5f, 0.5f, 0.48f), 0.3f, 0.35f, 0.1f);
  const int pavement = b.material(Pattern::Tiles, V3(0.4f, 0.38f, 0.36f), V3(0.2f, 0.2f, 0.2f), 0.4f, 0.3f, -0.15f, 0.04f);
  const int metal = b.material(Pattern::Noise, V3(0.3f, 0.3f, 0.32f), V3(0.45f, 0.45f, 0.45f), 2.0f, 0.35f, 0.0f);
  const int bark = b.material(Pattern::Wood, V3(0.08f, 0.05f, 0.03f), V3(0.15f, 0.1f, 0.06f), 0.1f, 0.35f, 0.1f);
  const int leaves = b.material(Pattern::Foliage, V3(0.03f, 0.08f, 0.02f), V3(0.12f, 0.22f, 0.05f), 0.25f, 0.55f,
                                0.2f, 0.5f, 0.3f);  // vegetation is bright in the near infrared
  const float road_half = parking ? 3.0f : b.u(3.5f, 5.0f);
  if (!parking) {
    for (float x = -60; x < 80; x += 6.0f)
      b.quad(V3(x, 0, 0.002f), Eigen::Matrix3f::Identity(), 1.5f, 0.07f, marking, "lane marking");
    for (float side : {-1.0f, 1.0f}) {
      b.box(V3(10, side * (road_half + 0.1f), 0.075f), V3(90, 0.1f, 0.075f), 0, kerb, "kerb");
      b.box(V3(10, side * (road_half + 1.7f), 0.07f), V3(90, 1.5f, 0.07f), 0, pavement, "pavement");
    }
  }
  // Parked cars: along the kerbs of a street, in rows of bays on a parking lot.
  for (float side : {-1.0f, 1.0f}) {
    for (float x = -25; x < 50;) {
      const float bay_y = parking ? side * b.u(4.5f, 5.5f) : side * (road_half - 1.1f);
      if (b.chance(parking ? 0.7 : 0.55)) {
        const float yaw = parking ? kPi / 2 + b.u(-0.08f, 0.08f) : b.u(-0.05f, 0.05f);
        b.car(V3(x, bay_y, 0), yaw, b.material(Pattern::Noise, b.paint(), b.paint() * 0.6f, 3.0f, b.u(0.15f, 0.5f), 0.05f));
        if (parking)
          b.quad(V3(x + 1.35f, bay_y, 0.002f), Eigen::Matrix3f::Identity(), 0.06f, 2.4f, marking, "bay marking");
      }
      x += parking ? 2.7f : b.u(5.0f, 7.5f);
    }
  }
  // Buildings: facades with windows, brick or plaster, beyond the pavements.
  for (float side : {-1.0f, 1.0f}) {
    for (float x = -40; x < 90;) {
      const float len = b.u(8, 20), depth = b.u(8, 15), height = b.u(6, 18);
      const float y = side * (road_half + (parking ? b.u(10, 18) : 3.3f) + depth / 2);
      int facade;
      if (b.chance(0.5))
        facade = b.material(Pattern::Windows, b.jitter(V3(0.5f, 0.45f, 0.38f), 0.3f), V3(0.04f, 0.05f, 0.06f), b.u(2.8f, 3.4f),
                            0.45f, -0.7f);  // glass returns little
      else
        facade = b.material(Pattern::Bricks, b.jitter(V3(0.35f, 0.12f, 0.07f), 0.2f), V3(0.5f, 0.48f, 0.45f), 0.075f, 0.3f, 0.15f);
      b.box(V3(x + len / 2, y, height / 2), V3(len / 2, depth / 2, height / 2), 0, facade, "building");
      x += len + (b.chance(0.3) ? b.u(3, 10) : 0.3f);
    }
  }
  // Street furniture: poles with signs, lamp posts, trees on the pavements.
  for (int i = 0; i < 14; ++i) {
    const float side = b.chance(0.5) ? 1.0f : -1.0f;
    const V3 base(b.u(-20, 60), side * (road_half + b.u(0.5f, 2.5f)), parking ? 0.0f : 0.14f);
    if (b.chance(0.5))
      b.pole(base, b.u(2.2f, 6.0f), metal, b.chance(0.6));
    else
      b.tree(base, b.u(4, 9), bark, leaves);
  }
  s.has_sky = true;
  s.has_sun = true;
  const float sun_az = b.u(0, 2 * kPi), sun_el = b.u(0.35f, 1.1f);
  s.sun_direction = V3(std::cos(sun_el) * std::cos(sun_az), std::cos(sun_el) * std::sin(sun_az), std::sin(sun_el));
  s.sun_colour = V3(1.0f, 0.95f, 0.85f) * b.u(2.5f, 3.5f);
  s.ambient = V3(0.45f, 0.5f, 0.6f) * b.u(0.5f, 0.8f);
  out.rig_height = 1.75;
}

void indoor(Builder& b, GeneratedScene& out) {
  Scene& s = b.s_;
  const float back = b.u(1.5f, 2.5f), front = b.u(5, 9), half_w = b.u(2.5f, 4.5f), height = b.u(2.6f, 3.2f);
  const float cx = (front - back) / 2;
  const int floor_mat = b.chance(0.5) ? b.material(Pattern::Tiles, b.jitter(V3(0.5f, 0.48f, 0.45f)), V3(0.15f, 0.15f, 0.15f),
                                                    b.u(0.3f, 0.6f), 0.4f, -0.2f, 0.03f)
                                      : b.material(Pattern::Wood, V3(0.25f, 0.13f, 0.06f), V3(0.4f, 0.25f, 0.12f), 0.12f, 0.35f, 0.1f);
  b.quad(V3(cx, 0, 0), Eigen::Matrix3f::Identity(), (front + back) / 2, half_w, floor_mat, "floor");
  const int ceiling = b.material(Pattern::Tiles, V3(0.8f, 0.8f, 0.78f), V3(0.5f, 0.5f, 0.5f), 0.6f, 0.7f, 0.0f, 0.015f);
  b.quad(V3(cx, 0, height), Eigen::Matrix3f::Identity(), (front + back) / 2, half_w, ceiling, "ceiling");
  struct Wall {
    V3 centre, normal;  // normal points into the room
    float half_len;
  };
  const Wall walls[] = {{V3(front, 0, height / 2), V3(-1, 0, 0), half_w},
                        {V3(-back, 0, height / 2), V3(1, 0, 0), half_w},
                        {V3(cx, half_w, height / 2), V3(0, -1, 0), (front + back) / 2},
                        {V3(cx, -half_w, height / 2), V3(0, 1, 0), (front + back) / 2}};
  const int door_mat = b.material(Pattern::Wood, b.jitter(V3(0.35f, 0.2f, 0.1f), 0.3f), V3(0.5f, 0.32f, 0.16f), 0.2f, 0.4f, 0.05f);
  const int frame_mat = b.material(Pattern::Solid, V3(0.85f, 0.85f, 0.82f), V3::Zero(), 1, 0.75f, 0);
  const int shelf_mat = b.material(Pattern::Wood, b.jitter(V3(0.4f, 0.28f, 0.15f)), V3(0.55f, 0.4f, 0.25f), 0.1f, 0.45f, 0.1f);
  for (const Wall& w : walls) {
    const bool brick = b.chance(0.2);
    const int paint = brick ? b.material(Pattern::Bricks, b.jitter(V3(0.4f, 0.15f, 0.08f)), V3(0.6f, 0.6f, 0.58f), 0.07f, 0.3f, 0.2f)
                            : b.material(Pattern::Noise, b.jitter(V3(0.7f, 0.68f, 0.62f), 0.2f), b.jitter(V3(0.6f, 0.6f, 0.58f)),
                                         1.5f, 0.7f, 0.0f, 0.5f, 0.03f);
    const Eigen::Matrix3f R = b.wallFrame(w.normal);
    b.quad(w.centre, R, w.half_len, height / 2, paint, "wall");
    const V3 along = R.col(0);
    // Along the wall: a door, then pictures, posters and shelves at random, with gaps.
    for (float a = -w.half_len + 0.3f; a < w.half_len - 1.0f;) {
      const V3 at = w.centre + along * a;
      const float choice = float(b.rng_.uniform());
      float used = 1.0f;
      if (choice < 0.2f) {  // door with a frame standing 3 cm proud of the wall
        const float dw = 0.9f, dh = 2.05f;
        b.box(V3(at.x(), at.y(), 0) + along * (dw / 2) + w.normal * 0.03f + V3(0, 0, dh / 2 + 0.03f),
              (R.cwiseAbs() * V3(dw / 2 + 0.06f, dh / 2 + 0.03f, 0.03f)), 0, frame_mat, "door frame");
        b.quad(V3(at.x(), at.y(), dh / 2) + along * (dw / 2) + w.normal * 0.065f, R, dw / 2, dh / 2, door_mat, "door");
        used = dw + 0.3f;
      } else if (choice < 0.55f) {  // pictures and posters at eye height
        const float pw = b.u(0.3f, 0.8f), ph = b.u(0.3f, 0.9f);
        b.quad(V3(at.x(), at.y(), b.u(1.2f, 1.7f)) + along * (pw / 2) + w.normal * 0.015f, R, pw / 2, ph / 2, b.poster(),
               "poster");
        used = pw + b.u(0.2f, 0.8f);
      } else if (choice < 0.8f) {  // a shelf with boards and books
        const float sw = b.u(0.8f, 1.6f), sh = b.u(1.2f, 2.0f), sd = 0.35f;
        const V3 base = V3(at.x(), at.y(), 0) + along * (sw / 2) + w.normal * (sd / 2 + 0.01f);
        for (float side : {-1.0f, 1.0f})
          b.box(base + along * side * (sw / 2) + V3(0, 0, sh / 2), R.cwiseAbs() * V3(0.015f, sh / 2, sd / 2), 0, shelf_mat,
                "shelf");
        const int boards = int(sh / 0.4f);
        for (int k = 0; k <= boards; ++k) {
          const float z = 0.05f + k * (sh - 0.05f) / boards;
          b.box(base + V3(0, 0, z), R.cwiseAbs() * V3(sw / 2, 0.012f, sd / 2), 0, shelf_mat, "shelf");
          if (k == boards) break;
          for (float x = -sw / 2 + 0.03f; x < sw / 2 - 0.06f;) {
            const float bw = b.u(0.02f, 0.06f), bh = b.u(0.18f, 0.33f);
            if (b.chance(0.85)) {
              const int book = b.material(Pattern::Text, b.paint(), b.paint() * 0.3f, 0.015f, b.u(0.2f, 0.6f), b.u(-0.3f, 0.3f));
              b.box(base + along * (x + bw / 2) + V3(0, 0, z + 0.012f + bh / 2) - w.normal * 0.02f,
                    R.cwiseAbs() * V3(bw / 2, bh / 2, 0.13f), 0, book, "book");
            }
            x += bw + 0.003f;
          }
        }
        used = sw + 0.2f;
      } else {
        used = b.u(0.5f, 1.5f);
      }
      a += used;
    }
  }
  // Free-standing furniture away from the rig: tables with legs, chairs, cabinets, a sofa.
  const int n_furniture = b.integer(4, 8);
  for (int i = 0; i < n_furniture; ++i) {
    const V3 at(b.u(1.2f, front - 0.8f), b.u(-half_w + 0.8f, half_w - 0.8f), 0);
    if (std::abs(at.y()) < 0.9f) continue;  // keep the corridor in front of the rig free
    const float yaw = b.u(0, kPi);
    const int mat = b.material(b.chance(0.5) ? Pattern::Wood : Pattern::Noise, b.paint(), b.paint() * 0.7f, 0.2f,
                               b.u(0.15f, 0.6f), b.u(-0.2f, 0.2f));
    const float kind = float(b.rng_.uniform());
    const Eigen::Matrix3f R = yawRotation(yaw);
    if (kind < 0.4f) {
      const float tl = b.u(0.6f, 1.0f), tw = b.u(0.4f, 0.7f), th = b.u(0.7f, 0.78f);
      b.box(at + V3(0, 0, th - 0.02f), V3(tl, tw, 0.02f), yaw, mat, "table");
      for (float sx : {-1.0f, 1.0f})
        for (float sy : {-1.0f, 1.0f})
          b.cylinder(at + R * V3(sx * (tl - 0.06f), sy * (tw - 0.06f), 0), V3::UnitZ(), 0.025f, th - 0.04f, mat, "table leg");
    } else if (kind < 0.65f) {
      b.box(at + V3(0, 0, 0.45f), V3(0.22f, 0.22f, 0.025f), yaw, mat, "chair");
      b.box(at + R * V3(-0.21f, 0, 0) + V3(0, 0, 0.7f), V3(0.02f, 0.22f, 0.25f), yaw, mat, "chair");
      for (float sx : {-1.0f, 1.0f})
        for (float sy : {-1.0f, 1.0f})
          b.cylinder(at + R * V3(sx * 0.19f, sy * 0.19f, 0), V3::UnitZ(), 0.015f, 0.43f, mat, "chair leg");
    } else if (kind < 0.85f) {
      const V3 half(b.u(0.25f, 0.5f), b.u(0.25f, 0.5f), b.u(0.4f, 1.0f));
      b.box(at + V3(0, 0, half.z()), half, yaw, mat, "cabinet");
    } else {
      b.box(at + V3(0, 0, 0.22f), V3(0.9f, 0.4f, 0.22f), yaw, mat, "sofa");
      b.box(at + R * V3(0, -0.32f, 0) + V3(0, 0, 0.55f), V3(0.9f, 0.08f, 0.33f), yaw, mat, "sofa");
    }
  }
  // Ceiling lights: fixtures visible as bright panels, lighting as point sources just below them.
  const int lamp_mat = b.material(Pattern::Solid, V3(1, 1, 1), V3::Zero(), 1, 0.8f, 0, 0.5f, 0);
  const int n_lights = b.integer(2, 3);
  for (int i = 0; i < n_lights; ++i) {
    const V3 at(back * -0.5f + (i + 0.5f) * (front + back * 0.5f) / n_lights, b.u(-half_w * 0.5f, half_w * 0.5f), height);
    b.box(at - V3(0, 0, 0.02f), V3(0.3f, 0.3f, 0.02f), 0, lamp_mat, "lamp");
    s.lights.push_back({at - V3(0, 0, 0.1f), V3(1.0f, 0.92f, 0.8f) * b.u(4, 7)});
  }
  s.ambient = V3(0.25f, 0.25f, 0.25f) * b.u(0.8f, 1.2f);
  out.rig_height = b.u(1.1f, 1.5f);
}

void semiStructured(Builder& b, GeneratedScene& out) {
  Scene& s = b.s_;
  const int soil = b.material(Pattern::Noise, V3(0.12f, 0.09f, 0.05f), V3(0.1f, 0.2f, 0.05f), 1.2f, 0.3f, 0.25f, 0.5f, 0.4f);
  b.quad(V3(0, 0, 0), Eigen::Matrix3f::Identity(), 200, 200, soil, "ground");
  const int grass = b.material(Pattern::Foliage, V3(0.05f, 0.12f, 0.03f), V3(0.15f, 0.25f, 0.06f), 0.4f, 0.5f, 0.2f, 0.5f, 0.4f);
  const int rock = b.material(Pattern::Noise, V3(0.2f, 0.19f, 0.17f), V3(0.45f, 0.43f, 0.4f), 0.4f, 0.35f, 0.3f, 0.5f, 0.3f);
  const int stone = b.material(Pattern::Bricks, b.jitter(V3(0.35f, 0.32f, 0.27f)), V3(0.15f, 0.14f, 0.12f), 0.25f, 0.4f, -0.2f);
  const int bark = b.material(Pattern::Wood, V3(0.08f, 0.05f, 0.03f), V3(0.15f, 0.1f, 0.06f), 0.1f, 0.35f, 0.1f);
  const int leaves = b.material(Pattern::Foliage, V3(0.03f, 0.08f, 0.02f), V3(0.15f, 0.25f, 0.05f), 0.3f, 0.55f, 0.2f, 0.5f, 0.3f);
  // Mounds: wide, flat ellipsoids sunk into the ground give a gently rolling terrain.
  for (int i = 0; i < 10; ++i) {
    const V3 c(b.u(-30, 50), b.u(-40, 40), 0);
    if (std::abs(c.y()) < 6) continue;
    b.ellipsoid(c - V3(0, 0, 1.0f), V3(b.u(4, 10), b.u(4, 10), b.u(1.3f, 2.5f)), b.u(0, kPi), grass, "mound");
  }
  for (int i = 0; i < 40; ++i) {  // rocks and boulders
    const V3 c(b.u(-15, 40), b.u(-25, 25), 0);
    if (std::abs(c.y()) < 1.5f && c.x() > -5 && c.x() < 15) continue;
    const float r = b.u(0.15f, 1.2f);
    Primitive p;
    p.shape = Shape::Ellipsoid;
    p.rotation = frameWithZ(V3(b.u(-0.3f, 0.3f), b.u(-0.3f, 0.3f), 1), V3(b.u(-1, 1), 1, 0));
    p.position = c + V3(0, 0, r * 0.3f);
    p.size = V3(r * b.u(0.8f, 1.4f), r * b.u(0.7f, 1.2f), r * b.u(0.5f, 0.9f));
    p.material = rock;
    s.add(p, "rock");
  }
  for (int i = 0; i < 25; ++i) {  // bushes and trees
    const V3 c(b.u(-15, 50), b.u(-30, 30), 0);
    if (std::abs(c.y()) < 2.5f) continue;
    if (b.chance(0.6)) {
      const int blobs = b.integer(2, 4);
      for (int k = 0; k < blobs; ++k) {
        const float r = b.u(0.4f, 1.0f);
        b.ellipsoid(c + V3(b.u(-0.7f, 0.7f), b.u(-0.7f, 0.7f), r * 0.6f), V3(r, r * b.u(0.8f, 1.2f), r * 0.8f), b.u(0, kPi),
                    leaves, "bush");
      }
    } else {
      b.tree(c, b.u(4, 10), bark, leaves);
    }
  }
  // Curved walls (terraces, garden walls): open cylinder arcs, the only long edges in the scene.
  for (int i = 0; i < 3; ++i) {
    const float r = b.u(6, 15), a0 = b.u(-kPi, kPi);
    const V3 centre(b.u(5, 25), (b.chance(0.5) ? 1 : -1) * (r + b.u(3, 6)), 0);
    b.cylinder(centre, V3::UnitZ(), r, b.u(0.8f, 2.0f), stone, "curved wall", false, a0, a0 + b.u(0.6f, 1.5f));
  }
  s.has_sky = true;
  s.has_sun = true;
  const float sun_az = b.u(0, 2 * kPi), sun_el = b.u(0.3f, 1.0f);
  s.sun_direction = V3(std::cos(sun_el) * std::cos(sun_az), std::cos(sun_el) * std::sin(sun_az), std::sin(sun_el));
  s.sun_colour = V3(1.0f, 0.93f, 0.8f) * b.u(2.0f, 3.2f);
  s.ambient = V3(0.45f, 0.5f, 0.6f) * b.u(0.5f, 0.8f);
  out.rig_height = b.u(1.2f, 1.8f);
}

}  // namespace

SceneKind parseSceneKind(const std::string& name) {
  if (name == "indoor") return SceneKind::Indoor;
  if (name == "outdoor") return SceneKind::Outdoor;
  if (name == "semi-structured") return SceneKind::SemiStructured;
  throw InputError("--scene", "unknown scene '" + name + "' (indoor, outdoor, semi-structured, checkerboard)");
}

std::string sceneKindName(SceneKind kind) {
  switch (kind) {
    case SceneKind::Indoor: return "indoor";
    case SceneKind::Outdoor: return "outdoor";
    case SceneKind::SemiStructured: return "semi-structured";
  }
  return "";
}

GeneratedScene generateScene(SceneKind kind, std::uint64_t seed) {
  GeneratedScene out;
  Rng rng(hash64(seed, 0x5ce4e));
  Builder b(out.scene, rng);
  out.scene.kind = sceneKindName(kind);
  out.scene.sky_seed = rng.next();
  switch (kind) {
    case SceneKind::Indoor: indoor(b, out); break;
    case SceneKind::Outdoor: outdoor(b, out); break;
    case SceneKind::SemiStructured: semiStructured(b, out); break;
  }
  return out;
}

CheckerboardDesign drawCheckerboardDesign(Rng& rng) {
  CheckerboardDesign d;
  d.cells_x = rng.integer(7, 9);
  d.cells_y = rng.integer(5, 7);
  d.square = rng.uniform(0.08, 0.12);
  d.margin = d.square;
  return d;
}

CheckerboardTarget addCheckerboard(Scene& scene, const CheckerboardDesign& design, const Eigen::Isometry3d& T_world_board) {
  constexpr float kThickness = 0.01f;
  CheckerboardTarget target;
  target.inner_cols = design.cells_x - 1;
  target.inner_rows = design.cells_y - 1;
  target.square = design.square;
  target.width = design.width();
  target.height = design.height();
  target.T_world_board = T_world_board;
  Material m;
  m.pattern = Pattern::Checker;
  m.colour_a = V3(0.8f, 0.8f, 0.78f);
  m.colour_b = V3(0.02f, 0.02f, 0.02f);
  m.scale = float(design.square);
  m.cells_x = design.cells_x;
  m.cells_y = design.cells_y;
  m.grain = 0.0f;
  m.reflectivity = 0.45f;  // printed board: white ~0.8, black ~0.1 at 905 nm
  m.reflectivity_gain = -0.7f;
  const int mat = scene.addMaterial(m);
  const Eigen::Matrix3f R = T_world_board.linear().cast<float>();
  const V3 normal = R.col(2), front = T_world_board.translation().cast<float>();
  Primitive p;
  p.shape = Shape::Box;
  p.rotation = R;
  p.position = front - normal * kThickness;  // the box's front face (local z = +thickness) is the board's
  p.size = V3(float(design.width() / 2), float(design.height() / 2), kThickness);
  p.material = mat;
  scene.add(p, "checkerboard");
  // A pole from the ground to the board's lowest edge, a little behind it.
  float bottom = front.z();
  for (float sx : {-1.0f, 1.0f})
    for (float sy : {-1.0f, 1.0f}) bottom = std::min(bottom, (front + R * V3(sx * p.size.x(), sy * p.size.y(), 0)).z());
  if (bottom > 0.05f) {
    Primitive stand;
    stand.shape = Shape::Cylinder;
    stand.position = V3(front.x(), front.y(), 0) - V3(normal.x(), normal.y(), 0) * 0.1f;
    stand.size = V3(0.02f, 0.02f, bottom);
    stand.material = scene.addMaterial(Material{});
    scene.add(stand, "board stand");
  }
  // Inner corners, top-left first, on the front face. Texture v grows along local y (up), so the top row
  // has the largest v. The image's first corner is the top-left one as a viewer facing the board sees it.
  for (int r = 1; r < design.cells_y; ++r)
    for (int c = 1; c < design.cells_x; ++c) {
      const Eigen::Vector3d local((c - design.cells_x / 2.0) * design.square, (design.cells_y / 2.0 - r) * design.square, 0.0);
      target.corners_world.push_back(T_world_board * local);
    }
  return target;
}

std::vector<MoverInfo> addMovers(Scene& scene, int count, Rng& rng) {
  Builder b(scene, rng);
  std::vector<MoverInfo> movers;
  const int skin = scene.addMaterial(Material{Pattern::Solid, V3(0.55f, 0.4f, 0.32f), V3::Zero(), 1, 0.5f, 0.05f, 6, 6, 1, 0.45f, 0});
  for (int i = 0; i < count; ++i) {
    MoverInfo info;
    const bool person = b.chance(0.6);
    info.kind = person ? "person" : "car";
    const float heading = b.u(0, 2 * kPi);
    const float speed = person ? b.u(0.8f, 1.6f) : b.u(3, 8);
    info.velocity = V3(std::cos(heading), std::sin(heading), 0) * speed;
    info.position = V3(b.u(4, 18), b.u(-6, 6), 0);
    const int clothes = b.material(Pattern::Noise, b.paint(), b.paint(), 0.2f, b.u(0.1f, 0.6f), 0.1f);
    auto add = [&](Primitive p) {
      p.velocity = info.velocity;
      p.material = p.material < 0 ? clothes : p.material;
      scene.movers.push_back(p);
    };
    Primitive p;
    p.material = -1;
    if (person) {
      p.shape = Shape::Cylinder;
      p.position = info.position;
      p.size = V3(0.22f, 0.22f, 1.5f);
      add(p);
      p.shape = Shape::Ellipsoid;
      p.position = info.position + V3(0, 0, 1.62f);
      p.size = V3(0.1f, 0.1f, 0.13f);
      p.material = skin;
      add(p);
    } else {
      p.shape = Shape::Box;
      p.rotation = yawRotation(heading);
      p.position = info.position + V3(0, 0, 0.75f);
      p.size = V3(2.2f, 0.9f, 0.6f);
      add(p);
    }
    movers.push_back(info);
  }
  return movers;
}

}  // namespace raves::sim
