// The first random numbers of every camera path: the position in the pixel
// (from the pixel filter) and on the lens, turned into the camera ray.
#pragma once

#include "renderer/core/rng.h"
#include "renderer/scene/scene.h"

namespace bdlc {

inline Ray CameraRay(const Scene& scene, int x, int y, Sampler& sampler) {
  Vec2 offset = scene.filter().Sample(sampler.Next2D());
  return scene.camera().GenerateRay(Vec2(x + 0.5f + offset.x, y + 0.5f + offset.y),
                                    sampler.Next2D());
}

}  // namespace bdlc
