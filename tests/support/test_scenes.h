// Small scenes written inline in Mitsuba XML, and render helpers, for tests.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "renderer/image/image.h"
#include "renderer/integrators/path_tracer.h"
#include "renderer/integrators/volume_path_tracer.h"
#include "renderer/scene/loader/scene_loader.h"

namespace bdlc::test {

// A version-3 scene document around `body`, with a perspective sensor.
std::string SceneXml(const std::string& body, int width, int height, const std::string& to_world,
                     float fov = 40, const std::string& extra_sensor = "");

// A Mitsuba 0.6 document: `media` first, a sensor at `eye` looking at the
// origin (carrying `sensor_extra`, e.g. a medium), then `body`.
std::string Scene06(const std::string& media, const std::string& body, const std::string& eye,
                    int res, float fov, const std::string& sensor_extra = "");

// A medium `fog` (given by `medium`, of albedo 1) in a null-bounded unit
// sphere inside an inward emissive sphere of radius 2, radiance 0.5 and a
// black BSDF, seen from inside at res × res: every pixel is 0.5 (MEDIA.md
// §5.2), whatever the phase function and the density.
std::string MediumFurnace(const std::string& medium, int res = 12);

// Loads and finalises an inline scene.
std::unique_ptr<Scene> LoadXml(const std::string& xml, const SceneLoadOptions& options = {});
// Loading `xml` fails with an InputError that names test.xml's line and
// says `says` (a test failure otherwise).
void ExpectRefused(const std::string& xml, const std::string& says);

// Renders with the path tracer (the volumetric one for a scene with
// media, as --method pt does); `threads` 0 = all.
Image RenderPt(const Scene& scene, const PathTracerSettings& settings, int threads = 0,
               int tile_size = 16);

// The built-in scene, finalised once per process and size: `size` > 0 sets
// its camera to size × size pixels (0: as built).
const Scene& BuiltinScene(int size = 0);

// A closed Cornell-like cube (diffuse walls 0.7, 0.6, 0.5), a sphere, a
// small diffuse area light under the ceiling, res × res pixels. The sphere
// is Ward gloss (α 0.05, ρ_d 0.2, ρ_s 0.3) in GlossyBox, diffuse in
// DiffuseBox. The camera looks down and away from the light: no pixel's
// energy is the light's own.
std::unique_ptr<Scene> GlossyBox(int res);
std::unique_ptr<Scene> DiffuseBox(int res);

// The oracles every method must render as 1: under a uniform sky of
// radiance 1, a unit-albedo open box seen from its open side (8²), a
// glass sphere (8²) and the open box behind a mask of opacity 1/2; inside the closed diffuse sphere of albedo 1/2 with a
// point light at its centre (scenes/closed-sphere.xml, 16²), radiance 1
// everywhere.
std::vector<std::unique_ptr<Scene>> FurnaceScenes();

// Under a uniform sky of radiance 1, a black sheet of opacity 0.4 a unit
// above a white floor of albedo 0.8, both 2000 wide; the camera between
// them looks down (8²). Every pixel is 0.8 · (1 − 0.4) = 0.48: the floor's
// light comes through the mask, and what it sends back up is absorbed or
// leaves. An oracle for every ray type's agreement about a mask.
std::unique_ptr<Scene> MaskedSky();
inline constexpr double kMaskedSkyRadiance = 0.48;

// A white diffuse sphere under a bump map (a height field of 8 × 4 bumps in
// (u, v), tilting the shading normal up to ~40°) in a constant sky of 1,
// seen whole (32²). Energy conservation holds every pixel at or below 1;
// a shading frame that went black at grazing angles would show as dark
// pixels toward the silhouette.
std::unique_ptr<Scene> BumpedFurnace();

// A diffuse floor of albedo 0.5 under Mitsuba's sunsky (turbidity 3, the
// sun 40° up, its disc widened 4×), seen from above (8²). Every pixel is
// 0.5 / π · E, E the sun and sky's irradiance on a horizontal plane,
// computed by SunSkyFloorRadiance from the models themselves (the sky by
// quadrature, the sun as L Ω cos θ), not from the lights the loader makes.
std::unique_ptr<Scene> SunSkyFloor();
Color SunSkyFloorRadiance();

// Directory of the public scenes, or "" when ../shared/scenes is missing.
std::string SharedScenes();

struct Stats {
  double mean = 0, stddev = 0, stderr_mean = 0, min = 0, max = 0;
};
// Statistics of one channel (0..2) or the luminance (-1) over all pixels.
Stats PixelStats(const Image& image, int channel = -1);

// Two independent renders: their mean image's green mean and its standard
// error, from the pixels' differences (E (a − b)² = 2σ² per pixel), so
// that image structure does not count as noise.
struct Estimate {
  double mean = 0, se = 0;
};
Estimate Combine(const Image& a, const Image& b);
// The path tracer's estimate at `spp` from seeds `seed` and `seed + 1`.
Estimate PtEstimate(const Scene& scene, int spp, uint64_t seed);
// |got / ref − 1| allowed: `slack` plus 4 standard errors of both.
double Window(const Estimate& ref, const Estimate& got, double slack);

}  // namespace bdlc::test
