#include "tests/support/test_scenes.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>

#include <fmt/format.h>

#include "renderer/render/render_image.h"

namespace bdlc::test {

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
