// What the coordinator builds once per frame and every worker loads: the
// scene bundle (none for the built-in scene), the resolved settings and,
// for VPL methods, the VPLs with their light tree, L_a and C_clamp — so
// that no worker repeats the VPL pass or the tree build, and every worker
// renders the same pixels.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "renderer/frame/render_frame.h"
#include "renderer/frame/scene_bundle.h"

namespace bdlc {

struct FrameData {
  SceneBundle scene;  // main empty: the built-in scene
  std::vector<std::pair<std::string, std::string>> settings;  // RenderSettings::Pairs()
  std::string light_data;  // SerializeLightData of the VPLs and tree; empty without VPLs
  float adaptation = 0, c_clamp = 0;
  std::string adaptation_source, clamp_source;
};

// The shared data of a prepared frame whose scene came from `bundle`.
FrameData MakeFrameData(const SceneBundle& bundle, const RenderFrame& frame);

// Versioned; Deserialize throws InputError on anything malformed.
std::string SerializeFrameData(const FrameData& data);
FrameData DeserializeFrameData(std::string_view bytes);

// A worker's frame: the scene rebuilt from the bundle (files cached in
// `cache_dir`), the VPL data loaded, nothing recomputed.
std::unique_ptr<RenderFrame> LoadFrame(const FrameData& data, const std::string& cache_dir);
// The same from the serialized bytes, without copying the light data.
std::unique_ptr<RenderFrame> LoadFrame(std::string_view frame_data, const std::string& cache_dir);

}  // namespace bdlc
