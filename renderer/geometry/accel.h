// Ray-casting acceleration structure over the scene's shapes, built with
// Embree 3. Triangle meshes use Embree's triangles (robust mode: no cracks
// at shared edges); spheres are user geometry intersected in double precision.
//
// A shape with an opacity (an alpha mask) is stochastically transparent: an
// Embree filter function keeps a hit on it with probability equal to the
// opacity there (the finest texture level at the hit's uv), for Intersect
// and Occluded alike. The decision hashes the ray's origin and direction
// and the triangle, so one ray always gets one answer: images stay bit for
// bit the same at any number of threads and workers.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "renderer/geometry/shape.h"
#include "renderer/geometry/surface_hit.h"

namespace bdlc {

struct RawHit {
  float t;
  float u, v;  // barycentrics of vertices 1 and 2 (triangles)
  uint32_t shape, prim;
};

class Accel {
 public:
  // `shapes` must outlive the Accel (spheres are read at intersection time).
  explicit Accel(const std::vector<Shape>& shapes);
  ~Accel();
  Accel(const Accel&) = delete;
  Accel& operator=(const Accel&) = delete;

  std::optional<RawHit> Intersect(const Ray& ray) const;
  // Whether a ray from `o` along `d` that meets triangle `prim` of a masked
  // shape at barycentrics (u, v) stops there (what the filter decides).
  static bool MaskStops(const Shape& shape, const Vec3& o, const Vec3& d, uint32_t prim, float u, float v);
  // True when anything lies on the ray within (tmin, tmax).
  bool Occluded(const Ray& ray) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bdlc
