// Media as Mitsuba 0.6 and 3 write them (MEDIA.md §1): every way to give
// a homogeneous medium's coefficients, presets, grids, where media attach
// (shapes' sides, the sensor, lights), null boundaries, and a clear error
// naming the line for each thing bdlc refuses.
#include <fstream>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "renderer/core/error.h"
#include "renderer/media/henyey_greenstein.h"
#include "renderer/media/heterogeneous_medium.h"
#include "renderer/media/homogeneous_medium.h"
#include "renderer/media/voxel_grid.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_scenes.h"

namespace bdlc {
namespace {

using test::LoadXml;

// A scene of `version` with a light, a sensor (holding `sensor_extra`) and `body`.
std::string Doc(const std::string& version, const std::string& body, const std::string& sensor_extra = "") {
  return fmt::format(R"(<scene version="{}">
<emitter type="constant"/>
<sensor type="perspective">{}<film type="hdrfilm"><integer name="width" value="4"/><integer name="height" value="4"/></film></sensor>
{}
</scene>)",
                     version, sensor_extra, body);
}

const HomogeneousMedium& Homogeneous(const Scene& s, int i = 0) {
  auto* m = dynamic_cast<const HomogeneousMedium*>(s.media().at(i).get());
  EXPECT_NE(m, nullptr);
  return *m;
}

void ExpectColor(const Color& c, const Color& want, const char* what) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], want[k], 1e-4f * std::max(1.f, want[k])) << what << " channel " << k;
}

std::string Inside(const std::string& medium) {
  return medium + R"(<shape type="sphere"><ref name="interior" id="m"/></shape>)";
}

