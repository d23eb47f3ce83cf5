#include "tests/support/test_scenes.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "renderer/core/error.h"
#include "renderer/image/image_io.h"
#include "renderer/lights/hosek_wilkie_sky.h"
#include "renderer/render/render_image.h"
#include "renderer/scene/sun_model.h"
#include "tests/support/temp_dir.h"

namespace bdlc::test {

std::vector<std::unique_ptr<Scene>> FurnaceScenes() {
  std::vector<std::unique_ptr<Scene>> scenes;
  for (const char* shape :
       {R"(<shape type="obj"><string name="filename" value=")" BDLC_SOURCE_DIR
        R"(/tests/renderer/integrators/open-box.obj"/><boolean name="face_normals" value="true"/>
          <bsdf type="twosided"><bsdf type="diffuse"><rgb name="reflectance" value="1"/></bsdf></bsdf></shape>)",
        R"(<shape type="sphere"><bsdf type="dielectric"/></shape>)",
        // The open box again, half transparent (a mask of opacity 1/2).
        R"(<shape type="obj"><string name="filename" value=")" BDLC_SOURCE_DIR
        R"(/tests/renderer/integrators/open-box.obj"/><boolean name="face_normals" value="true"/>
          <bsdf type="mask"><float name="opacity" value="0.5"/>
            <bsdf type="twosided"><bsdf type="diffuse"><rgb name="reflectance" value="1"/></bsdf></bsdf></bsdf></shape>)"})
    scenes.push_back(LoadXml(SceneXml(
        std::string(R"(<emitter type="constant"><rgb name="radiance" value="1"/></emitter>)") + shape, 8,
        8, R"(<lookat origin="0.3,0.4,4" target="0,0,0" up="0,1,0"/>)", 30)));
  std::ifstream sphere(BDLC_SOURCE_DIR "/scenes/closed-sphere.xml");
  std::string xml((std::istreambuf_iterator<char>(sphere)), std::istreambuf_iterator<char>());
  xml.replace(xml.find("value=\"128\""), 11, "value=\"16\"");  // width
  xml.replace(xml.find("value=\"128\""), 11, "value=\"16\"");  // height
  scenes.push_back(LoadXml(xml));
  return scenes;
}

std::unique_ptr<Scene> MaskedSky() {
  return LoadXml(SceneXml(R"(<emitter type="constant"><rgb name="radiance" value="1"/></emitter>
    <shape type="rectangle"><transform name="to_world"><scale value="1000"/><rotate x="1" angle="-90"/></transform>
      <bsdf type="diffuse"><rgb name="reflectance" value="0.8"/></bsdf></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="1000"/><rotate x="1" angle="-90"/><translate y="1"/></transform>
      <bsdf type="mask"><float name="opacity" value="0.4"/>
        <bsdf type="twosided"><bsdf type="diffuse"><rgb name="reflectance" value="0"/></bsdf></bsdf></bsdf></shape>)",
                          8, 8, R"(<lookat origin="0,0.5,0" target="0.2,0,0.1" up="0,0,1"/>)", 40));
}

std::unique_ptr<Scene> BumpedFurnace() {
  static const std::string file = [] {
    Image height(256, 128);
    for (int y = 0; y < height.height; ++y)
      for (int x = 0; x < height.width; ++x) {
        double u = (x + 0.5) / height.width, v = (y + 0.5) / height.height;
        height.at(x, y) = Color(float(0.5 + 0.5 * std::sin(2 * 3.14159265 * 8 * u) * std::sin(2 * 3.14159265 * 4 * v)));
      }
    std::string path = (TempDir("bumped_furnace") / "height.exr").string();
    WriteExr(path, height);
    return path;
  }();
  return LoadXml(SceneXml(R"(<emitter type="constant"><rgb name="radiance" value="1"/></emitter>
    <shape type="sphere"><bsdf type="bumpmap"><float name="scale" value="0.2"/>
      <texture type="bitmap"><string name="filename" value=")" + file + R"("/><boolean name="raw" value="true"/></texture>
      <bsdf type="diffuse"><rgb name="reflectance" value="1"/></bsdf></bsdf></shape>)",
                          32, 32, R"(<lookat origin="0,0,3.2" target="0,0,0" up="0,1,0"/>)", 45));
}

namespace {
const Vec3 kSunSkyFloorSun = Normalize(Vec3(0.4f, 0.6428f, 0.6532f));
}  // namespace

