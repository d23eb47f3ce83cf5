#include "renderer/textures/texture.h"

#include <cmath>

namespace bdlc {

Color CheckerboardTexture::Eval(const TexCoord& tc) const {
  Vec2 uv = tc.uv;
  float u = uv.x * scale_.x + offset_.x, v = uv.y * scale_.y + offset_.y;
  float fu = u - std::floor(u), fv = v - std::floor(v);
  return (fu < 0.5f) == (fv < 0.5f) ? c0_ : c1_;
}

}  // namespace bdlc
