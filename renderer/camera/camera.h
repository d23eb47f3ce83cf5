// Perspective camera with an optional thin lens (Mitsuba's `perspective` and
// `thinlens`). Camera space: +z forward, +y up, +x to the image's left
// (Mitsuba's look-at convention); film coordinates in pixels, (0,0) at the
// top-left corner of the image.
#pragma once

#include "renderer/core/transform.h"
#include "renderer/geometry/surface_hit.h"

namespace bdlc {

struct CameraParams {
  int width = 512, height = 512;
  float fov_deg = 39.3077f;
  enum class FovAxis { kX, kY, kDiagonal, kSmaller, kLarger } fov_axis = FovAxis::kX;
  float near_clip = 1e-2f;
  float aperture_radius = 0;  // 0: pinhole
  float focus_distance = 0;
  Transform to_world;
};

class Camera {
 public:
  explicit Camera(const CameraParams& params);

  int width() const { return p_.width; }
  int height() const { return p_.height; }
  const CameraParams& params() const { return p_; }

  // Ray through film position `film` (pixels) and lens sample `u_lens`.
  // The direction is normalised; tmin realises the near clip plane.
  Ray GenerateRay(Vec2 film, Vec2 u_lens) const;

  // The width of one pixel's footprint at distance `distance` from the
  // camera, seen square on: the pixel's angle at the image centre times the
  // distance.
  float PixelWidthAt(float distance) const { return 2 * tan_y_ / float(p_.height) * distance; }
  Vec3 position() const { return p_.to_world.Point(Vec3(0, 0, 0)); }

 private:
  CameraParams p_;
  float tan_x_, tan_y_;  // half-extent of the image plane at z = 1
};

}  // namespace bdlc