std::unique_ptr<Scene> SunSkyFloor() {
  return LoadXml(SceneXml(fmt::format(R"(<emitter type="sunsky">
      <vector name="sun_direction" x="{}" y="{}" z="{}"/><float name="turbidity" value="3"/>
      <float name="sun_radius_scale" value="4"/></emitter>
    <shape type="rectangle"><transform name="to_world"><scale value="1000"/><rotate x="1" angle="-90"/></transform>
      <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf></shape>)",
                                      kSunSkyFloorSun.x, kSunSkyFloorSun.y, kSunSkyFloorSun.z),
                          8, 8, R"(<lookat origin="0,0.5,0" target="0.2,0,0.1" up="0,0,1"/>)", 40));
}

Color SunSkyFloorRadiance() {
  constexpr double kPiD = 3.14159265358979323846;
  double sun_zenith = std::acos(double(kSunSkyFloorSun.y));
  HosekWilkieSky sky(3, Color(0.2f), kPiD / 2 - sun_zenith);
  // Mitsuba 0.6 divides the RGB sky by ∫ȳ dλ = 106.856980 and clamps it at 0.
  const int n = 400, m = 800;
  double e[3] = {0, 0, 0};
  for (int i = 0; i < n; ++i) {
    double t = (i + 0.5) * (kPiD / 2) / n;
    for (int j = 0; j < m; ++j) {
      double p = (j + 0.5) * 2 * kPiD / m;
      double cg = std::cos(t) * std::cos(sun_zenith) + std::sin(t) * std::sin(sun_zenith) * std::cos(p);
      Color c = sky.Radiance(t, std::acos(std::clamp(cg, -1.0, 1.0)));
      double w = std::cos(t) * std::sin(t) * (kPiD / 2 / n) * (2 * kPiD / m) / 106.856980;
      for (int k = 0; k < 3; ++k) e[k] += std::max(0.0, double(c[k])) * w;
    }
  }
  double half = kSunHalfAngleDegrees * kPiD / 180;
  double sun = 2 * kPiD * (1 - std::cos(half)) * std::cos(sun_zenith);
  Color l = SunRadiance(sun_zenith, 3);
  return Color(float(0.5 / kPiD * (e[0] + l.r * sun)), float(0.5 / kPiD * (e[1] + l.g * sun)),
               float(0.5 / kPiD * (e[2] + l.b * sun)));
}

std::string SceneXml(const std::string& body, int width, int height, const std::string& to_world,
                     float fov, const std::string& extra_sensor) {
  return fmt::format(R"(<scene version="3.0.0">
  <sensor type="perspective">
    <float name="fov" value="{}"/>
    <transform name="to_world">{}</transform>
    {}
    <film type="hdrfilm">
      <integer name="width" value="{}"/>
      <integer name="height" value="{}"/>
      <rfilter type="box"/>
    </film>
  </sensor>
  {}
</scene>)",
                     fov, to_world, extra_sensor, width, height, body);
}

std::string Scene06(const std::string& media, const std::string& body, const std::string& eye,
                    int res, float fov, const std::string& sensor_extra) {
  return fmt::format(R"(<scene version="0.6.0">{}
  <sensor type="perspective">{}
    <float name="fov" value="{}"/>
    <transform name="toWorld"><lookat origin="{}" target="0,0,0" up="0,1,0"/></transform>
    <film type="hdrfilm"><integer name="width" value="{}"/><integer name="height" value="{}"/></film>
  </sensor>{}
</scene>)",
                     media, sensor_extra, fov, eye, res, res, body);
}

std::string MediumFurnace(const std::string& medium, int res) {
  std::string body = R"(
  <shape type="sphere"><float name="radius" value="1"/><ref name="interior" id="fog"/></shape>
  <shape type="sphere"><float name="radius" value="2"/><boolean name="flipNormals" value="true"/>
    <bsdf type="diffuse"><rgb name="reflectance" value="0"/></bsdf>
    <emitter type="area"><rgb name="radiance" value="0.5"/></emitter></shape>)";
  return Scene06(medium, body, "0,0.3,1.8", res, 45);
}

std::unique_ptr<Scene> LoadXml(const std::string& xml, const SceneLoadOptions& options) {
  auto scene = LoadSceneFromString(xml, "test.xml", ".", options);
  scene->Finalize();
  return scene;
}

void ExpectRefused(const std::string& xml, const std::string& says) {
  try {
    LoadXml(xml);
    ADD_FAILURE() << "accepted: " << xml;
  } catch (const InputError& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("test.xml:"), std::string::npos) << m;
    EXPECT_NE(m.find(says), std::string::npos) << "'" << m << "' should say " << says;
  }
}

