#include "renderer/lights/environment_light.h"

#include <cmath>

#include "renderer/core/frame.h"
#include "renderer/core/math.h"
#include "renderer/sampling/warp.h"

namespace bdlc {

LightSample ConstantLight::SampleLi(const Vec3& ref, Vec2 u) const {
  return SampleToward(ref, SquareToUniformSphere(u), L_, UniformSpherePdf());
}

float ConstantLight::PdfBackground(const Vec3&) const { return UniformSpherePdf(); }

EmissionSample ConstantLight::SampleLe(Vec2 u_pos, Vec2 u_dir) const {
  return EmissionToward(SquareToUniformSphere(u_pos), L_, UniformSpherePdf(), u_dir);
}

EmissionSample EnvironmentMapLight::SampleLe(Vec2 u_pos, Vec2 u_dir) const {
  LightSample ls = SampleLi(center_, u_pos);
  return EmissionToward(ls.wi, ls.radiance, ls.pdf, u_dir);
}

EnvironmentMapLight::EnvironmentMapLight(Image image, const Transform& to_world, float scale)
    : image_(std::move(image)),
      to_world_(to_world),
      to_local_(to_world.Inverse()),
      scale_(scale) {
  int w = image_.width, h = image_.height;
  std::vector<float> weights(size_t(w) * h);
  double sum_r = 0, sum_g = 0, sum_b = 0, sum_w = 0;
  for (int y = 0; y < h; ++y) {
    float sin_theta = std::sin(kPi * (y + 0.5f) / h);
    for (int x = 0; x < w; ++x) {
      Color c = image_.at(x, y);
      // Bilinear lookup spreads a texel over its neighbours; the small
      // floor keeps every direction with radiance reachable by sampling.
      weights[size_t(y) * w + x] = (std::max(c.Luminance(), 0.f) + 1e-6f) * sin_theta;
      sum_r += c.r * sin_theta;
      sum_g += c.g * sin_theta;
      sum_b += c.b * sin_theta;
      sum_w += sin_theta;
    }
  }
  distribution_ = Distribution2D(weights, w, h);
  average_ = Color(float(sum_r / sum_w), float(sum_g / sum_w), float(sum_b / sum_w)) * scale_;
}

Vec2 EnvironmentMapLight::DirectionToUv(const Vec3& world_dir) const {
  Vec3 d = Normalize(to_local_.Vector(world_dir));
  // Mitsuba's lat-long convention (0.6 and 3): u = 0 looks along −z, the
  // image's centre along +z, v = 0 up (+y).
  float u = std::atan2(d.x, -d.z) * kInv2Pi;
  u -= std::floor(u);
  float v = SafeAcos(d.y) * kInvPi;
  return {u, v};
}

Vec3 EnvironmentMapLight::UvToDirection(Vec2 uv) const {
  float phi = uv.x * 2 * kPi, theta = uv.y * kPi;
  float s = std::sin(theta);
  Vec3 local(s * std::sin(phi), std::cos(theta), -s * std::cos(phi));
  return Normalize(to_world_.Vector(local));
}

Color EnvironmentMapLight::Lookup(Vec2 uv) const {
  float x = uv.x * image_.width - 0.5f, y = uv.y * image_.height - 0.5f;
  int x0 = int(std::floor(x)), y0 = int(std::floor(y));
  float fx = x - x0, fy = y - y0;
  auto texel = [&](int xi, int yi) {
    xi = ((xi % image_.width) + image_.width) % image_.width;  // wrap in u
    yi = std::clamp(yi, 0, image_.height - 1);                 // clamp in v
    return image_.at(xi, yi);
  };
  return (texel(x0, y0) * ((1 - fx) * (1 - fy)) + texel(x0 + 1, y0) * (fx * (1 - fy)) +
          texel(x0, y0 + 1) * ((1 - fx) * fy) + texel(x0 + 1, y0 + 1) * (fx * fy)) *
         scale_;
}

Color EnvironmentMapLight::Background(const Vec3& d) const { return Lookup(DirectionToUv(d)); }

float EnvironmentMapLight::PdfBackground(const Vec3& d) const {
  Vec2 uv = DirectionToUv(d);
  float sin_theta = std::sin(uv.y * kPi);
  if (!(sin_theta > 0)) return 0;
  return distribution_.Pdf(uv) / (2 * kPi * kPi * sin_theta);
}

LightSample EnvironmentMapLight::SampleLi(const Vec3& ref, Vec2 u) const {
  float pdf_uv;
  Vec2 uv = distribution_.Sample(u, &pdf_uv);
  float sin_theta = std::sin(uv.y * kPi);
  if (!(pdf_uv > 0) || !(sin_theta > 0)) return {};
  return SampleToward(ref, UvToDirection(uv), Lookup(uv), pdf_uv / (2 * kPi * kPi * sin_theta));
}

Color EnvironmentMapLight::Power() const {
  return average_ * (4 * kPi * kPi * radius_ * radius_);
}

}  // namespace bdlc
