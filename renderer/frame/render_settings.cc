#include "renderer/frame/render_settings.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>
#include <map>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include "renderer/core/error.h"
#include "renderer/core/vec.h"

namespace bdlc {
namespace {

template <typename T>
T ParseInt(const std::string& key, const std::string& v, const std::string& where, T lo, T hi) {
  T out{};
  auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
  if (ec != std::errc() || ptr != v.data() + v.size())
    ThrowInputError(where, "setting '{}': '{}' is not an integer", key, v);
  if (out < lo || out > hi)
    ThrowInputError(where, "setting '{}': {} is out of range [{}, {}]", key, v, lo, hi);
  return out;
}

float ParseFloat(const std::string& key, const std::string& v, const std::string& where, float lo,
                 float hi) {
  float out = 0;
  auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
  if (ec != std::errc() || ptr != v.data() + v.size() || !std::isfinite(out))
    ThrowInputError(where, "setting '{}': '{}' is not a number", key, v);
  if (out < lo || out > hi)
    ThrowInputError(where, "setting '{}': {} is out of range [{}, {}]", key, v, lo, hi);
  return out;
}

using Setter = std::function<void(RenderSettings&, const std::string&, const std::string&)>;

const std::map<std::string, Setter>& Setters() {
  static const std::map<std::string, Setter> kSetters = {
      {"method",
       [](RenderSettings& s, const std::string& v, const std::string& w) {
         const auto& all = RenderSettings::Methods();
         if (std::find(all.begin(), all.end(), v) == all.end())
           ThrowInputError(w, "setting 'method': '{}' is not available (available: {})", v,
                           fmt::join(all, ", "));
         s.method = v;
       }},
      {"spp", [](RenderSettings& s, const std::string& v,
                 const std::string& w) { s.spp = ParseInt<int>("spp", v, w, 1, 1 << 24); }},
      {"max_depth",
       [](RenderSettings& s, const std::string& v, const std::string& w) {
         int d = ParseInt<int>("max_depth", v, w, -1, 1 << 20);
         if (d == 0) ThrowInputError(w, "setting 'max_depth': use -1 (unbounded) or >= 1");
         s.max_depth = d;
       }},
      {"rr_depth", [](RenderSettings& s, const std::string& v,
                      const std::string& w) { s.rr_depth = ParseInt<int>("rr_depth", v, w, 1, 1 << 20); }},
      {"seed", [](RenderSettings& s, const std::string& v,
                  const std::string& w) { s.seed = ParseInt<uint64_t>("seed", v, w, 0, UINT64_MAX); }},
      {"threads", [](RenderSettings& s, const std::string& v,
                     const std::string& w) { s.threads = ParseInt<int>("threads", v, w, 0, 4096); }},
      {"tile_size", [](RenderSettings& s, const std::string& v,
                       const std::string& w) { s.tile_size = ParseInt<int>("tile_size", v, w, 1, 4096); }},
      {"width", [](RenderSettings& s, const std::string& v,
                   const std::string& w) { s.width = ParseInt<int>("width", v, w, 1, 65536); }},
      {"height", [](RenderSettings& s, const std::string& v,
                    const std::string& w) { s.height = ParseInt<int>("height", v, w, 1, 65536); }},
      {"vpls", [](RenderSettings& s, const std::string& v, const std::string& w) {
         s.vpls = ParseInt<uint64_t>("vpls", v, w, 1, uint64_t(1) << 31);
       }},
      {"eye_paths", [](RenderSettings& s, const std::string& v, const std::string& w) {
         s.eye_paths = ParseInt<int>("eye_paths", v, w, 1, 1 << 16);
       }},
      {"error", [](RenderSettings& s, const std::string& v, const std::string& w) {
         s.error = ParseFloat("error", v, w, 1e-6f, 1.f);
       }},
      {"max_cut", [](RenderSettings& s, const std::string& v, const std::string& w) {
         s.max_cut = ParseInt<int>("max_cut", v, w, 1, 1 << 24);
       }},
      {"clamp", [](RenderSettings& s, const std::string& v, const std::string& w) {
         if (v == "auto") s.clamp.reset();
         else if (v == "off") s.clamp = INFINITY;
         else s.clamp = ParseFloat("clamp", v, w, 0.f, 1e30f);
       }},
      {"adaptation", [](RenderSettings& s, const std::string& v, const std::string& w) {
         if (v == "auto") s.adaptation.reset();
         else s.adaptation = ParseFloat("adaptation", v, w, 1e-30f, 1e30f);
       }},
      {"cut", [](RenderSettings& s, const std::string& v, const std::string& w) {
         if (v != "vps" && v != "pixel")
           ThrowInputError(w, "setting 'cut': '{}' is not one of vps, pixel", v);
         s.cut = v;
       }},
      {"vpl_importance", [](RenderSettings& s, const std::string& v, const std::string& w) {
         if (v != "auto" && v != "on" && v != "off")
           ThrowInputError(w, "setting 'vpl_importance': '{}' is not one of auto, on, off", v);
         s.vpl_importance = v;
       }},
      {"infinite_leaf", [](RenderSettings& s, const std::string& v, const std::string& w) {
         s.infinite_leaf = v == "off" ? 0.f : ParseFloat("infinite_leaf", v, w, 0.f, 180.f);
       }},
      {"subsurface_exits", [](RenderSettings& s, const std::string& v, const std::string& w) {
         s.subsurface_exits = ParseInt<int>("subsurface_exits", v, w, 1, 1024);
       }},
      {"c_d", [](RenderSettings& s, const std::string& v, const std::string& w) {
         s.c_d = v == "off" ? INFINITY : ParseFloat("c_d", v, w, 1e-6f, 1e30f);
       }},
      {"c_mu", [](RenderSettings& s, const std::string& v, const std::string& w) {
         s.c_mu = v == "off" ? INFINITY : ParseFloat("c_mu", v, w, 1e-6f, 1e30f);
       }},
      {"c_m", [](RenderSettings& s, const std::string& v, const std::string& w) {
         s.c_m = ParseFloat("c_m", v, w, 1e-6f, 1e30f);
       }},
  };
  return kSetters;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> RenderSettings::Pairs() const {
  auto f = [](float v) { return std::isinf(v) ? std::string("off") : fmt::format("{:.9g}", v); };
  std::vector<std::pair<std::string, std::string>> p = {
      {"method", method},       {"threads", std::to_string(threads)},
      {"tile_size", std::to_string(tile_size)}, {"vpls", std::to_string(vpls)},
      {"eye_paths", std::to_string(eye_paths)}, {"error", f(error)},
      {"max_cut", std::to_string(max_cut)},     {"c_d", f(c_d)},
      {"c_mu", f(c_mu)},                        {"c_m", f(c_m)},
      {"cut", cut},                             {"vpl_importance", vpl_importance}};
  if (infinite_leaf > 0) p.emplace_back("infinite_leaf", f(infinite_leaf));
  if (subsurface_exits != kDefaultSubsurfaceExits)
    p.emplace_back("subsurface_exits", std::to_string(subsurface_exits));
  if (spp) p.emplace_back("spp", std::to_string(*spp));
  if (max_depth) p.emplace_back("max_depth", std::to_string(*max_depth));
  if (rr_depth) p.emplace_back("rr_depth", std::to_string(*rr_depth));
  if (seed) p.emplace_back("seed", std::to_string(*seed));
  if (width) p.emplace_back("width", std::to_string(*width));
  if (height) p.emplace_back("height", std::to_string(*height));
  if (clamp) p.emplace_back("clamp", f(*clamp));
  if (adaptation) p.emplace_back("adaptation", f(*adaptation));
  return p;
}

const std::vector<std::string>& RenderSettings::Methods() {
  static const std::vector<std::string> kMethods = {"pt", "bdpt", "vpl", "bdlc", "bdlc-kk"};
  return kMethods;
}

std::vector<std::string> RenderSettings::Keys() {
  std::vector<std::string> keys;
  for (const auto& [k, _] : Setters()) keys.push_back(k);
  return keys;
}

void RenderSettings::Set(const std::string& key, const std::string& value,
                         const std::string& where) {
  auto it = Setters().find(key);
  if (it == Setters().end()) {
    std::string known;
    for (const std::string& k : Keys()) known += (known.empty() ? "" : ", ") + k;
    ThrowInputError(where, "unknown setting '{}' (known: {})", key, known);
  }
  it->second(*this, value, where);
}

void RenderSettings::LoadYaml(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    ThrowInputError(path, "cannot open config file");
  } catch (const YAML::Exception& e) {
    ThrowInputError(path + ":" + std::to_string(e.mark.line + 1), "malformed YAML: {}", e.msg);
  }
  if (root.IsNull()) return;
  if (!root.IsMap()) ThrowInputError(path, "a config file must be a mapping of settings");
  for (const auto& kv : root) {
    std::string where = path + ":" + std::to_string(kv.first.Mark().line + 1);
    std::string key = kv.first.as<std::string>();
    if (!kv.second.IsScalar())
      ThrowInputError(where, "setting '{}' must be a single value", key);
    Set(key, kv.second.as<std::string>(), where);
  }
}

float InfiniteLeafChord2(float degrees) {
  if (!(degrees > 0)) return 0;
  float chord = 2 * std::sin(0.5f * degrees * kPi / 180);
  return chord * chord;
}

}  // namespace bdlc
