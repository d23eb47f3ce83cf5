// Geometry of the scene: triangle meshes and analytic spheres, in world space.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "renderer/core/frame.h"
#include "renderer/core/vec.h"

namespace bdlc {

class Bsdf;

// Indexed triangle mesh. Normals and uvs are per vertex and optional (empty).
// Winding defines the geometric normal: Ng = normalize((p1-p0) x (p2-p0)).
struct TriangleMesh {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;
  std::vector<Vec2> uvs;
  std::vector<uint32_t> indices;  // 3 per triangle

  size_t TriangleCount() const { return indices.size() / 3; }
  float TriangleArea(size_t tri) const;
  Bounds3 ComputeBounds() const;
  // Reverses winding and negates normals (Mitsuba's flip_normals).
  void FlipNormals();
};

struct Sphere {
  Vec3 center;
  float radius = 1;
  bool flip_normals = false;  // normals point inward
};

// What a bump or normal map perturbs: the shading frame before it (s
// along ∂p/∂u), the surface's derivatives in (u, v), and the footprint.
struct ShadingPoint {
  Vec2 uv;
  float uv_width = 0;
  Frame frame;
  Vec3 dpdu, dpdv;
};

struct Shape {
  std::string name;  // where it came from, for messages
  std::variant<TriangleMesh, Sphere> geometry;
  // Null for an index-matched medium boundary (Mitsuba's `null` BSDF, or a
  // Mitsuba 0.6 medium transition without one): not a vertex; rays go on
  // through it in the same direction (MEDIA.md §1).
  std::shared_ptr<const Bsdf> bsdf;
  // Mitsuba's interior and exterior media: indices into Scene::media(), −1
  // for vacuum. A shape with either is a medium transition: a ray leaving
  // it along d is in `exterior` if d·ng > 0, else in `interior`.
  int interior = -1, exterior = -1;
  // Mitsuba's `mask`: the probability, at texture coordinates (u, v), that
  // a ray hitting the shape stops there. Every ray — camera, bounce, shadow,
  // light path, VPL–VPS connection — passes through otherwise, decided in
  // the acceleration structure (accel.h). Empty: opaque.
  std::function<float(Vec2 uv)> opacity;
  // A bump or normal map: the perturbed shading normal (world, any length)
  // at a point; Scene::Intersect applies it, so every ray and every method
  // shades with one frame there. Empty: none.
  std::function<Vec3(const ShadingPoint&)> shading_normal;
  int light = -1;  // index into Scene::lights when the shape emits

  bool IsMediumTransition() const { return interior >= 0 || exterior >= 0; }
  // The medium a ray leaving the surface along `d` enters.
  int MediumToward(const Vec3& d, const Vec3& ng) const { return Dot(d, ng) > 0 ? exterior : interior; }

  const TriangleMesh* mesh() const { return std::get_if<TriangleMesh>(&geometry); }
  const Sphere* sphere() const { return std::get_if<Sphere>(&geometry); }
  float Area() const;
  Bounds3 ComputeBounds() const;
};

}  // namespace bdlc
