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

std::string Doc(const std::string& body) {
  return fmt::format(R"(<scene version="3.0.0">
<emitter type="constant"/>
<sensor type="perspective"><film type="hdrfilm"><integer name="width" value="4"/><integer name="height" value="4"/></film></sensor>
{}
</scene>)",
                     body);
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
  for (const Bad& b : bad) {
    try {
      LoadXml(Doc(Sphere(b.bsdf)));
      ADD_FAILURE() << "accepted: " << b.bsdf;
    } catch (const InputError& e) {
      std::string m = e.what();
      EXPECT_NE(m.find("test.xml:"), std::string::npos) << m;
      EXPECT_NE(m.find(b.says), std::string::npos) << "'" << m << "' should say " << b.says;
    }
  }
}

}  // namespace
}  // namespace bdlc
