// Colour-valued textures looked up by surface (u, v).
#pragma once

#include <memory>

#include "renderer/core/vec.h"

namespace bdlc {

// Where a texture is looked up: the surface's (u, v), and the width of the
// footprint to filter over there, in uv units (0: the finest detail).
struct TexCoord {
  Vec2 uv;
  float width = 0;
};

class Texture {
 public:
  virtual ~Texture() = default;
  // Finite and non-negative for every coordinate (the loader checks).
  virtual Color Eval(const TexCoord& tc) const = 0;
  // Mean over the texture's domain; used for sampling weights and albedo.
  virtual Color Average() const = 0;
  // The uv width of its finest detail (a texel of a bitmap), 0 when it has
  // none: the step bump mapping differentiates it over.
  virtual float DetailWidth() const { return 0; }
};

using TextureRef = std::shared_ptr<const Texture>;

class ConstantTexture final : public Texture {
 public:
  explicit ConstantTexture(Color c) : c_(c) {}
  Color Eval(const TexCoord&) const override { return c_; }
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
  Color Eval(const TexCoord& tc) const override;
  Color Average() const override { return (c0_ + c1_) * 0.5f; }

 private:
  Color c0_, c1_;
  Vec2 scale_, offset_;
};

// Mitsuba 0.6's `scale`: another texture times a factor.
class ScaleTexture final : public Texture {
 public:
  ScaleTexture(TextureRef inner, Color scale) : inner_(std::move(inner)), scale_(scale) {}
  Color Eval(const TexCoord& tc) const override { return inner_->Eval(tc) * scale_; }
  Color Average() const override { return inner_->Average() * scale_; }
  float DetailWidth() const override { return inner_->DetailWidth(); }

 private:
  TextureRef inner_;
  Color scale_;
};

}  // namespace bdlc