TEST(MediumLoading, Mitsuba06HomogeneousCoefficientsInEveryForm) {
  auto a = LoadXml(Doc("0.6.0", Inside(R"(<medium type="homogeneous" id="m">
    <rgb name="sigmaS" value="1, 2, 3"/><rgb name="sigmaA" value="0.5"/><float name="scale" value="2"/></medium>)")));
  ExpectColor(Homogeneous(*a).sigma_s(), Color(2, 4, 6), "sigmaS × scale");
  ExpectColor(Homogeneous(*a).sigma_t(), Color(3, 5, 7), "sigmaT = (sigmaS + sigmaA) × scale");
  auto b = LoadXml(Doc("0.6.0", Inside(R"(<medium type="homogeneous" id="m">
    <float name="sigmaT" value="4"/><rgb name="albedo" value="0.25, 0.5, 1"/></medium>)")));
  ExpectColor(Homogeneous(*b).sigma_s(), Color(1, 2, 4), "albedo × sigmaT");
  // No coefficients: the Skin1 preset, × 100 as Mitsuba 0.6's code has it.
  auto c = LoadXml(Doc("0.6.0", Inside(R"(<medium type="homogeneous" id="m"/>)")));
  ExpectColor(Homogeneous(*c).sigma_s(), Color(74, 88, 101), "Skin1 σ_s");
  ExpectColor(Homogeneous(*c).sigma_t(), Color(77.2f, 105, 149), "Skin1 σ_t");
  // A preset with anisotropy: σ_s reduced by (1 − g), case-insensitively named.
  auto d = LoadXml(Doc("0.6.0", Inside(R"(<medium type="homogeneous" id="m"><string name="material" value="regular milk"/></medium>)")));
  ExpectColor(Homogeneous(*d).sigma_s(), Color(1820.52f * 0.25f, 2038.26f * 0.286f, 2236.98f * 0.319f),
              "Regular Milk reduced σ_s");
  // `g` reduces given coefficients too (src/librender/medium.cpp).
  auto e = LoadXml(Doc("0.6.0", Inside(R"(<medium type="homogeneous" id="m">
    <float name="sigmaS" value="2"/><float name="sigmaA" value="1"/><float name="g" value="0.5"/></medium>)")));
  ExpectColor(Homogeneous(*e).sigma_s(), Color(1), "σ_s (1 − g)");
  // The default phase function is isotropic; hg's g defaults to 0.8.
  auto f = LoadXml(Doc("0.6.0", Inside(R"(<medium type="homogeneous" id="m"><float name="sigmaT" value="1"/>
    <phase type="hg"/></medium>)")));
  auto* hg = dynamic_cast<const HenyeyGreenstein*>(&f->media()[0]->phase());
  ASSERT_NE(hg, nullptr);
  EXPECT_FLOAT_EQ(hg->g(), 0.8f);
}

TEST(MediumLoading, Mitsuba3HomogeneousDefaults) {
  auto s = LoadXml(Doc("3.0.0", R"(<medium type="homogeneous" id="m"><float name="scale" value="3"/></medium>
    <shape type="sphere"><bsdf type="null"/><ref name="interior" id="m"/></shape>)"));
  ExpectColor(Homogeneous(*s).sigma_t(), Color(3), "sigma_t 1 × scale");
  ExpectColor(Homogeneous(*s).sigma_s(), Color(2.25f), "albedo 0.75");
  EXPECT_EQ(s->shapes()[0].bsdf, nullptr) << "<bsdf type=\"null\"/> is an index-matched boundary";
  // Mitsuba 3 gives a shape without a BSDF a diffuse one, medium or not.
  auto d = LoadXml(Doc("3.0.0", R"(<medium type="homogeneous" id="m"/>
    <shape type="sphere"><ref name="interior" id="m"/></shape>)"));
  EXPECT_NE(d->shapes()[0].bsdf, nullptr);
}

TEST(MediumLoading, MediaAttachToShapesSensorsAndLightsOnce) {
  auto s = LoadXml(Doc("0.6.0", R"(
    <medium type="homogeneous" id="fog"><float name="sigmaT" value="1"/></medium>
    <medium type="homogeneous" id="ink"><float name="sigmaT" value="9"/></medium>
    <shape type="sphere"><ref name="interior" id="ink"/><ref name="exterior" id="fog"/></shape>
    <shape type="cube"><ref name="interior" id="fog"/><bsdf type="dielectric"/></shape>
    <shape type="rectangle"><bsdf type="diffuse"/></shape>
    <emitter type="point"><ref id="fog"/></emitter>)",
                       R"(<ref id="fog"/>)"));
  ASSERT_EQ(s->media().size(), 2u) << "each <medium> is built once, however often it is referred to";
  const auto& shapes = s->shapes();
  int fog = shapes[0].exterior, ink = shapes[0].interior;
  EXPECT_NE(fog, ink);
  EXPECT_FLOAT_EQ(Homogeneous(*s, ink).sigma_t().r, 9);
  EXPECT_EQ(shapes[0].bsdf, nullptr) << "Mitsuba 0.6: a transition without a BSDF is null";
  EXPECT_EQ(shapes[1].interior, fog);
  EXPECT_EQ(shapes[1].exterior, -1);
  EXPECT_NE(shapes[1].bsdf, nullptr);
  EXPECT_FALSE(shapes[2].IsMediumTransition());
  EXPECT_EQ(s->camera_medium(), fog);
  EXPECT_EQ(s->LightMedium(s->lights()[1].get()), fog);
  EXPECT_TRUE(s->has_media());
}

TEST(MediumLoading, AGridMediumReadsItsFileAndPlacesIt) {
  VoxelGrid g;
  g.res[0] = g.res[1] = g.res[2] = 4;
  g.bounds.lo = Vec3(0, 0, 0);
  g.bounds.hi = Vec3(1, 1, 1);
  g.data.assign(64, 0.5f);
  std::string path = (test::TempDir("medium_loading") / "d.vol").string();
  std::ofstream(path, std::ios::binary) << EncodeVolFile(g);
  auto s = LoadXml(Doc("0.6.0", fmt::format(R"(<medium type="heterogeneous" id="m">
    <volume name="density" type="gridvolume"><string name="filename" value="{}"/>
      <point name="min" x="-2" y="-2" z="-2"/><point name="max" x="2" y="2" z="2"/></volume>
    <volume name="albedo" type="constvolume"><rgb name="value" value="0.9"/></volume>
    <float name="scale" value="4"/></medium>)",
                                            path) +
                                    R"(<shape type="sphere"><ref name="interior" id="m"/></shape>)"));
  auto* m = dynamic_cast<const HeterogeneousMedium*>(s->media()[0].get());
  ASSERT_NE(m, nullptr);
  EXPECT_FLOAT_EQ(m->SigmaT(Vec3(0.1f, -1, 1)), 2) << "density 0.5 × scale 4, inside min..max";
  EXPECT_EQ(m->SigmaT(Vec3(0, 0, 3)), 0) << "outside the box";
}

TEST(MediumLoading, WhatIsRefusedIsNamedWithItsLine) {
  std::string missing = (test::TempDir("medium_loading") / "missing.vol").string();
  std::string truncated = (test::TempDir("medium_loading") / "truncated.vol").string();
  std::ofstream(truncated, std::ios::binary) << std::string("VOL\x03\x01\x00\x00\x00", 8);
  VoxelGrid rgb;
  rgb.res[0] = rgb.res[1] = rgb.res[2] = 2;
  rgb.channels = 3;
  rgb.bounds.lo = Vec3(0, 0, 0);
  rgb.bounds.hi = Vec3(1, 1, 1);
  rgb.data.assign(24, 0.5f);
  std::string rgb_path = (test::TempDir("medium_loading") / "rgb.vol").string();
  std::ofstream(rgb_path, std::ios::binary) << EncodeVolFile(rgb);
  auto grid = [](const std::string& file) {
    return fmt::format(R"(<medium type="heterogeneous" id="m">
    <volume name="density" type="gridvolume"><string name="filename" value="{}"/></volume>
    <volume name="albedo" type="constvolume"><float name="value" value="0.5"/></volume></medium>)", file);
  };
  std::string good = (test::TempDir("medium_loading") / "good.vol").string();
  std::ofstream(good, std::ios::binary) << EncodeVolFile(rgb);
  auto tiled = [&](const std::string& params) {
    return fmt::format(R"(<medium type="heterogeneous" id="m">
    <volume name="density" type="bdlc_tiled"><string name="filename" value="{}"/>{}</volume></medium>)", good, params);
  };
  const std::string box = R"(<point name="min" x="0" y="0" z="0"/><point name="max" x="1" y="1" z="0.01"/>)";
  struct Bad {
    std::string medium, says;
  };
  const Bad bad[] = {
      {tiled(""), "needs the box it fills"},
      {tiled(box), "needs its tile's size"},
      {tiled(box + R"(<vector name="tile" x="0" y="0.1" z="0"/>)"), "positive and finite"},
      {tiled(box + R"(<vector name="tile" x="0.1" y="0.1" z="0"/><float name="warp" value="0.2"/>)"), "folds space"},
      {tiled(box + R"(<vector name="tile" x="0.1" y="0.1" z="0"/><float name="warp" value="-1"/>)"), "warp must be"},
      {R"(<medium type="homogeneous" id="m"><float name="sigmaT" value="1"/><float name="sigmaA" value="1"/></medium>)", "not a mix"},
      {R"(<medium type="homogeneous" id="m"><string name="material" value="skin1"/><float name="sigmaT" value="1"/></medium>)", "not both"},
      {R"(<medium type="homogeneous" id="m"><string name="material" value="cheese"/></medium>)", "unknown material preset 'cheese'"},
      {R"(<medium type="homogeneous" id="m"><float name="sigmaS" value="-1"/></medium>)", ">= 0"},
      {R"(<medium type="homogeneous" id="m"><phase type="hg"><float name="g" value="1"/></phase></medium>)", "(-1, 1)"},
      {R"(<medium type="homogeneous" id="m"><phase type="microflake"><float name="stddev" value="0.1"/></phase></medium>)", "needs fiber orientations"},
      {R"(<medium type="homogeneous" id="m"><phase type="microflake"/></medium>)", "needs its stddev"},
      {R"(<medium type="homogeneous" id="m"><phase type="microflake"><float name="stddev" value="0.001"/></phase></medium>)", "must lie in [0.005, 4]"},
      {R"(<medium type="homogeneous" id="m"><phase type="sggx"/></medium>)", "use a heterogeneous medium"},
      {R"(<medium type="homogeneous" id="m"><phase type="rayleigh"/></medium>)", "unsupported phase function 'rayleigh'"},
      {R"(<medium type="homogeneous" id="m"><phase type="isotropic"/><phase type="isotropic"/></medium>)", "more than one phase"},
      {R"(<medium type="fancy" id="m"/>)", "unsupported medium type 'fancy'"},
      {R"(<medium type="heterogeneous" id="m"/>)", "needs a 'density' volume"},
      {grid(missing), "missing.vol"},
      {grid(truncated), "truncated.vol"},
      {grid(rgb_path), "spectral tracking"},
  };
  for (const Bad& b : bad) test::ExpectRefused(Doc("0.6.0", Inside(b.medium)), b.says);
  // Where media attach.
  const Bad misplaced[] = {
      {R"(<medium type="homogeneous" id="m"/><shape type="sphere"><bsdf type="null"/>
         <emitter type="area"/></shape>)", "null (index-matched) BSDF"},
      {R"(<medium type="homogeneous" id="m"/><emitter type="constant"><ref id="m"/></emitter>)", "at infinity"},
      {R"(<bsdf type="diffuse" id="m"/><shape type="sphere"><ref name="interior" id="m"/></shape>)", "must be a <medium>"},
  };
  for (const Bad& b : misplaced) test::ExpectRefused(Doc("3.0.0", b.medium), b.says);
}

}  // namespace
}  // namespace bdlc