Image RenderPt(const Scene& scene, const PathTracerSettings& settings, int threads, int tile_size) {
  // As --method pt chooses: the volumetric tracer where the scene has media.
  std::unique_ptr<Integrator> pt;
  if (scene.has_media()) pt = std::make_unique<VolumePathTracer>(scene, settings);
  else pt = std::make_unique<PathTracer>(scene, settings);
  return RenderImage(*pt, scene.camera().width(), scene.camera().height(), tile_size, threads,
                     nullptr);
}

const Scene& BuiltinScene(int size) {
  static std::mutex mutex;
  static std::map<int, std::unique_ptr<Scene>> scenes;
  std::lock_guard<std::mutex> lock(mutex);
  std::unique_ptr<Scene>& scene = scenes[size];
  if (!scene) {
    scene = MakeBuiltinScene();
    if (size > 0) {
      CameraParams cp = scene->camera().params();
      cp.width = cp.height = size;
      scene->SetCamera(cp);
    }
    scene->Finalize();
  }
  return *scene;
}

std::unique_ptr<Scene> GlossyBox(int res) {
  return LoadXml(SceneXml(R"(
    <shape type="cube"><boolean name="flip_normals" value="true"/>
      <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.6, 0.5"/></bsdf></shape>
    <shape type="sphere"><point name="center" x="0.3" y="-0.5" z="-0.2"/><float name="radius" value="0.4"/>
      <bsdf type="ward"><float name="alpha_u" value="0.05"/><float name="alpha_v" value="0.05"/>
        <rgb name="diffuse_reflectance" value="0.2"/><rgb name="specular_reflectance" value="0.3"/></bsdf></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.25"/>
      <rotate x="1" angle="90"/><translate y="0.98"/></transform>
      <emitter type="area"><rgb name="radiance" value="10"/></emitter></shape>)",
                          res, res, R"(<lookat origin="0,0.3,0.95" target="0,-1,-0.6" up="0,1,0"/>)", 70));
}

std::unique_ptr<Scene> DiffuseBox(int res) {
  return LoadXml(SceneXml(R"(
    <shape type="cube"><boolean name="flip_normals" value="true"/>
      <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.6, 0.5"/></bsdf></shape>
    <shape type="sphere"><point name="center" x="0.3" y="-0.5" z="-0.2"/><float name="radius" value="0.4"/>
      <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.6, 0.3"/></bsdf></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.25"/>
      <rotate x="1" angle="90"/><translate y="0.98"/></transform>
      <emitter type="area"><rgb name="radiance" value="10"/></emitter></shape>)",
                          res, res, R"(<lookat origin="0,0.3,0.95" target="0,-1,-0.6" up="0,1,0"/>)", 70));
}

std::string SharedScenes() {
  std::filesystem::path p = std::filesystem::path(BDLC_SHARED_DIR) / "scenes";
  return std::filesystem::exists(p) ? p.string() : std::string();
}

Stats PixelStats(const Image& image, int channel) {
  double sum = 0, sum2 = 0;
  Stats s;
  s.min = INFINITY;
  s.max = -INFINITY;
  for (const Color& c : image.pixels) {
    double v = channel < 0 ? c.Luminance() : c[channel];
    sum += v;
    sum2 += v * v;
    s.min = std::min(s.min, v);
    s.max = std::max(s.max, v);
  }
  double n = double(image.pixels.size());
  s.mean = sum / n;
  s.stddev = std::sqrt(std::max(0.0, sum2 / n - s.mean * s.mean));
  s.stderr_mean = s.stddev / std::sqrt(n);
  return s;
}

Estimate Combine(const Image& a, const Image& b) {
  double sum = 0, diff2 = 0;
  size_t n = a.pixels.size();
  for (size_t i = 0; i < n; ++i) {
    sum += 0.5 * (a.pixels[i].g + b.pixels[i].g);
    double d = a.pixels[i].g - b.pixels[i].g;
    diff2 += d * d;
  }
  // Var of the mean of the averaged image: Σ σ_i² / (2 n²) = Σ d² / (4 n²).
  return {sum / double(n), std::sqrt(diff2) / (2 * double(n))};
}

Estimate PtEstimate(const Scene& scene, int spp, uint64_t seed) {
  PathTracerSettings pts{.spp = spp, .max_depth = -1, .rr_depth = 5, .seed = seed};
  Image a = RenderPt(scene, pts);
  pts.seed = seed + 1;
  return Combine(a, RenderPt(scene, pts));
}

double Window(const Estimate& ref, const Estimate& got, double slack) {
  return slack + 4 * std::hypot(ref.se, got.se) / ref.mean;
}

}  // namespace bdlc::test
