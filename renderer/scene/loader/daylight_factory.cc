#include "renderer/scene/loader/daylight_factory.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "renderer/image/image.h"
#include "renderer/lights/delta_lights.h"
#include "renderer/lights/environment_light.h"
#include "renderer/lights/hosek_wilkie_sky.h"
#include "renderer/lights/sun_light.h"
#include "renderer/scene/sun_model.h"

namespace bdlc {

namespace {

constexpr double kPiD = 3.14159265358979323846;
// Mitsuba 0.6 divides the RGB sky model by ∫ȳ dλ (its Spectrum::CIE_Y sum),
// putting the sky in the same per-nanometre units as its sun.
constexpr double kCieYIntegral = 106.856980;

float GetScale(const SceneObject& e, const std::string& name, float def) {
  float s = e.GetFloat(name, def);
  if (!(s >= 0) || !std::isfinite(s)) e.Fail(*e.Find(name), name + " must be finite and >= 0");
  return s;
}

float GetInRange(const SceneObject& e, const std::string& name, float def, float lo, float hi) {
  float v = e.GetFloat(name, def);
  if (!(v >= lo && v <= hi))
    e.Fail(*e.Find(name), fmt::format("{} must be in [{}, {}]", name, lo, hi));
  return v;
}

// The sun's position in the emitter's frame: from sun_direction (world
// space), or else from the date, time and place.
SunCoordinates SunFromProperties(const SceneObject& e, const Transform& to_world) {
  static const char* const kWhenWhere[] = {"year",   "month",  "day",      "hour",     "minute",
                                           "second", "latitude", "longitude", "timezone"};
  if (const Property* dir = e.Find("sun_direction")) {
    for (const char* n : kWhenWhere)
      if (const Property* p = e.Find(n))
        e.Fail(*p, std::string("both sun_direction and '") + n +
                       "' are given: the sun's position comes from one or the other");
    Vec3 d = to_world.Inverse().Vector(e.GetVector("sun_direction", Vec3(0, 1, 0)));
    if (!IsFinite(d) || !(Length(d) > 0)) e.Fail(*dir, "sun_direction must be a non-zero vector");
    return DirectionToSunCoordinates(Normalize(d));
  }
  SunDateTime when;
  SunLocation where;
  when.year = int(std::clamp<int64_t>(e.GetInt("year", when.year), -4000, 10000));
  when.month = int(e.GetInt("month", when.month));
  when.day = int(e.GetInt("day", when.day));
  if (when.month < 1 || when.month > 12) e.Fail(*e.Find("month"), "month must be in 1..12");
  if (when.day < 1 || when.day > 31) e.Fail(*e.Find("day"), "day must be in 1..31");
  when.hour = GetInRange(e, "hour", float(when.hour), 0, 24);
  when.minute = GetInRange(e, "minute", float(when.minute), 0, 60);
  when.second = GetInRange(e, "second", float(when.second), 0, 60);
  where.latitude = GetInRange(e, "latitude", float(where.latitude), -90, 90);
  where.longitude = GetInRange(e, "longitude", float(where.longitude), -360, 360);
  where.timezone = GetInRange(e, "timezone", float(where.timezone), -14, 14);
  return SunPosition(when, where);
}

// The sky's radiance toward (θ, φ) of the emitter's frame, as Mitsuba 0.6's
// SkyEmitter::getSkyRadiance: `stretch` pulls the sky below the horizon;
// `extend` repeats its horizon there, fading to black at the nadir.
Color SkyRadiance(const HosekWilkieSky& model, const SunCoordinates& sun, float stretch,
                  bool extend, double theta, double phi) {
  double t = theta / stretch;
  if (std::cos(t) <= 0) {
    if (!extend) return Color(0.f);
    t = 0.5 * kPiD - 1e-4;
  }
  double cos_gamma = std::cos(t) * std::cos(sun.zenith) +
                     std::sin(t) * std::sin(sun.zenith) * std::cos(phi - sun.azimuth);
  double gamma = std::acos(std::clamp(cos_gamma, -1.0, 1.0));
  Color c = model.Radiance(t, gamma) * float(1 / kCieYIntegral);
  c = Color(std::max(c.r, 0.f), std::max(c.g, 0.f), std::max(c.b, 0.f));
  if (extend) {
    double x = std::clamp(2 - 2 * theta / kPiD, 0.0, 1.0);
    c = c * float(x * x * (3 - 2 * x));
  }
  return c;
}

// The sky rasterised at texel centres into a resolution × resolution/2
// latitude-longitude map (Mitsuba's: the map is what it renders with).
std::unique_ptr<Light> BuildSky(const SceneObject& e, const Transform& to_world,
                                const SunCoordinates& sun, float turbidity, float stretch,
                                float scale) {
  Color albedo = e.GetColor("albedo", Color(0.2f));
  if (!albedo.IsFinite() || albedo.r < 0 || albedo.g < 0 || albedo.b < 0 || albedo.r > 1 ||
      albedo.g > 1 || albedo.b > 1)
    e.Fail(*e.Find("albedo"), "albedo must be in [0, 1]");
  bool extend = e.GetBool("extend", false);
  int64_t resolution = e.GetInt("resolution", 512);
  if (resolution < 4 || resolution > 8192)
    e.Fail(*e.Find("resolution"), "resolution must be in 4..8192 texels around the horizon");
  HosekWilkieSky model(turbidity, albedo, 0.5 * kPiD - sun.zenith);
  Image image(int(resolution), int(resolution / 2));
  for (int y = 0; y < image.height; ++y) {
    double theta = (y + 0.5) * kPiD / image.height;
    for (int x = 0; x < image.width; ++x) {
      double phi = (x + 0.5) * 2 * kPiD / image.width;
      image.at(x, y) = SkyRadiance(model, sun, stretch, extend, theta, phi) * scale;
    }
  }
  return std::make_unique<EnvironmentMapLight>(std::move(image), to_world, 1.f);
}

// The sun: its radiance from the unstretched position, its disc where
// `stretch` puts it. sun_radius_scale widens the disc keeping its power.
std::unique_ptr<Light> BuildSun(const SceneObject& e, const Transform& to_world, SunCoordinates sun,
                                float turbidity, float stretch, float scale) {
  float radius_scale = e.GetFloat("sun_radius_scale", 1.f);
  double half_angle = kSunHalfAngleDegrees * kPiD / 180;
  if (!(radius_scale >= 0) || !(radius_scale * half_angle < 0.5 * kPiD))
    e.Fail(*e.Find("sun_radius_scale"), "sun_radius_scale must be >= 0 and keep the disc within 90 degrees");
  Color radiance = SunRadiance(sun.zenith, turbidity) * scale;
  double s = std::sin(0.5 * half_angle);
  double solid_angle = 4 * kPiD * s * s;  // 2π (1 − cos θ_s)
  sun.zenith *= stretch;
  Vec3 toward = Normalize(to_world.Vector(SunCoordinatesToDirection(sun)));
  if (radius_scale == 0)
    return std::make_unique<DirectionalLight>(-toward, radiance * float(solid_angle));
  double scaled_s = std::sin(0.5 * half_angle * radius_scale);
  double scaled_solid_angle = 4 * kPiD * scaled_s * scaled_s;
  return std::make_unique<SunLight>(toward, float(half_angle * radius_scale),
                                    radiance * float(solid_angle / scaled_solid_angle));
}

}  // namespace

std::vector<std::unique_ptr<Light>> BuildDaylight(const SceneObject& e) {
  Transform to_world = e.GetTransform("to_world");
  if (to_world.IsSingular()) e.Fail("to_world is singular");
  SunCoordinates sun = SunFromProperties(e, to_world);
  if (!(sun.zenith <= 0.5 * kPiD))
    e.Fail(fmt::format("the sun is below the horizon at this date, time and place (elevation "
                       "{:.2f} degrees): the sky model covers daylight only",
                       90 - sun.zenith * 180 / kPiD));
  float turbidity = GetInRange(e, "turbidity", 3.f, 1, 10);
  float stretch = GetInRange(e, "stretch", 1.f, 1, 2);
  std::vector<std::unique_ptr<Light>> lights;
  if (e.type == "sky") {
    float scale = GetScale(e, "scale", 1.f);
    if (scale > 0) lights.push_back(BuildSky(e, to_world, sun, turbidity, stretch, scale));
  } else if (e.type == "sun") {
    float scale = GetScale(e, "scale", 1.f);
    // Mitsuba rasterises the sun into a map of this width; the disc is exact.
    if (const Property* p = e.Find("resolution")) p->used = true;
    if (scale > 0) lights.push_back(BuildSun(e, to_world, sun, turbidity, stretch, scale));
  } else {  // sunsky
    float scale = GetScale(e, "scale", 1.f);
    float sky_scale = GetScale(e, "sky_scale", scale);
    float sun_scale = GetScale(e, "sun_scale", scale);
    if (sky_scale > 0) lights.push_back(BuildSky(e, to_world, sun, turbidity, stretch, sky_scale));
    if (sun_scale > 0) lights.push_back(BuildSun(e, to_world, sun, turbidity, stretch, sun_scale));
  }
  return lights;
}

}  // namespace bdlc
