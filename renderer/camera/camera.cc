#include "renderer/camera/camera.h"

#include <cmath>

#include "renderer/sampling/warp.h"

namespace bdlc {

Camera::Camera(const CameraParams& params) : p_(params) {
  float aspect = float(p_.width) / float(p_.height);
  float t = std::tan(0.5f * p_.fov_deg * kPi / 180.f);
  using Axis = CameraParams::FovAxis;
  Axis axis = p_.fov_axis;
  if (axis == Axis::kSmaller) axis = aspect > 1 ? Axis::kY : Axis::kX;
  if (axis == Axis::kLarger) axis = aspect > 1 ? Axis::kX : Axis::kY;
  switch (axis) {
    case Axis::kY:
      tan_y_ = t;
      tan_x_ = t * aspect;
      break;
    case Axis::kDiagonal: {
      float diag = std::sqrt(aspect * aspect + 1);
      tan_x_ = t * aspect / diag;
      tan_y_ = t / diag;
      break;
    }
    default:
      tan_x_ = t;
      tan_y_ = t / aspect;
      break;
  }
}

Ray Camera::GenerateRay(Vec2 film, Vec2 u_lens) const {
  float nx = film.x / p_.width, ny = film.y / p_.height;
  Vec3 d(tan_x_ * (1 - 2 * nx), tan_y_ * (1 - 2 * ny), 1);
  Vec3 o(0, 0, 0);
  if (p_.aperture_radius > 0) {
    Vec2 lens = SquareToDisk(u_lens) * p_.aperture_radius;
    Vec3 focus = d * p_.focus_distance;
    o = Vec3(lens.x, lens.y, 0);
    d = focus - o;
  }
  Vec3 dir = Normalize(d);
  Ray ray;
  ray.o = p_.to_world.Point(o);
  ray.d = Normalize(p_.to_world.Vector(dir));
  ray.tmin = p_.near_clip / dir.z;
  return ray;
}

}  // namespace bdlc
