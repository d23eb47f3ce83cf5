// Grid media (MEDIA.md §5.6–§5.7): a constant grid is the homogeneous
// medium in both lookup conventions, with and without a 3× majorant; delta
// tracking, ratio tracking and quadrature agree on the shared test grid;
// the majorant bounds σ_t at every point of every walked cell.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "renderer/core/rng.h"
#include "renderer/media/const_volume.h"
#include "renderer/media/fiber_phase.h"
#include "renderer/media/heterogeneous_medium.h"
#include "renderer/media/isotropic_phase.h"
#include "renderer/sampling/warp.h"

namespace bdlc {
namespace {

std::shared_ptr<VoxelGrid> Constant(int n, float value) {
  auto g = std::make_shared<VoxelGrid>();
  g->res[0] = g->res[1] = g->res[2] = n;
  g->bounds.lo = Vec3(0, 0, 0);
  g->bounds.hi = Vec3(1, 1, 1);
  g->data.assign(size_t(n) * n * n, value);
  return g;
}

std::shared_ptr<GridVolume> Place(std::shared_ptr<const VoxelGrid> g, GridConvention c,
                                  Transform to_world = Transform(), GridWrap wrap = GridWrap::kClamp) {
  GridPlacement p;
  p.to_world = to_world;
  p.box = g->bounds;
  p.convention = c;
  p.wrap = wrap;
  return std::make_shared<GridVolume>(std::move(g), p);
}

HeterogeneousMedium Medium(std::shared_ptr<GridVolume> density, float scale, float majorant = 1,
                           Color albedo = Color(0.8f)) {
  return HeterogeneousMedium(std::move(density), std::make_shared<ConstVolume>(albedo), scale,
                             std::make_unique<IsotropicPhase>(), majorant);
}

std::shared_ptr<VoxelGrid> SharedSigmaT() {
  std::filesystem::path path = std::filesystem::path(BDLC_SHARED_DIR) / "scenes/volumes/sigmat.vol";
  if (!std::filesystem::exists(path)) return nullptr;
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return std::make_shared<VoxelGrid>(DecodeVolFile(ss.str(), path.string()));
}

// Binomial or bounded-mean tolerance: 4 standard errors, at least `floor`.
double Tol(double p, int n, double floor = 1e-4) {
  return std::max(floor, 4 * std::sqrt(std::max(p * (1 - p), 1e-6) / n));
}

TEST(HeterogeneousMedium, AConstantGridIsTheHomogeneousMedium) {
  // The box is [0, 2]³ in the world (the grid's unit box scaled by 2).
  const float sigma = 1.3f;
  const Transform to_world = Transform::Scale(Vec3(2, 2, 2));
  for (GridConvention c : {GridConvention::kVertexCentred, GridConvention::kCellCentred})
    for (float majorant : {1.f, 3.f}) {
      HeterogeneousMedium m = Medium(Place(Constant(16, 1), c, to_world), sigma, majorant);
      EXPECT_NEAR(m.majorant().max(), sigma * majorant, 1e-4);
      Sampler s(3, 1, int(c) * 10 + int(majorant), 0);
      for (int ray = 0; ray < 6; ++ray) {
        Vec3 o(0.3f + 0.2f * ray, 0.5f, 1.f), d = Normalize(Vec3(0.4f, 0.3f, ray % 2 ? 0.5f : -0.5f));
        const float length = 0.9f;  // stays inside the box
        const double tr = std::exp(-double(sigma) * length);
        const int n = 20000;
        double sum_tr = 0, passed = 0, t_scattered = 0;
        int out_of_range = 0;
        for (int i = 0; i < n; ++i) {
          float est = m.Transmittance(o, d, length, s).r;
          out_of_range += !(est >= 0 && est <= 1);
          sum_tr += est;
          MediumSample f = m.SampleDistance(o, d, length, s);
          if (f.scattered) {
            t_scattered += f.t;
            EXPECT_EQ(f.weight, Color(0.8f));
          } else {
            passed += 1;
            EXPECT_EQ(f.weight, Color(1));
          }
        }
        std::string what = fmt::format("convention {} majorant {} ray {}", int(c), majorant, ray);
        EXPECT_EQ(out_of_range, 0) << what;
        EXPECT_NEAR(sum_tr / n, tr, Tol(tr, n)) << "ratio tracking, " << what;
        EXPECT_NEAR(passed / n, tr, Tol(tr, n)) << "delta tracking, " << what;
        // E[t · 1{t < ℓ}] = (1 − e^{−σℓ}(1 + σℓ))/σ: the collision distances.
        double mean_t = (1 - tr * (1 + sigma * length)) / sigma;
        EXPECT_NEAR(t_scattered / n, mean_t, 4 * length * std::sqrt(0.25 / n)) << what;
      }
    }
}

TEST(HeterogeneousMedium, DeltaRatioAndQuadratureAgreeOnTheSharedGrid) {
  auto grid = SharedSigmaT();
  if (!grid) GTEST_SKIP() << "../shared/scenes/volumes/sigmat.vol is absent";
  auto density = Place(grid, GridConvention::kVertexCentred);
  HeterogeneousMedium m = Medium(density, 1);
  Sampler s(7, 2, 3, 4);
  const double step = 1.0 / (15 * 64);  // a voxel over 64
  for (int ray = 0; ray < 50; ++ray) {
    // From a point inside the box toward a random direction, to its exit.
    Vec3 o(0.1f + 0.8f * s.Next1D(), 0.1f + 0.8f * s.Next1D(), 0.1f + 0.8f * s.Next1D());
    Vec3 d = SquareToUniformSphere(s.Next2D());
    float length = kInfinity;
    for (int a = 0; a < 3; ++a)
      if (d[a] != 0) length = std::min(length, ((d[a] > 0 ? 1 : 0) - o[a]) / d[a]);
    int n_steps = std::max(2, 2 * int(std::ceil(length / step / 2)));
    double h = length / n_steps, integral = 0;
    for (int k = 0; k <= n_steps; ++k) {
      double w = k == 0 || k == n_steps ? 1 : (k % 2 ? 4 : 2);
      integral += w * m.SigmaT(o + d * float(k * h));
    }
    double tr = std::exp(-integral * h / 3);
    const int n_delta = 100000, n_ratio = 10000;
    double passed = 0, ratio = 0, ratio2 = 0;
    for (int i = 0; i < n_delta; ++i) passed += !m.SampleDistance(o, d, length, s).scattered;
    for (int i = 0; i < n_ratio; ++i) {
      double e = m.Transmittance(o, d, length, s).r;
      ASSERT_TRUE(e >= 0 && e <= 1) << e;
      ratio += e;
      ratio2 += e * e;
    }
    double ratio_mean = ratio / n_ratio;
    double ratio_err = std::sqrt(std::max(0.0, ratio2 / n_ratio - ratio_mean * ratio_mean) / n_ratio);
    std::string what = fmt::format("ray {} from {} along {}, length {}", ray, o, d, length);
    EXPECT_NEAR(passed / n_delta, tr, Tol(tr, n_delta)) << "delta, " << what;
    EXPECT_NEAR(ratio_mean, tr, std::max(1e-4, 4 * ratio_err)) << "ratio, " << what;
  }
}

TEST(HeterogeneousMedium, TheMajorantBoundsEveryPointOfEveryCell) {
  auto shared = SharedSigmaT();
  // A rough grid too, so the test runs without ../shared: hashed values.
  auto rough = std::make_shared<VoxelGrid>(*Constant(37, 0));
  for (size_t i = 0; i < rough->data.size(); ++i) rough->data[i] = float(Mix64(i) % 1000) / 100;
  Transform tilt = Transform::Rotate(Vec3(1, 2, 3), 40) * Transform::Scale(Vec3(3, 1, 2));
  std::vector<std::shared_ptr<GridVolume>> volumes = {
      Place(rough, GridConvention::kVertexCentred, tilt),
      Place(rough, GridConvention::kCellCentred, tilt, GridWrap::kRepeat),
      Place(rough, GridConvention::kCellCentred, tilt, GridWrap::kMirror)};
  if (shared) volumes.push_back(Place(shared, GridConvention::kVertexCentred));
  for (size_t v = 0; v < volumes.size(); ++v) {
    HeterogeneousMedium m = Medium(volumes[v], 2.5f);
    Bounds3 wb = volumes[v]->WorldBounds();
    Sampler s(9, 9, v, 0);
    int violations = 0, gaps = 0, cells = 0;
    for (int ray = 0; ray < 300; ++ray) {
      Vec3 o(wb.lo.x + (wb.hi.x - wb.lo.x) * s.Next1D(), wb.lo.y + (wb.hi.y - wb.lo.y) * s.Next1D(),
               wb.lo.z + (wb.hi.z - wb.lo.z) * s.Next1D());
      Vec3 d = SquareToUniformSphere(s.Next2D());
      float last = -1;
      m.majorant().Walk(o, d, 100, [&](float t0, float t1, float bar) {
        ++cells;
        if (last >= 0 && std::abs(t0 - last) > 1e-4f * std::max(1.f, last)) ++gaps;
        last = t1;
        for (int k = 0; k < 20; ++k) {
          float t = t0 + (t1 - t0) * (k < 2 ? float(k) : s.Next1D());
          float sigma = m.SigmaT(o + d * t);
          if (sigma > bar && ++violations < 5)
            ADD_FAILURE() << fmt::format("volume {}: σ_t {} > σ̄ {} at t {} in [{}, {}]", v, sigma,
                                         bar, t, t0, t1);
        }
        return true;
      });
    }
    EXPECT_EQ(violations, 0) << "volume " << v;
    EXPECT_EQ(gaps, 0) << "the walk's cells must follow one another";
    EXPECT_GT(cells, 300) << "volume " << v;
  }
}

TEST(HeterogeneousMedium, FibersTransmitMoreAlongThemselves) {
  // MEDIA.md §5.5: fibers along x, density 1, γ = 0.1, a path of 0.8:
  // T_x = e^{−2σ(t)·0.8}, T_y = T_z = e^{−2σ(⟂)·0.8}, 2σ(t) = 0.159577,
  // 2σ(⟂) = 1.266824.
  HeterogeneousMedium m(Place(Constant(8, 1), GridConvention::kCellCentred),
                        std::make_shared<ConstVolume>(Color(0.9f)), 1, std::make_unique<FiberPhase>(0.1f), 1,
                        std::make_shared<ConstVolume>(Color(1), Vec3(1, 0, 0)));
  EXPECT_NEAR(m.SigmaT(Vec3(0.5f, 0.5f, 0.5f), Vec3(1, 0, 0)), 0.159577, 1e-5);
  EXPECT_NEAR(m.SigmaT(Vec3(0.5f, 0.5f, 0.5f), Vec3(0, 0, -1)), 1.266824, 1e-5);
  Sampler s(8, 8, 8, 8);
  const Vec3 o(0.1f, 0.1f, 0.1f);
  for (const auto& [d, sigma] : {std::pair{Vec3(1, 0, 0), 0.159577}, {Vec3(0, 1, 0), 1.266824}, {Vec3(0, 0, 1), 1.266824}}) {
    double tr = std::exp(-sigma * 0.8);
    const int n = 40000;
    double ratio = 0, passed = 0;
    for (int i = 0; i < n; ++i) {
      ratio += m.Transmittance(o, d, 0.8f, s).r;
      MediumSample f = m.SampleDistance(o, d, 0.8f, s);
      passed += !f.scattered;
      if (f.scattered) ASSERT_NEAR(std::abs(f.phase_ctx.fiber.x), 1, 1e-5) << "the vertex carries its fiber";
    }
    EXPECT_NEAR(ratio / n, tr, Tol(tr, n)) << "ratio tracking along " << fmt::format("{}", d);
    EXPECT_NEAR(passed / n, tr, Tol(tr, n)) << "delta tracking along " << fmt::format("{}", d);
  }
}

TEST(HeterogeneousMedium, RaysOutsideTheBoxSeeNothing) {
  HeterogeneousMedium m = Medium(Place(Constant(8, 1), GridConvention::kCellCentred), 5);
  Sampler s(1, 1, 1, 1);
  Vec3 o(-1, 0.5f, 0.5f);
  EXPECT_EQ(m.Transmittance(o, Vec3(0, 1, 0), 10, s).r, 1);
  EXPECT_FALSE(m.SampleDistance(o, Vec3(-1, 0, 0), kInfinity, s).scattered);
  // Entering from outside: the part before the box is clear.
  double sum = 0;
  for (int i = 0; i < 20000; ++i) sum += m.Transmittance(o, Vec3(1, 0, 0), 1.2f, s).r;
  EXPECT_NEAR(sum / 20000, std::exp(-5 * 0.2), Tol(std::exp(-1), 20000));
}

}  // namespace
}  // namespace bdlc
