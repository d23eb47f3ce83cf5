#include "renderer/frame/frame_data.h"

#include <cstring>

#include "renderer/core/byte_io.h"
#include "renderer/frame/light_data_blob.h"
#include "renderer/scene/loader/scene_loader.h"

namespace bdlc {
namespace {

constexpr char kMagic[8] = {'B', 'D', 'L', 'C', 'F', 'R', 'M', 'E'};
constexpr uint32_t kVersion = 1;

}  // namespace

FrameData MakeFrameData(const SceneBundle& bundle, const RenderFrame& frame) {
  FrameData d;
  d.scene = bundle;
  d.settings = frame.settings.Pairs();
  if (frame.vpl) {
    d.light_data = SerializeLightData(frame.vpl->vpls, frame.vpl->tree);
    d.adaptation = frame.vpl->adaptation;
    d.c_clamp = frame.vpl->c_clamp;
    d.adaptation_source = frame.vpl->adaptation_source;
    d.clamp_source = frame.vpl->clamp_source;
  }
  return d;
}

std::string SerializeFrameData(const FrameData& d) {
  ByteWriter w;
  std::string scene = SerializeSceneBundle(d.scene);
  w.out.reserve(scene.size() + d.light_data.size() + 4096);  // one copy of the light data, no regrowth
  w.PutHeader(kMagic, kVersion);
  w.PutString(scene);
  w.Put(uint64_t(d.settings.size()));
  for (const auto& [k, v] : d.settings) {
    w.PutString(k);
    w.PutString(v);
  }
  w.PutString(d.light_data);
  w.Put(d.adaptation);
  w.Put(d.c_clamp);
  w.PutString(d.adaptation_source);
  w.PutString(d.clamp_source);
  return std::move(w.out);
}

namespace {

// Everything but the light data, which `light` views in place.
FrameData Parse(std::string_view bytes, std::string_view* light) {
  ByteReader r(bytes, "frame data");
  r.ExpectHeader(kMagic, kVersion);
  FrameData d;
  d.scene = DeserializeSceneBundle(r.GetString());
  for (uint64_t n = r.Get<uint64_t>(), i = 0; i < n; ++i) {
    std::string k = r.GetString();
    d.settings.emplace_back(k, r.GetString());
  }
  *light = r.GetStringView();
  d.adaptation = r.Get<float>();
  d.c_clamp = r.Get<float>();
  d.adaptation_source = r.GetString();
  d.clamp_source = r.GetString();
  if (!r.done()) ThrowInputError("frame data", "trailing bytes at {}", r.pos());
  return d;
}

std::unique_ptr<RenderFrame> Load(const FrameData& d, std::string_view light_data, const std::string& cache_dir) {
  RenderSettings s;
  for (const auto& [k, v] : d.settings) s.Set(k, v, "frame data");
  std::unique_ptr<Scene> scene =
      d.scene.main.empty() ? MakeBuiltinScene() : LoadBundledScene(d.scene, cache_dir);
  std::optional<VplFrame> vpl;
  if (RenderSettings::UsesVpls(s.method)) {
    if (light_data.empty()) ThrowInputError("frame data", "method {} without VPL data", s.method);
    vpl.emplace();
    DeserializeLightData(light_data, &vpl->vpls, &vpl->tree);
    vpl->adaptation = d.adaptation;
    vpl->c_clamp = d.c_clamp;
    vpl->adaptation_source = d.adaptation_source;
    vpl->clamp_source = d.clamp_source;
  }
  return PrepareFrame(std::move(scene), s, std::move(vpl));
}

}  // namespace

FrameData DeserializeFrameData(std::string_view bytes) {
  std::string_view light;
  FrameData d = Parse(bytes, &light);
  d.light_data = std::string(light);
  return d;
}

std::unique_ptr<RenderFrame> LoadFrame(const FrameData& d, const std::string& cache_dir) {
  return Load(d, d.light_data, cache_dir);
}

std::unique_ptr<RenderFrame> LoadFrame(std::string_view bytes, const std::string& cache_dir) {
  std::string_view light;
  FrameData d = Parse(bytes, &light);
  return Load(d, light, cache_dir);
}

}  // namespace bdlc
