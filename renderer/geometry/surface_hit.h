// A ray's hit on a surface, with what shading and ray spawning need.
#pragma once

#include <cstdint>

#include "renderer/core/frame.h"
#include "renderer/core/vec.h"

namespace bdlc {

class Bsdf;
class Light;

struct Ray {
  Vec3 o, d;  // d need not be normalised
  float tmin = 0, tmax = kInfinity;
};

struct SurfaceHit {
  Vec3 p;
  // Conservative absolute error of p per axis, from reconstructing p from
  // barycentrics (triangles) or reprojection (spheres). Ray origins are
  // offset beyond it, which keeps spawning robust at any scene scale.
  Vec3 p_error;
  Vec3 ng;      // unit geometric normal (orientation from winding / flip)
  Frame frame;  // shading frame, frame.n = shading normal on ng's side
  Vec2 uv;
  // The width in uv units over which textures are filtered here (see
  // Scene::Intersect); 0 for the finest detail.
  float uv_width = 0;
  float t = 0;
  uint32_t shape = 0, prim = 0;
  const Bsdf* bsdf = nullptr;
  const Light* light = nullptr;  // non-null on emitters
  // Under a bump or normal map, the frame without it (Scene::Intersect).
  Frame unperturbed;
  bool perturbed = false;

  // Chooses the frame a path arriving from `w` (unit, world, pointing away
  // from the surface) shades with: the perturbed one, unless `w` lies in
  // the wedge between its horizon and the geometric one. There the bumped
  // frame would see the path arrive from behind and scatter nothing, which
  // blackens grazing views; the frame without the bump is used instead.
  // Call it once, where the path arrives, before the frame is read.
  void FaceFrameTo(const Vec3& w) {
    if (perturbed && Dot(w, ng) * Dot(w, frame.n) <= 0) frame = unperturbed;
  }

  // Origin for a ray leaving toward `dir`: p pushed along ng past its error
  // bound, on dir's side, then rounded away from p.
  Vec3 SpawnOrigin(const Vec3& dir) const;
  Ray SpawnRay(const Vec3& dir) const { return Ray{SpawnOrigin(dir), dir}; }
  // A segment from here to `target` (itself already offset, or a point on a
  // light) for shadow tests; it stops just short of the target.
  Ray SpawnRayTo(const Vec3& target) const;
};

// Offsets a point with error bound `err` and normal `n` toward the side of `dir`.
Vec3 OffsetRayOrigin(const Vec3& p, const Vec3& err, const Vec3& n, const Vec3& dir);

// Error bound of a point on triangle (p0, p1, p2) at barycentrics (b0, b1, b2),
// the same along every axis. It covers both the reconstruction of the point
// and Embree's own intersection arithmetic, whose error in one coordinate
// depends on the magnitudes of all three (edge cross products): hence the
// max-norm of each vertex, and a margin of 64 ulps, measured to be free of
// self-intersection on planes through the origin and at 1e-3 .. 1e5 scales.
Vec3 TrianglePointError(const Vec3& p0, const Vec3& p1, const Vec3& p2, float b0, float b1,
                        float b2);

// Error bound of the point center + radial on a sphere (radial = r n),
// per axis. pbrt's γ5·|p| holds for spheres about the origin only: p
// rounds at the scale of |center| + |radial|, far above |p| where the two
// cancel (the top of a sphere of centre (0, 0, −r)).
Vec3 SpherePointError(const Vec3& center, const Vec3& radial);

}  // namespace bdlc
