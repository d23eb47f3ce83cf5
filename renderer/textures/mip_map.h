// A texture image at every scale, and its filtered lookups.
//
// Level 0 is the image; each next level is half as wide and high (rounded
// down, at least 1 texel), each texel the area-weighted mean of the texels
// it covers, so every level has the image's mean, odd sizes included. Texel
// (x, y) of a w × h level covers uv [x/w, (x+1)/w] × [y/h, (y+1)/h], v = 0
// at the top row. Outside [0, 1]² the wrap mode of each axis decides.
#pragma once

#include <vector>

#include "renderer/core/vec.h"
#include "renderer/image/image.h"

namespace bdlc {

enum class WrapMode {
  kRepeat,  // tiled
  kMirror,  // tiled, every other tile mirrored
  kClamp,   // the edge texel extends outward
  kZero,    // black outside
  kOne,     // white outside
};

enum class TextureFilter {
  kNearest,    // the level-0 texel under uv
  kBilinear,   // level 0, bilinear
  kTrilinear,  // bilinear on the two levels whose texel size brackets the footprint, blended
};

class MipMap {
 public:
  // Throws std::invalid_argument for an empty image.
  MipMap(Image image, WrapMode wrap_u, WrapMode wrap_v);

  // The filtered value at `uv` over a footprint `width` wide in uv units
  // (0: the finest detail; trilinear only uses it).
  Color Lookup(TextureFilter filter, Vec2 uv, float width) const;

  Color Nearest(Vec2 uv) const;
  Color Bilinear(int level, Vec2 uv) const;
  // Level log2(width · max(w, h)), clamped to the chain, blended linearly
  // between the two levels around it.
  Color Trilinear(Vec2 uv, float width) const;

  int levels() const { return int(levels_.size()); }
  const Image& level(int i) const { return levels_[size_t(i)]; }
  // The image's mean (the last level's single texel).
  Color Average() const { return levels_.back().pixels[0]; }
  // The largest value of any channel of any texel: every lookup is at most this.
  float Max() const { return max_; }

 private:
  Color Texel(const Image& level, int x, int y) const;

  std::vector<Image> levels_;
  WrapMode wrap_u_, wrap_v_;
  float max_ = 0;
};

}  // namespace bdlc
