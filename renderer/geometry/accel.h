// Ray-casting acceleration structure over the scene's shapes, built with
// Embree 3. Triangle meshes use Embree's triangles (robust mode: no cracks
// at shared edges); spheres are user geometry intersected in double precision.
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
  // True when anything lies on the ray within (tmin, tmax).
  bool Occluded(const Ray& ray) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bdlc
