// Colour-valued textures looked up by surface (u, v).
#pragma once

#include <memory>

#include "renderer/core/vec.h"

namespace bdlc {

class Texture {
 public:
  virtual ~Texture() = default;
  virtual Color Eval(Vec2 uv) const = 0;
  // Mean over the texture's domain; used for sampling weights and albedo.
  virtual Color Average() const = 0;
};

using TextureRef = std::shared_ptr<const Texture>;

class ConstantTexture final : public Texture {
 public:
  explicit ConstantTexture(Color c) : c_(c) {}
  Color Eval(Vec2) const override { return c_; }
  Color Average() const override { return c_; }

 private:
  Color c_;
};

inline TextureRef MakeConstant(Color c) { return std::make_shared<ConstantTexture>(c); }

// Mitsuba's `checkerboard`: color0 where floor(2u) and floor(2v) have the
// same parity after the uv transform, color1 elsewhere.
class CheckerboardTexture final : public Texture {
 public:
  CheckerboardTexture(Color c0, Color c1, Vec2 uv_scale, Vec2 uv_offset)
      : c0_(c0), c1_(c1), scale_(uv_scale), offset_(uv_offset) {}
  Color Eval(Vec2 uv) const override;
  Color Average() const override { return (c0_ + c1_) * 0.5f; }

 private:
  Color c0_, c1_;
  Vec2 scale_, offset_;
};

}  // namespace bdlc
