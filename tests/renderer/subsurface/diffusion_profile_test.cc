// The subsurface profiles of ALGORITHM.md §6b: each g integrates to 1 over
// the plane, p_r is −π r² g'(r) and integrates to 1, radii drawn follow
// p_r (χ²), and uniform random lines with those radii hit a plane through
// the entry point, and a large sphere through it, with the expected
// density g(d) / 2 (χ² over rings of distance), for one channel and for a
// uniformly chosen channel of three.
#include "renderer/subsurface/diffusion_profile.h"

#include <cmath>
#include <functional>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "renderer/core/rng.h"
#include "renderer/subsurface/random_line.h"
#include "renderer/scene/random_line_exits.h"
#include "tests/support/chi_square.h"
#include "tests/support/test_scenes.h"

namespace bdlc {
namespace {

struct Case {
  const char* name;
  ProfileShape shape;
  Color radius;
};
const Case kCases[] = {
    {"exponential", ProfileShape::kExponential, Color(0.01f)},
    {"burley", ProfileShape::kBurley, Color(0.01f)},
    {"burley, large", ProfileShape::kBurley, Color(3.f)},
    {"exponential, tiny", ProfileShape::kExponential, Color(1e-5f)},
};

// ∫_a^b f by Simpson's rule on n (even) intervals, in double.
double Integrate(const std::function<double(double)>& f, double a, double b, int n = 20000) {
  double h = (b - a) / n, sum = f(a) + f(b);
  for (int i = 1; i < n; ++i) sum += f(a + i * h) * (i % 2 ? 4 : 2);
  return sum * h / 3;
}

// ∫_0^∞ of a function that decays like e^{−r/(3 radius)}: on [0, 120 radius]
// in pieces, finer near 0 where Burley's p_r and g·r change fastest.
double IntegrateRadial(const std::function<double(double)>& f, double radius) {
  double total = 0, a = 0;
  for (double b : {0.1, 1.0, 10.0, 40.0, 120.0}) {
    total += Integrate(f, a * radius, b * radius);
    a = b;
  }
  return total;
}

TEST(DiffusionProfile, EachChannelIntegratesToOneOverThePlane) {
  for (const Case& c : kCases) {
    DiffusionProfile p(c.shape, c.radius);
    double l = c.radius[0];
    // g · 2πr: finite at 0 for both shapes (Burley's 1/r cancels).
    double mass = IntegrateRadial([&](double r) { return r > 0 ? p.Eval(float(r), 0) * 2 * M_PI * r : 0.0; }, l);
    EXPECT_NEAR(mass, 1, 1e-4) << c.name;
    EXPECT_NEAR(IntegrateRadial([&](double r) { return p.RadiusPdf(float(r), 0); }, l), 1, 1e-4) << c.name;
  }
}

TEST(DiffusionProfile, RadiusDensityIsMinusPiRSquaredTimesTheSlope) {
  for (const Case& c : kCases) {
    DiffusionProfile p(c.shape, c.radius);
    double l = c.radius[0];
    for (double x : {0.05, 0.3, 1.0, 2.5, 7.0, 20.0}) {
      double r = x * l, h = 1e-3 * r;
      double slope = (double(p.Eval(float(r + h), 0)) - double(p.Eval(float(r - h), 0))) / (2 * h);
      double expected = -M_PI * r * r * slope;
      EXPECT_NEAR(p.RadiusPdf(float(r), 0) / expected, 1, 2e-3) << c.name << " at r = " << x << " radius";
    }
  }
}

// The counts fit at p = 10⁻⁴, with enough bins for the test to have power.
void ExpectChiSquareFits(const std::vector<double>& observed, const std::vector<double>& expected,
                         const std::string& what) {
  test::ChiSquareResult r = test::CountsChiSquare(observed, expected);
  ASSERT_GT(r.dof, 10) << what;
  EXPECT_GT(r.p_value, 1e-4) << what << ": " << r.Describe();
}

TEST(DiffusionProfile, SampledRadiiFollowTheirDensity) {
  for (const Case& c : kCases) {
    DiffusionProfile p(c.shape, c.radius);
    double l = c.radius[0], top = 30 * l;
    constexpr int kBins = 60, kSamples = 300000;
    std::vector<double> observed(kBins + 1, 0), expected(kBins + 1, 0);
    Sampler s(5, 1, 0, 0);
    for (int i = 0; i < kSamples; ++i) {
      float r = p.SampleRadius(0, s.Next1D(), s.Next1D(), s.Next1D());
      ASSERT_TRUE(std::isfinite(r) && r >= 0) << c.name;
      observed[std::min(kBins, int(r / top * kBins))] += 1;
    }
    double inside = 0;
    for (int b = 0; b < kBins; ++b) {
      expected[b] = kSamples * Integrate([&](double r) { return p.RadiusPdf(float(r), 0); }, top * b / kBins,
                                         top * (b + 1) / kBins, 200);
      inside += expected[b];
    }
    expected[kBins] = kSamples - inside;  // the tail beyond 30 radii
    ExpectChiSquareFits(observed, expected, c.name);
  }
}

// Random-line hits around an entry point at the origin on a surface whose
// hits along a segment `hits` returns, counted in rings of distance from
// the origin, against N ∫ HitDensity(d) 2πd dd per ring (a plane's area
// at distance ≤ d is π d², and so is a sphere's through the origin,
// measuring d as the straight distance: Archimedes).
void ExpectHitsFollowTheProfile(const DiffusionProfile& p, const std::string& what,
                                const std::function<int(const Chord&, Vec3*)>& hits) {
  double l = std::max({p.radius()[0], p.radius()[1], p.radius()[2]}), top = 12 * l;
  constexpr int kBins = 48, kChords = 400000;
  std::vector<double> observed(kBins + 1, 0), expected(kBins + 1, 0);
  Sampler s(9, 2, 0, 0);
  double total_hits = 0;
  for (int i = 0; i < kChords; ++i) {
    int channel = std::min(2, int(s.Next1D() * 3));
    float radius = p.SampleRadius(channel, s.Next1D(), s.Next1D(), s.Next1D());
    Chord chord = SampleChord(Vec3(0), radius, s.Next2D(), s.Next2D());
    Vec3 x[2];
    int n = hits(chord, x);
    for (int k = 0; k < n; ++k) {
      observed[std::min(kBins, int(Length(x[k]) / top * kBins))] += 1;
      total_hits += 1;
    }
  }
  double inside = 0;
  for (int b = 0; b < kBins; ++b) {
    expected[b] = kChords * Integrate([&](double d) { return d > 0 ? p.HitDensity(float(d)) * 2 * M_PI * d : 0.0; },
                                      top * b / kBins, top * (b + 1) / kBins, 400);
    inside += expected[b];
  }
  // A chord meets a surface through its centre half the time: ½ hit per chord in all.
  EXPECT_NEAR(total_hits / kChords, 0.5, 0.01) << what;
  expected[kBins] = kChords * 0.5 - inside;
  ExpectChiSquareFits(observed, expected, what);
}

TEST(DiffusionProfile, RandomLinesHitAPlaneWithHalfTheProfile) {
  auto plane = [](const Chord& c, Vec3* x) {
    float za = c.from.z, zb = c.to.z;
    if ((za > 0) == (zb > 0) || za == zb) return 0;
    float t = za / (za - zb);
    x[0] = c.from + (c.to - c.from) * t;
    return 1;
  };
  for (const Case& c : kCases) ExpectHitsFollowTheProfile(DiffusionProfile(c.shape, c.radius), c.name, plane);
  ExpectHitsFollowTheProfile(DiffusionProfile(ProfileShape::kBurley, Color(0.02f, 0.01f, 0.004f)),
                             "burley, three channels", plane);
  ExpectHitsFollowTheProfile(DiffusionProfile(ProfileShape::kExponential, Color(0.5f, 2.f, 1.f)),
                             "exponential, three channels", plane);
}

TEST(DiffusionProfile, RandomLinesHitALargeSphereWithHalfTheProfile) {
  // A sphere of radius 50 d tangent to the plane z = 0 at the origin, below it.
  for (const Case& c : kCases) {
    double big = 50 * c.radius[0];
    auto sphere = [&](const Chord& ch, Vec3* x) {
      // |from + t (to − from) − centre|² = big², t in [0, 1], in double.
      double o[3], d[3], b = 0, cc = 0, a = 0;
      for (int i = 0; i < 3; ++i) {
        o[i] = ch.from[i] - (i == 2 ? -big : 0.0);
        d[i] = double(ch.to[i]) - ch.from[i];
        a += d[i] * d[i], b += 2 * o[i] * d[i], cc += o[i] * o[i];
      }
      cc -= big * big;
      double disc = b * b - 4 * a * cc;
      if (!(disc > 0) || !(a > 0)) return 0;
      int n = 0;
      for (double sign : {-1.0, 1.0}) {
        double t = (-b + sign * std::sqrt(disc)) / (2 * a);
        if (t < 0 || t > 1) continue;
        x[n++] = Vec3(float(o[0] + t * d[0]), float(o[1] + t * d[1]), float(o[2] + t * d[2] - big));
      }
      return n;
    };
    ExpectHitsFollowTheProfile(DiffusionProfile(c.shape, c.radius), std::string(c.name) + " on a sphere", sphere);
  }
}

TEST(DiffusionProfile, RandomLinesFindExitsOnTheEntrysShapeThroughOthers) {
  // Through Embree: the entry at the origin on a rectangle (a mesh) or on
  // the top of a sphere (user geometry) of radius 0.5, under a second
  // rectangle 5 mm above, which every chord crossing it passes (a
  // subsurface segment has no visibility). d = 1 cm.
  const std::string cover =
      R"(<shape type="rectangle"><transform name="to_world"><translate z="0.005"/></transform></shape>)";
  const std::string targets[] = {
      R"(<shape type="rectangle"><transform name="to_world"><scale value="2"/></transform></shape>)",
      R"(<shape type="sphere"><point name="center" x="0" y="0" z="-0.5"/><float name="radius" value="0.5"/></shape>)"};
  for (const std::string& target : targets) {
    auto scene = test::LoadXml(test::SceneXml(target + cover + R"(<emitter type="constant"/>)", 4, 4,
                                              R"(<lookat origin="0, 0, 3" target="0, 0, 0" up="0, 1, 0"/>)"));
    ASSERT_TRUE(scene);
    // The target is what a ray up through the origin meets first.
    std::optional<SurfaceHit> below = scene->Intersect(Ray{Vec3(0.001f, 0.002f, -0.2f), Vec3(0, 0, 1)});
    ASSERT_TRUE(below);
    uint32_t shape = below->shape;
    int crossing_cover = 0;
    std::vector<SurfaceHit> exits;
    ExpectHitsFollowTheProfile(DiffusionProfile(ProfileShape::kBurley, Color(0.01f)), target,
                               [&](const Chord& c, Vec3* x) {
                                 exits.clear();
                                 ChordExits(*scene, shape, c, &exits);
                                 crossing_cover += (c.from.z - 0.005f) * (c.to.z - 0.005f) < 0;
                                 for (size_t k = 0; k < exits.size() && k < 2; ++k) x[k] = exits[k].p;
                                 return int(std::min<size_t>(exits.size(), 2));
                               });
    EXPECT_GT(crossing_cover, 10000) << "the cover must be in the chords' way for the test to mean anything";
  }
}

}  // namespace
}  // namespace bdlc
