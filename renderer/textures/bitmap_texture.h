// Mitsuba's `bitmap` texture: an image file laid on the surface through an
// affine uv transform, looked up through its mip chain.
#pragma once

#include <algorithm>

#include <memory>
#include <string>

#include "renderer/textures/bitmap_file.h"
#include "renderer/textures/mip_map.h"
#include "renderer/textures/texture.h"

namespace bdlc {

// uv' = (a u + b v + e, c u + d v + f): Mitsuba 0.6's uscale, vscale,
// uoffset, voffset (a, d, e, f) or Mitsuba 3's to_uv.
struct UvTransform {
  float a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;
  Vec2 Apply(Vec2 uv) const { return {a * uv.x + b * uv.y + e, c * uv.x + d * uv.y + f}; }
  // How much it stretches a footprint, as the square root of its area scale.
  float Stretch() const;
};

// How a file's values become linear texels.
struct BitmapDecoding {
  // 0: as the file says (8- and 16-bit files are sRGB, HDR and EXR linear);
  // -1: sRGB; else the gamma (1: linear). Alpha is always linear.
  float gamma = 0;
  // -1: the colour (grey replicated); 0-3: that channel (r, g, b, a) in every
  // component. Grey files give their grey for r, g and b.
  int channel = -1;
};

// The linear texels of `file` decoded as `how` says. Throws InputError
// (naming `file_name`) when the channel is not in the file or a texel is
// negative.
Image DecodeBitmap(const BitmapFile& file, const BitmapDecoding& how, const std::string& file_name);

class BitmapTexture final : public Texture {
 public:
  BitmapTexture(std::shared_ptr<const MipMap> texels, TextureFilter filter, UvTransform to_uv)
      : texels_(std::move(texels)), filter_(filter), to_uv_(to_uv), stretch_(to_uv.Stretch()) {}
  Color Eval(const TexCoord& tc) const override {
    return texels_->Lookup(filter_, to_uv_.Apply(tc.uv), tc.width * stretch_);
  }
  Color Average() const override { return texels_->Average(); }
  // One texel of the finest level, in the surface's uv.
  float DetailWidth() const override {
    const Image& top = texels_->level(0);
    return 1 / (float(std::max(top.width, top.height)) * std::max(stretch_, 1e-6f));
  }
  const MipMap& texels() const { return *texels_; }

 private:
  std::shared_ptr<const MipMap> texels_;  // shared by the textures of one file
  TextureFilter filter_;
  UvTransform to_uv_;
  float stretch_;
};

}  // namespace bdlc
