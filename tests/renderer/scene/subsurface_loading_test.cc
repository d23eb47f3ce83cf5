// Subsurface materials as scenes give them: our <bsdf type="subsurface">
// with its defaults and every parameter, and a clear error naming the line
// for each value that gives no valid profile.
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "renderer/core/error.h"
#include "renderer/subsurface/subsurface_material.h"
#include "tests/support/test_scenes.h"

namespace bdlc {
namespace {

using test::LoadXml;

std::string Doc(const std::string& body, const char* version = "3.0.0") {
  return fmt::format(R"(<scene version="{}">
<emitter type="constant"/>
<sensor type="perspective"><film type="hdrfilm"><integer name="width" value="4"/><integer name="height" value="4"/></film></sensor>
{}
</scene>)",
                     version, body);
}

std::string Sphere(const std::string& bsdf) { return "<shape type=\"sphere\">" + bsdf + "</shape>"; }

const SubsurfaceMaterial& MaterialOf(const Scene& scene) {
  const SubsurfaceMaterial* m = AsSubsurface(scene.shapes().at(0).bsdf.get());
  EXPECT_NE(m, nullptr);
  return *m;
}

TEST(SubsurfaceLoading, ReadsEveryParameterAndItsDefaults) {
  auto plain = LoadXml(Doc(Sphere(R"(<bsdf type="subsurface"><rgb name="radius" value="0.1, 0.2, 0.4"/></bsdf>)")));
  EXPECT_TRUE(plain->has_subsurface());
  const SubsurfaceMaterial& m = MaterialOf(*plain);
  EXPECT_EQ(m.profile().shape(), ProfileShape::kBurley);
  EXPECT_FLOAT_EQ(m.profile().radius().b, 0.4f);
  EXPECT_EQ(m.eta(), 1.f);
  EXPECT_EQ(m.lobes() & kDeltaReflection, 0u) << "no boundary at eta 1";
  BsdfContext ctx{};
  EXPECT_FLOAT_EQ(m.EntryWeight(ctx).r, std::sqrt(0.8f)) << "albedo 0.8 by default";

  auto full = LoadXml(Doc(Sphere(R"(<bsdf type="subsurface"><string name="profile" value="exponential"/>
      <rgb name="albedo" value="0.25"/><rgb name="radius" value="1, 2, 4"/><float name="scale" value="0.5"/>
      <float name="eta" value="1.33"/></bsdf>)")));
  const SubsurfaceMaterial& f = MaterialOf(*full);
  EXPECT_EQ(f.profile().shape(), ProfileShape::kExponential);
  EXPECT_FLOAT_EQ(f.profile().radius().g, 1.f) << "radius times scale";
  EXPECT_FLOAT_EQ(f.eta(), 1.33f);
  EXPECT_NE(f.lobes() & kDeltaReflection, 0u);
  // √A / √c with c the boundary's mean transmittance.
  EXPECT_NEAR(f.EntryWeight(ctx).r, 0.5f / std::sqrt(f.mean_transmittance()), 1e-6f);
  EXPECT_GT(f.mean_transmittance(), 0.8f);
  EXPECT_LT(f.mean_transmittance(), 0.95f);

  auto none = LoadXml(Doc(Sphere(R"(<bsdf type="diffuse"/>)")));
  EXPECT_FALSE(none->has_subsurface());
}

TEST(SubsurfaceLoading, RefusesValuesThatGiveNoProfileNamingTheLine) {
  struct Bad {
    std::string bsdf, says;
  };
  const Bad bad[] = {
      {R"(<bsdf type="subsurface"/>)", "needs a 'radius'"},
      {R"(<bsdf type="subsurface"><rgb name="radius" value="0.1, 0, 0.1"/></bsdf>)", "positive and finite in every channel"},
      {R"(<bsdf type="subsurface"><rgb name="radius" value="-1"/></bsdf>)", "positive and finite in every channel"},
      {R"(<bsdf type="subsurface"><rgb name="radius" value="inf"/></bsdf>)", "is not finite"},
      {R"(<bsdf type="subsurface"><rgb name="radius" value="1"/><float name="scale" value="0"/></bsdf>)", "scale must be positive"},
      {R"(<bsdf type="subsurface"><rgb name="radius" value="1e30"/><float name="scale" value="1e30"/></bsdf>)", "positive and finite"},
      {R"(<bsdf type="subsurface"><rgb name="radius" value="1"/><rgb name="albedo" value="1.2, 0.5, 0.5"/></bsdf>)", "albedo must lie in [0, 1]"},
      {R"(<bsdf type="subsurface"><rgb name="radius" value="1"/><rgb name="albedo" value="-0.1"/></bsdf>)", "'albedo': colour must be finite and non-negative"},
      {R"(<bsdf type="subsurface"><rgb name="radius" value="1"/><float name="eta" value="0"/></bsdf>)", "eta must be positive"},
      {R"(<bsdf type="subsurface"><rgb name="radius" value="1"/><string name="profile" value="dipole"/></bsdf>)", "unknown profile 'dipole'"},
      {R"(<bsdf type="subsurface"><rgb name="radius" value="1"/><float name="sigma" value="1"/></bsdf>)", "sigma"},
      {R"(<bsdf type="twosided"><bsdf type="subsurface"><rgb name="radius" value="1"/></bsdf></bsdf>)", "cannot wrap a subsurface"},
  };
  for (const Bad& b : bad) test::ExpectRefused(Doc(Sphere(b.bsdf)), b.says);
}

TEST(SubsurfaceLoading, MitsubaDipolePresetsBecomeTheProfilesTheyState) {
  // Mitsuba 0.6's dipole on presets (Jensen et al. 2001, ×100 as Mitsuba's
  // code), η the preset's: albedo R_d and Burley's d = ℓ_d / (3.5 + 100
  // (R_d − 0.33)⁴) per channel (dipole_fit.h), values computed apart from
  // the renderer (the Fresnel integral by 2·10⁵ midpoints).
  struct Case {
    const char* material;
    float eta;
    Color albedo, radius;
  };
  const Case cases[] = {
      {"Skimmilk", 1.3f, {0.81502f, 0.81306f, 0.6824f}, {0.020395f, 0.011675f, 0.0069452f}},
      {"Ketchup", 1.3f, {0.16385f, 0.00634f, 0.00183f}, {0.013315f, 0.0012503f, 0.00084577f}},
      {"Marble", 1.5f, {0.83031f, 0.7911f, 0.75277f}, {0.0087136f, 0.0069399f, 0.0059022f}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.material);
    auto scene = LoadXml(Doc(Sphere(fmt::format(R"(<bsdf type="dielectric"/>
        <subsurface type="dipole"><string name="material" value="{}"/><integer name="irrSamples" value="32"/></subsurface>)",
                                                 c.material)),
                             "0.6.0"));
    const SubsurfaceMaterial& m = MaterialOf(*scene);
    EXPECT_EQ(m.profile().shape(), ProfileShape::kBurley);
    EXPECT_NEAR(m.eta(), c.eta, 1e-6f);
    Color w = m.EntryWeight({});
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(m.profile().radius()[k], c.radius[k], 2e-3f * c.radius[k]) << k;
      // √A / √c squared, times c.
      EXPECT_NEAR(w[k] * w[k] * m.mean_transmittance(), c.albedo[k], 2e-3f * c.albedo[k] + 1e-5f) << k;
    }
  }
  // scale multiplies the coefficients: the same albedo, half the radius.
  auto scaled = LoadXml(Doc(Sphere(R"(<subsurface type="dipole"><string name="material" value="Skimmilk"/>
      <float name="scale" value="2"/><float name="intIOR" value="1.3"/></subsurface>)"), "0.6.0"));
  EXPECT_NEAR(MaterialOf(*scaled).profile().radius().r, 0.020395f / 2, 2e-3f * 0.01f);
  // Explicit coefficients (σ_s reduced by 1 − g) and η = intIOR / extIOR.
  auto given = LoadXml(Doc(Sphere(R"(<subsurface type="dipole"><rgb name="sigmaS" value="200"/>
      <rgb name="sigmaA" value="1"/><float name="g" value="0.5"/><float name="intIOR" value="1.5"/>
      <float name="extIOR" value="1.25"/></subsurface>)"), "0.6.0"));
  EXPECT_NEAR(MaterialOf(*given).eta(), 1.2f, 1e-6f);
  EXPECT_TRUE(given->has_subsurface());
}

TEST(SubsurfaceLoading, DipolesThatGiveNoProfileAreRefusedNamingTheLine) {
  struct Bad {
    std::string body, says;
  };
  const Bad bad[] = {
      {R"(<subsurface type="dipole"><rgb name="sigmaS" value="1"/><rgb name="sigmaA" value="0, 1, 1"/></subsurface>)",
       "no absorption"},
      {R"(<subsurface type="dipole"><rgb name="sigmaS" value="0"/><rgb name="sigmaA" value="0"/></subsurface>)",
       "no extinction"},
      {R"(<subsurface type="dipole"><string name="material" value="Mud"/></subsurface>)", "unknown material preset 'Mud'"},
      {R"(<subsurface type="multipole"/>)", "unsupported subsurface model 'multipole'"},
      {R"(<subsurface type="dipole"/><subsurface type="dipole"/>)", "more than one <subsurface>"},
      {R"(<subsurface type="dipole"><float name="scale" value="-1"/></subsurface>)", "scale must be positive"},
      {R"(<subsurface type="dipole"><float name="fancy" value="1"/></subsurface>)", "fancy"},
  };
  for (const Bad& b : bad) test::ExpectRefused(Doc(Sphere(b.body), "0.6.0"), b.says);
}

}  // namespace
}  // namespace bdlc
