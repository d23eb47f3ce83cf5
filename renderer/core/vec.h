// Small fixed-size vectors for geometry and RGB colour.
//
// Vec3 is used for points, directions and normals alike (the distinction is
// carried by names, as in Mitsuba); Color is a separate type so a radiance
// can never be added to a position by accident.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <fmt/format.h>

namespace bdlc {

constexpr float kPi = 3.14159265358979323846f;
constexpr float kInvPi = 0.31830988618379067154f;
constexpr float kInv2Pi = 0.15915494309189533577f;
constexpr float kInv4Pi = 0.07957747154594766788f;
constexpr float kInfinity = INFINITY;

struct Vec2 {
  float x = 0, y = 0;
  constexpr Vec2() = default;
  constexpr Vec2(float x_, float y_) : x(x_), y(y_) {}
  constexpr Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  constexpr Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  constexpr Vec2 operator*(float s) const { return {x * s, y * s}; }
};

struct Vec3 {
  float x = 0, y = 0, z = 0;
  constexpr Vec3() = default;
  constexpr Vec3(float x_, float y_, float z_) : x(x_), y(y_), z(z_) {}
  constexpr explicit Vec3(float v) : x(v), y(v), z(v) {}

  constexpr float operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
  constexpr float& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
  constexpr Vec3 operator+(const Vec3& o) const { return {x + o.x, y + o.y, z + o.z}; }
  constexpr Vec3 operator-(const Vec3& o) const { return {x - o.x, y - o.y, z - o.z}; }
  constexpr Vec3 operator-() const { return {-x, -y, -z}; }
  constexpr Vec3 operator*(float s) const { return {x * s, y * s, z * s}; }
  constexpr Vec3 operator/(float s) const { return {x / s, y / s, z / s}; }
  constexpr Vec3 operator*(const Vec3& o) const { return {x * o.x, y * o.y, z * o.z}; }
  constexpr Vec3& operator+=(const Vec3& o) { x += o.x; y += o.y; z += o.z; return *this; }
  constexpr Vec3& operator-=(const Vec3& o) { x -= o.x; y -= o.y; z -= o.z; return *this; }
  constexpr Vec3& operator*=(float s) { x *= s; y *= s; z *= s; return *this; }
  constexpr bool operator==(const Vec3& o) const = default;
};

constexpr Vec3 operator*(float s, const Vec3& v) { return v * s; }
constexpr float Dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr float AbsDot(const Vec3& a, const Vec3& b) {
  float d = Dot(a, b);
  return d < 0 ? -d : d;
}
constexpr Vec3 Cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline float LengthSquared(const Vec3& v) { return Dot(v, v); }
inline float Length(const Vec3& v) { return std::sqrt(Dot(v, v)); }
inline Vec3 Normalize(const Vec3& v) { return v / Length(v); }
inline Vec3 Min(const Vec3& a, const Vec3& b) {
  return {std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)};
}
inline Vec3 Max(const Vec3& a, const Vec3& b) {
  return {std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)};
}
inline float MaxComponent(const Vec3& v) { return std::max(v.x, std::max(v.y, v.z)); }
inline bool IsFinite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
// Mirror `w` about `n`; both point away from the surface.
inline Vec3 Reflect(const Vec3& w, const Vec3& n) { return 2.f * Dot(w, n) * n - w; }

// Linear RGB (Rec. 709 primaries). Radiance, reflectance and throughput.
struct Color {
  float r = 0, g = 0, b = 0;
  constexpr Color() = default;
  constexpr Color(float r_, float g_, float b_) : r(r_), g(g_), b(b_) {}
  constexpr explicit Color(float v) : r(v), g(v), b(v) {}

  constexpr float operator[](int i) const { return i == 0 ? r : (i == 1 ? g : b); }
  constexpr float& operator[](int i) { return i == 0 ? r : (i == 1 ? g : b); }
  constexpr Color operator+(const Color& o) const { return {r + o.r, g + o.g, b + o.b}; }
  constexpr Color operator-(const Color& o) const { return {r - o.r, g - o.g, b - o.b}; }
  constexpr Color operator*(const Color& o) const { return {r * o.r, g * o.g, b * o.b}; }
  constexpr Color operator/(const Color& o) const { return {r / o.r, g / o.g, b / o.b}; }
  constexpr Color operator*(float s) const { return {r * s, g * s, b * s}; }
  constexpr Color operator/(float s) const { return {r / s, g / s, b / s}; }
  constexpr Color& operator+=(const Color& o) { r += o.r; g += o.g; b += o.b; return *this; }
  constexpr Color& operator-=(const Color& o) { r -= o.r; g -= o.g; b -= o.b; return *this; }
  constexpr Color& operator*=(const Color& o) { r *= o.r; g *= o.g; b *= o.b; return *this; }
  constexpr Color& operator*=(float s) { r *= s; g *= s; b *= s; return *this; }
  constexpr bool operator==(const Color& o) const = default;

  constexpr bool IsBlack() const { return r == 0 && g == 0 && b == 0; }
  constexpr float Max() const { return std::max(r, std::max(g, b)); }
  constexpr float Min() const { return std::min(r, std::min(g, b)); }
  constexpr float Average() const { return (r + g + b) * (1.f / 3.f); }
  // Rec. 709 luminance.
  constexpr float Luminance() const { return 0.212671f * r + 0.715160f * g + 0.072169f * b; }
  bool IsFinite() const { return std::isfinite(r) && std::isfinite(g) && std::isfinite(b); }
};
constexpr Color operator*(float s, const Color& c) { return c * s; }
inline Color Exp(const Color& c) { return {std::exp(c.r), std::exp(c.g), std::exp(c.b)}; }
inline Color Sqrt(const Color& c) { return {std::sqrt(c.r), std::sqrt(c.g), std::sqrt(c.b)}; }

// Axis-aligned bounding box.
struct Bounds3 {
  Vec3 lo{kInfinity}, hi{-kInfinity};
  void Extend(const Vec3& p) { lo = Min(lo, p); hi = Max(hi, p); }
  void Extend(const Bounds3& b) { lo = Min(lo, b.lo); hi = Max(hi, b.hi); }
  bool Empty() const { return lo.x > hi.x; }
  Vec3 Center() const { return (lo + hi) * 0.5f; }
  Vec3 Diagonal() const { return hi - lo; }
};

}  // namespace bdlc

template <>
struct fmt::formatter<bdlc::Vec3> : fmt::formatter<float> {
  template <typename Ctx>
  auto format(const bdlc::Vec3& v, Ctx& ctx) const {
    return fmt::format_to(ctx.out(), "({}, {}, {})", v.x, v.y, v.z);
  }
};
template <>
struct fmt::formatter<bdlc::Color> : fmt::formatter<float> {
  template <typename Ctx>
  auto format(const bdlc::Color& c, Ctx& ctx) const {
    return fmt::format_to(ctx.out(), "rgb({}, {}, {})", c.r, c.g, c.b);
  }
};
