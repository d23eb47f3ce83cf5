#include "tests/support/test_scenes.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>

#include <fmt/format.h>

#include "renderer/render/render_image.h"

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

std::unique_ptr<Scene> LoadXml(const std::string& xml, const SceneLoadOptions& options) {
  auto scene = LoadSceneFromString(xml, "test.xml", ".", options);
  scene->Finalize();
  return scene;
}

Image RenderPt(const Scene& scene, const PathTracerSettings& settings, int threads, int tile_size) {
  PathTracer pt(scene, settings);
  return RenderImage(pt, scene.camera().width(), scene.camera().height(), tile_size, threads,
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

}  // namespace bdlc::test
