// Daylight: the Hosek–Wilkie sky and the Preetham sun against published
// photometry, the sun's position against solar geometry, the sun disc's
// sampling (chi-square), and the `sun`, `sky` and `sunsky` emitters'
// parameters and errors.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "renderer/core/error.h"
#include "renderer/core/rng.h"
#include "renderer/lights/delta_lights.h"
#include "renderer/lights/hosek_wilkie_sky.h"
#include "renderer/lights/sun_light.h"
#include "renderer/scene/sun_model.h"
#include "tests/support/chi_square.h"
#include "tests/support/test_scenes.h"

namespace bdlc {
namespace {

constexpr double kPiD = 3.14159265358979323846;
constexpr double kDeg = kPiD / 180;
// Photometric units: the models' RGB is a radiance per nanometre (Mitsuba's
// normalisation by ∫ȳ = 106.857 nm); 683 lm/W turns ∫ L ȳ dλ into lumens.
constexpr double kLumensPerUnitY = 683 * 106.856980;

double Luminance(const Color& c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

// E_v [lux] on a horizontal plane under the sky alone (midpoint rule).
double SkyHorizontalIlluminance(const HosekWilkieSky& sky, double sun_zenith) {
  const int n = 180, m = 360;
  double e = 0;
  for (int i = 0; i < n; ++i) {
    double t = (i + 0.5) * (kPiD / 2) / n;
    for (int j = 0; j < m; ++j) {
      double p = (j + 0.5) * 2 * kPiD / m;
      double cg = std::cos(t) * std::cos(sun_zenith) + std::sin(t) * std::sin(sun_zenith) * std::cos(p);
      double y = std::max(0.0, Luminance(sky.Radiance(t, std::acos(std::clamp(cg, -1.0, 1.0)))));
      e += y * std::cos(t) * std::sin(t);
    }
  }
  // The RGB model's Y is already ∫ L ȳ dλ: only 683 lm/W remains.
  return 683 * e * (kPiD / 2 / n) * (2 * kPiD / m);
}

TEST(HosekWilkieSky, AClearSkyLightsTheGroundAsTheIesClearSkyFormulaSays) {
  // Published clear-sky photometry: diffuse horizontal illuminance
  // 0.8 + 15.5 √sin α klx at solar altitude α (IES Lighting Handbook's
  // clear sky). Turbidity 2 is a clear sky; measured here 1.00–1.16 of
  // the formula for α = 10°..60°. Hazier skies are brighter (more
  // scattering toward the ground): 1.2–1.3 at turbidity 3, ~1.7 at 5.
  double previous_hazier = 0;
  for (double altitude : {10.0, 20.0, 40.0, 60.0}) {
    double formula = 800 + 15500 * std::sqrt(std::sin(altitude * kDeg));
    double zenith = (90 - altitude) * kDeg;
    double clear = SkyHorizontalIlluminance(HosekWilkieSky(2, Color(0.2f), altitude * kDeg), zenith);
    EXPECT_NEAR(clear / formula, 1.0, 0.25) << "altitude " << altitude;
    double hazy = SkyHorizontalIlluminance(HosekWilkieSky(5, Color(0.2f), altitude * kDeg), zenith);
    EXPECT_GT(hazy, 1.3 * clear) << "altitude " << altitude;
    EXPECT_GT(hazy, previous_hazier) << "the sky brightens as the sun rises";
    previous_hazier = hazy;
  }
}

TEST(HosekWilkieSky, IsBlueOverheadBrightestAroundTheSunAndBrighterAtTheHorizon) {
  const double altitude = 40 * kDeg, sun_zenith = kPiD / 2 - altitude;
  HosekWilkieSky clear(2, Color(0.2f), altitude), hazy(8, Color(0.2f), altitude);
  Color zenith = clear.Radiance(0, sun_zenith);
  EXPECT_GT(zenith.b, zenith.g);
  EXPECT_GT(zenith.g, zenith.r);
  // Haze whitens the sky: blue over red falls.
  Color hazy_zenith = hazy.Radiance(0, sun_zenith);
  EXPECT_LT(hazy_zenith.b / hazy_zenith.r, 0.7 * zenith.b / zenith.r);
  // Along the solar vertical: 5° from the sun, the zenith, the horizon
  // opposite the sun (θ = 85°, γ = 85° + sun zenith).
  double near_sun = Luminance(clear.Radiance(sun_zenith - 5 * kDeg, 5 * kDeg));
  double overhead = Luminance(zenith);
  double horizon = Luminance(clear.Radiance(85 * kDeg, 85 * kDeg + sun_zenith));
  EXPECT_GT(near_sun, 2 * overhead);  // measured 3.2×: the model's aureole is mild at turbidity 2
  EXPECT_GT(horizon, overhead);
  // Ground albedo lights the sky from below: a white ground, a brighter sky.
  EXPECT_GT(Luminance(HosekWilkieSky(2, Color(1.f), altitude).Radiance(0, sun_zenith)), 1.1 * overhead);
}

TEST(HosekWilkieSky, IsFiniteAndNearlyNonNegativeOverItsWholeDomain) {
  // Every table entry takes part somewhere on this grid; a mis-carried
  // coefficient would show as a spike, a NaN or a deeply negative sky.
  for (double turbidity = 1; turbidity <= 10; turbidity += 0.5)
    for (float albedo : {0.f, 0.5f, 1.f})
      for (double altitude = 0; altitude <= 90; altitude += 7.5) {
        HosekWilkieSky sky(turbidity, Color(albedo), altitude * kDeg);
        double sun_zenith = (90 - altitude) * kDeg, peak = 0;
        for (double t = 0; t < 90; t += 10)
          for (double p = 0; p < 360; p += 30) {
            double cg = std::cos(t * kDeg) * std::cos(sun_zenith) +
                        std::sin(t * kDeg) * std::sin(sun_zenith) * std::cos(p * kDeg);
            Color c = sky.Radiance(t * kDeg, std::acos(std::clamp(cg, -1.0, 1.0)));
            ASSERT_TRUE(c.IsFinite()) << turbidity << " " << albedo << " " << altitude;
            peak = std::max(peak, double(c.Max()));
            EXPECT_GT(c.Min(), -0.05 * std::max(1.0, peak))
                << "T " << turbidity << " albedo " << albedo << " altitude " << altitude << " at " << t
                << "," << p;
          }
        EXPECT_GT(peak, 0);
        EXPECT_LT(peak, 2000);
      }
}

TEST(SunModel, DirectSunlightIsAboutAHundredKiloluxOverheadAndReddensLow) {
  // Published: the luminous solar constant is 133.8 klx outside the
  // atmosphere (Darula et al. 2005); a clear atmosphere at air mass 1 lets
  // through about three quarters, ~100 klx of direct normal illuminance.
  double solid_angle = 2 * kPiD * (1 - std::cos(kSunHalfAngleDegrees * kDeg));
  auto illuminance = [&](double zenith_deg, double turbidity) {
    return kLumensPerUnitY * Luminance(SunRadiance(zenith_deg * kDeg, turbidity)) * solid_angle;
  };
  EXPECT_NEAR(illuminance(0, 2), 100e3, 15e3);
  EXPECT_LT(illuminance(0, 2), 133.8e3);
  EXPECT_LT(illuminance(0, 5), illuminance(0, 2));
  EXPECT_LT(illuminance(60, 2), illuminance(30, 2));
  Color high = SunRadiance(0, 3), low = SunRadiance(80 * kDeg, 3);
  EXPECT_GT(low.r / low.b, 1.5 * high.r / high.b) << "a low sun is redder";
}

TEST(SunModel, PositionFollowsTheSolarGeometry) {
  // At the north pole the sun's zenith angle is 90° less its declination,
  // at any hour: 23.44° at the June solstice (2010-06-21 11:28 UTC).
  SunCoordinates pole = SunPosition({2010, 6, 21, 11, 28, 0}, {90, 0, 0});
  EXPECT_NEAR(pole.zenith / kDeg, 90 - 23.44, 0.05);
  // At the equator at the March equinox (2010-03-20 17:32 UTC) the sun is
  // overhead where it is local noon: longitude −83° (17:32 UTC less the
  // equation of time, −7.5 min).
  SunCoordinates equator = SunPosition({2010, 3, 20, 17, 32, 0}, {0, -83.0 + 7.5 / 4, 0});
  EXPECT_LT(equator.zenith / kDeg, 0.3);
  // Tokyo, 10 July 2010 (Mitsuba's default place and day): the sun rises
  // in the east (+x, azimuth 90°), is due south (+z, 180°) at local solar
  // noon, about 11:46 JST, and sets in the west.
  SunLocation tokyo;
  EXPECT_NEAR(SunPosition({2010, 7, 10, 11, 46, 0}, tokyo).azimuth / kDeg, 180, 2);
  SunCoordinates morning = SunPosition({2010, 7, 10, 9, 0, 0}, tokyo);
  EXPECT_GT(morning.azimuth / kDeg, 60);
  EXPECT_LT(morning.azimuth / kDeg, 120);
  EXPECT_GT(SunPosition({2010, 7, 10, 17, 0, 0}, tokyo).azimuth / kDeg, 240);
  // The noon altitude is 90° less the latitude plus the declination (22.3°).
  EXPECT_NEAR(90 - SunPosition({2010, 7, 10, 11, 46, 0}, tokyo).zenith / kDeg, 90 - 35.69 + 22.3, 0.5);
  // Mitsuba's frame: zenith from +y, azimuth from −z toward +x.
  Vec3 d = SunCoordinatesToDirection({kPiD / 2, kPiD / 2});
  EXPECT_NEAR(d.x, 1, 1e-6);
  SunCoordinates back = DirectionToSunCoordinates(Normalize(Vec3(0.3f, 0.8f, 0.5f)));
  Vec3 again = SunCoordinatesToDirection(back);
  EXPECT_NEAR(again.x, 0.3f / Length(Vec3(0.3f, 0.8f, 0.5f)), 1e-5);
  EXPECT_NEAR(again.z, 0.5f / Length(Vec3(0.3f, 0.8f, 0.5f)), 1e-5);
}

TEST(SunLight, SamplingMatchesItsDensityAndTheDiscItLights) {
  // A wide disc (10°) for the chi-square's bins; the density integrates to
  // one over the sphere, and every sample lies in the disc Background sees.
  Vec3 toward = Normalize(Vec3(0.2f, 1, 0.4f));
  SunLight sun(toward, 10 * float(kDeg), Color(3, 2, 1));
  sun.Prepare(Vec3(0), 1);
  Sampler s(5, 1, 4, 1);
  int outside = 0;
  test::ChiSquareConfig c;
  c.axis = toward;
  c.scale = 0.25f;
  auto r = test::ChiSquareTest(
      c,
      [&](int, Vec3* w) {
        LightSample ls = sun.SampleLi(Vec3(0), s.Next2D());
        if (sun.Background(ls.wi).r != 3 || std::abs(ls.pdf - sun.PdfBackground(ls.wi)) > 1e-4f * ls.pdf)
          ++outside;
        *w = ls.wi;
        return true;
      },
      [&](const Vec3& w) { return double(sun.PdfBackground(w)); });
  EXPECT_EQ(outside, 0);
  EXPECT_NEAR(r.pdf_integral, 1.0, 3e-3) << r.Describe();
  EXPECT_GT(r.p_value, 1e-4) << r.Describe();
  EXPECT_NEAR(sun.solid_angle(), 2 * kPiD * (1 - std::cos(10 * kDeg)), 1e-6);
}

TEST(SunLight, TheRealSunsDiscIsResolvedInFloat) {
  // θ_s = 0.2679°: 1 − cos θ_s = 1.09e-5 is 180 float ulps of 1. The solid
  // angle is exact to 1e-6, samples all land in the disc, and directions
  // just inside and outside its rim are told apart.
  double half = kSunHalfAngleDegrees * kDeg;
  Vec3 toward(0, 1, 0);
  SunLight sun(toward, float(half), Color(1.f));
  sun.Prepare(Vec3(0), 1);
  double exact = 2 * kPiD * (1 - std::cos(half));
  EXPECT_NEAR(sun.solid_angle() / exact, 1, 1e-5);
  Sampler s(9, 1, 4, 1);
  for (int i = 0; i < 10000; ++i) {
    LightSample ls = sun.SampleLi(Vec3(0), s.Next2D());
    ASSERT_GT(sun.Background(ls.wi).r, 0) << i;
  }
  for (double f : {0.99, 1.01}) {
    Vec3 d(float(std::sin(f * half)), float(std::cos(f * half)), 0);
    EXPECT_EQ(sun.Background(d).r > 0, f < 1) << f;
  }
}

std::unique_ptr<Scene> LoadEmitter(const std::string& emitter) {
  return test::LoadXml(test::SceneXml(emitter, 4, 4, R"(<lookat origin="0,0,0" target="0,0,1" up="0,1,0"/>)", 40));
}

TEST(DaylightEmitters, BecomeASkyMapAndASunDisc) {
  auto sunsky = LoadEmitter(R"(<emitter type="sunsky"><vector name="sun_direction" x="0" y="1" z="1"/>
      <float name="sun_radius_scale" value="4"/><float name="scale" value="2"/></emitter>)");
  ASSERT_EQ(sunsky->infinite_lights().size(), 2u);
  const Light& sky = *sunsky->infinite_lights()[0];
  const Light& disc = *sunsky->infinite_lights()[1];
  Vec3 toward = Normalize(Vec3(0, 1, 1));
  EXPECT_GT(disc.Background(toward).Max(), 1000) << "the sun disc";
  EXPECT_EQ(disc.Background(Vec3(0, 1, 0)).Max(), 0);
  EXPECT_GT(sky.Background(Vec3(0, 1, 0)).b, sky.Background(Vec3(0, 1, 0)).r) << "a blue zenith";
  EXPECT_EQ(sky.Background(Vec3(0, -1, 0)).Max(), 0) << "nothing below the horizon";
  // Its power is the true sun's, whatever sun_radius_scale does to the disc:
  // radiance × solid angle is the same at 1 and 4.
  auto small = LoadEmitter(R"(<emitter type="sun"><vector name="sun_direction" x="0" y="1" z="1"/>
      <float name="scale" value="2"/></emitter>)");
  const Light& small_disc = *small->infinite_lights()[0];
  EXPECT_NEAR(small_disc.Power().g / disc.Power().g, 1, 1e-3);
  EXPECT_NEAR(small_disc.Background(toward).g / disc.Background(toward).g, 16, 0.05);
  // sun_radius_scale 0: a directional light of the disc's irradiance.
  auto directional = LoadEmitter(R"(<emitter type="sun"><vector name="sun_direction" x="0" y="1" z="1"/>
      <float name="sun_radius_scale" value="0"/><float name="scale" value="2"/></emitter>)");
  ASSERT_EQ(directional->lights().size(), 1u);
  EXPECT_TRUE(directional->lights()[0]->AtInfinity());
  EXPECT_FALSE(directional->lights()[0]->IsInfinite());
  EXPECT_NEAR(directional->lights()[0]->Power().g / disc.Power().g, 1, 1e-3);
  // sky_scale and sun_scale split a sunsky; zero drops a part.
  auto sky_only = LoadEmitter(R"(<emitter type="sunsky"><vector name="sun_direction" x="0" y="1" z="1"/>
      <float name="sun_scale" value="0"/></emitter>)");
  EXPECT_EQ(sky_only->infinite_lights().size(), 1u);
}

TEST(DaylightEmitters, TheKitchensSunskyLoadsAtItsHour) {
  // Mitsuba 0.6's names (camelCase) and its default place and day; the
  // kitchen's emitter: 9 AM, turbidity 5, a 4× disc, scale 50, turned 90°.
  auto scene = test::LoadXml(R"(<scene version="0.6.0">
    <sensor type="perspective"><float name="fov" value="40"/>
      <film type="hdrfilm"><integer name="width" value="4"/><integer name="height" value="4"/></film></sensor>
    <emitter type="sunsky"><transform name="toWorld"><rotate y="1" angle="90"/></transform>
      <float name="hour" value="9"/><float name="turbidity" value="5"/>
      <float name="sunRadiusScale" value="4"/><float name="scale" value="50"/></emitter></scene>)");
  ASSERT_EQ(scene->infinite_lights().size(), 2u);
  // 9 AM in Tokyo: the sun is 51.5° up in the east (local +x), which the
  // 90° turn about +y takes to world −z.
  SunCoordinates c = SunPosition({2010, 7, 10, 9, 0, 0}, {});
  Vec3 local = SunCoordinatesToDirection(c);
  Vec3 world(local.z, local.y, -local.x);
  EXPECT_NEAR(90 - c.zenith / kDeg, 51.5, 0.5);
  EXPECT_GT(scene->infinite_lights()[1]->Background(world).Max(), 0);
}

TEST(DaylightEmitters, BadParametersNameTheField) {
  auto expect_error = [](const std::string& emitter, const std::string& words) {
    try {
      LoadEmitter(emitter);
      ADD_FAILURE() << "accepted: " << emitter;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("test.xml:"), std::string::npos) << e.what();
    }
  };
  expect_error(R"(<emitter type="sky"><float name="turbidity" value="11"/></emitter>)", "turbidity must be in [1, 10]");
  expect_error(R"(<emitter type="sky"><float name="stretch" value="3"/></emitter>)", "stretch");
  expect_error(R"(<emitter type="sky"><rgb name="albedo" value="1.5"/></emitter>)", "albedo");
  expect_error(R"(<emitter type="sky"><integer name="resolution" value="1"/></emitter>)", "resolution");
  expect_error(R"(<emitter type="sunsky"><float name="hour" value="23"/></emitter>)", "below the horizon");
  expect_error(R"(<emitter type="sun"><vector name="sun_direction" x="0" y="1" z="0"/>
      <float name="latitude" value="10"/></emitter>)", "both sun_direction and 'latitude'");
  expect_error(R"(<emitter type="sun"><float name="sun_radius_scale" value="-1"/></emitter>)", "sun_radius_scale");
  expect_error(R"(<emitter type="sunsky"><float name="sky_scale" value="-1"/></emitter>)", "sky_scale");
  expect_error(R"(<emitter type="sunsky"><integer name="month" value="13"/></emitter>)", "month");
  expect_error(R"(<emitter type="sunsky"><float name="sunny" value="1"/></emitter>)", "sunny");
}

}  // namespace
}  // namespace bdlc
