#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "renderer/camera/camera.h"
#include "renderer/camera/pixel_filter.h"
#include "renderer/core/rng.h"
#include "tests/support/chi_square.h"

namespace bdlc {
namespace {

CameraParams Params(int w, int h, float fov, CameraParams::FovAxis axis) {
  CameraParams p;
  p.width = w;
  p.height = h;
  p.fov_deg = fov;
  p.fov_axis = axis;
  p.near_clip = 0;
  p.to_world = Transform::LookAt({0, 0, 0}, {0, 0, 1}, {0, 1, 0});
  return p;
}

float AngleDeg(const Vec3& a, const Vec3& b) { return std::acos(Dot(a, b)) * 180 / kPi; }

TEST(Camera, FieldOfViewSpansTheChosenAxis) {
  using A = CameraParams::FovAxis;
  // 200×100 image, fov 60° along x: the left and right edge centres are 60° apart.
  Camera cx(Params(200, 100, 60, A::kX));
  EXPECT_NEAR(AngleDeg(cx.GenerateRay({0, 50}, {}).d, cx.GenerateRay({200, 50}, {}).d), 60, 1e-3);
  Camera cs(Params(200, 100, 60, A::kSmaller));  // smaller = y here
  EXPECT_NEAR(AngleDeg(cs.GenerateRay({100, 0}, {}).d, cs.GenerateRay({100, 100}, {}).d), 60, 1e-3);
  Camera cd(Params(200, 100, 60, A::kDiagonal));
  EXPECT_NEAR(AngleDeg(cd.GenerateRay({0, 0}, {}).d, cd.GenerateRay({200, 100}, {}).d), 60, 1e-3);
  // Image centre looks along +z; image right is world -x (Mitsuba: +x is left).
  EXPECT_NEAR(cx.GenerateRay({100, 50}, {}).d.z, 1, 1e-6);
  EXPECT_LT(cx.GenerateRay({190, 50}, {}).d.x, 0);
  EXPECT_GT(cx.GenerateRay({100, 5}, {}).d.y, 0);  // image top is +y
}

TEST(Camera, ThinLensRaysMeetOnTheFocusPlane) {
  CameraParams p = Params(64, 64, 40, CameraParams::FovAxis::kX);
  p.aperture_radius = 0.5f;
  p.focus_distance = 7;
  Camera cam(p);
  Sampler s(1, 2, 3, 4);
  Vec3 first;
  for (int i = 0; i < 50; ++i) {
    Ray r = cam.GenerateRay({20.5f, 40.25f}, s.Next2D());
    Vec3 at = r.o + r.d * ((7 - r.o.z) / r.d.z);
    if (i == 0) first = at;
    EXPECT_NEAR(at.x, first.x, 1e-4f);
    EXPECT_NEAR(at.y, first.y, 1e-4f);
    EXPECT_LE(std::hypot(r.o.x, r.o.y), 0.5f + 1e-6f);
  }
  // A pinhole passes the above: the lens must also be used — the rays of
  // one pixel start over the aperture and spread apart off the focus plane.
  float spread_origin = 0, spread_near = 0;
  Ray r0 = cam.GenerateRay({20.5f, 40.25f}, Vec2(0.5f, 0.5f));
  for (int i = 0; i < 50; ++i) {
    Ray r = cam.GenerateRay({20.5f, 40.25f}, s.Next2D());
    spread_origin = std::max(spread_origin, Length(r.o - r0.o));
    Vec3 a = r.o + r.d * ((3 - r.o.z) / r.d.z), b = r0.o + r0.d * ((3 - r0.o.z) / r0.d.z);
    spread_near = std::max(spread_near, Length(a - b));
  }
  EXPECT_GT(spread_origin, 0.25f) << "rays all start at one point: a pinhole";
  EXPECT_GT(spread_near, 0.1f) << "rays meet off the focus plane: no depth of field";
}

// 1-D chi-square of filter offsets against the filter's shape.
double FilterPValue(const PixelFilter& f, const std::function<double(double)>& shape) {
  constexpr int kBins = 64, kN = 400000;
  float r = f.radius();
  std::vector<double> obs(kBins, 0), expct(kBins, 0);
  Sampler s(5, 5, 5, 5);
  for (int i = 0; i < kN; ++i) {
    Vec2 o = f.Sample(s.Next2D());
    EXPECT_LE(std::abs(o.x), r);
    obs[std::min(int((o.x + r) / (2 * r) * kBins), kBins - 1)] += 1;
  }
  double total = 0;
  for (int b = 0; b < kBins; ++b) {
    for (int k = 0; k < 64; ++k) expct[b] += shape(-r + 2 * r * (b + (k + 0.5) / 64) / kBins);
    total += expct[b];
  }
  double chi2 = 0;
  for (int b = 0; b < kBins; ++b) {
    double e = expct[b] / total * kN;
    chi2 += (obs[b] - e) * (obs[b] - e) / e;
  }
  return test::ChiSquarePValue(chi2, kBins - 1);
}

TEST(PixelFilter, OffsetsFollowTheFilterShapes) {
  EXPECT_GT(FilterPValue(PixelFilter::Box(), [](double) { return 1.0; }), 1e-3);
  EXPECT_GT(FilterPValue(PixelFilter::Tent(), [](double x) { return 1 - std::abs(x); }), 1e-3);
  const double tail = std::exp(-2 * 2 / (2 * 0.25));
  EXPECT_GT(FilterPValue(PixelFilter::Gaussian(),
                         [&](double x) { return std::exp(-x * x / (2 * 0.25)) - tail; }),
            1e-3);
  EXPECT_EQ(PixelFilter::Gaussian().Describe(), "gaussian(stddev=0.5, radius=2)");
}

}  // namespace
}  // namespace bdlc
