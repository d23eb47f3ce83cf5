#include "coordinator/bench_config.h"

#include <filesystem>
#include <regex>

#include <yaml-cpp/yaml.h>

#include "renderer/core/error.h"
#include "renderer/frame/render_settings.h"

namespace bdlc {
namespace {
namespace fs = std::filesystem;

std::string Where(const std::string& path, const YAML::Node& node) {
  return path + ":" + std::to_string(node.Mark().line + 1);
}

std::string Scalar(const std::string& path, const YAML::Node& node, const std::string& what) {
  if (!node || !node.IsScalar()) ThrowInputError(Where(path, node), "'{}' must be a single value", what);
  return node.as<std::string>();
}

}  // namespace

BenchConfig LoadBenchConfig(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    ThrowInputError(path, "cannot open bench config");
  } catch (const YAML::Exception& e) {
    ThrowInputError(path + ":" + std::to_string(e.mark.line + 1), "malformed YAML: {}", e.msg);
  }
  if (!root.IsMap()) ThrowInputError(path, "a bench config must be a mapping with scenes and runs");
  BenchConfig c;
  c.path = path;
  for (const auto& kv : root) {
    std::string key = kv.first.as<std::string>();
    if (key != "scenes" && key != "runs" && key != "seeds")
      ThrowInputError(Where(path, kv.first), "unknown key '{}' (known: scenes, runs, seeds)", key);
  }
  if (root["seeds"]) {
    std::string s = Scalar(path, root["seeds"], "seeds");
    if (!std::regex_match(s, std::regex("[1-9][0-9]{0,2}")))
      ThrowInputError(Where(path, root["seeds"]), "'seeds' must be a count from 1 to 999, got '{}'", s);
    c.seeds = std::stoi(s);
  }
  YAML::Node scenes = root["scenes"], runs = root["runs"];
  if (!scenes || !scenes.IsSequence() || scenes.size() == 0)
    ThrowInputError(path, "'scenes' must be a non-empty list");
  if (!runs || !runs.IsSequence() || runs.size() == 0) ThrowInputError(path, "'runs' must be a non-empty list");

  for (const YAML::Node& n : scenes) {
    if (!n.IsMap()) ThrowInputError(Where(path, n), "a scene must be a mapping");
    BenchScene s;
    for (const auto& kv : n) {
      std::string key = kv.first.as<std::string>();
      if (key == "name") s.name = Scalar(path, kv.second, key);
      else if (key == "scene") {
        s.scene = Scalar(path, kv.second, key);
        if (!s.scene.empty() && std::filesystem::path(s.scene).is_relative())
          s.scene = (std::filesystem::path(path).parent_path() / s.scene).lexically_normal().string();
        s.missing = !s.scene.empty() && !std::filesystem::exists(s.scene);
      }
      else if (key == "res") s.res = Scalar(path, kv.second, key);
      else if (key == "reference") {
        const YAML::Node& r = kv.second;
        if (!r.IsMap())
          ThrowInputError(Where(path, r), "'reference' must be a mapping: {{method, spp}} or {{images: [a, b]}}");
        if (r["images"]) {
          if (r["method"] || r["spp"])
            ThrowInputError(Where(path, r), "a reference is rendered (method, spp) or given (images), not both");
          if (!r["images"].IsSequence() || r["images"].size() != 2)
            ThrowInputError(Where(path, r["images"]),
                            "'reference.images' must list two independent halves (their noise is measured from "
                            "each other)");
          for (const YAML::Node& i : r["images"]) {
            fs::path image = Scalar(path, i, "reference.images");
            if (image.is_relative()) image = (fs::path(path).parent_path() / image).lexically_normal();
            if (!fs::exists(image)) ThrowInputError(Where(path, i), "reference image {} does not exist", image.string());
            s.reference_images.push_back(image.string());
          }
          s.reference_method = "given";
          continue;
        }
        s.reference_method = Scalar(path, r["method"], "reference.method");
        if (s.reference_method != "pt" && s.reference_method != "bdpt")
          ThrowInputError(Where(path, r), "a reference must be unbiased: pt or bdpt, got '{}'", s.reference_method);
        std::string spp = Scalar(path, r["spp"], "reference.spp");
        if (!std::regex_match(spp, std::regex("[1-9][0-9]{0,7}")))
          ThrowInputError(Where(path, r), "'reference.spp' must be a positive count, got '{}'", spp);
        s.reference_spp = std::stoi(spp);
      } else if (key == "crops") {
        if (!kv.second.IsSequence()) ThrowInputError(Where(path, kv.second), "'crops' must be a list of [x, y, w, h]");
        for (const YAML::Node& c : kv.second) {
          std::vector<int> v;
          if (c.IsSequence() && c.size() == 4)
            for (const YAML::Node& e : c) {
              std::string t = e.IsScalar() ? e.as<std::string>() : "";
              if (std::regex_match(t, std::regex("[0-9]{1,5}"))) v.push_back(std::stoi(t));
            }
          if (v.size() != 4 || v[2] == 0 || v[3] == 0)
            ThrowInputError(Where(path, c), "a crop must be [x, y, w, h] in pixels, w and h positive");
          s.crops.push_back({v[0], v[1], v[2], v[3]});
        }
      } else {
        ThrowInputError(Where(path, kv.first), "unknown scene key '{}' (known: name, scene, res, reference, crops)",
                        key);
      }
    }
    if (!std::regex_match(s.name, std::regex("[A-Za-z0-9_.-]+")))
      ThrowInputError(Where(path, n), "a scene needs a 'name' of letters, digits, '_', '.', '-'");
    if (s.reference_spp == 0 && s.reference_images.empty()) ThrowInputError(Where(path, n), "scene '{}' needs a reference", s.name);
    for (const BenchScene& o : c.scenes)
      if (o.name == s.name) ThrowInputError(Where(path, n), "two scenes are named '{}'", s.name);
    c.scenes.push_back(s);
  }

  for (const YAML::Node& n : runs) {
    if (!n.IsMap()) ThrowInputError(Where(path, n), "a run must be a mapping");
    BenchPoint base;
    std::string list_key;
    YAML::Node list;
    for (const auto& kv : n) {
      std::string key = kv.first.as<std::string>();
      if (key == "method") {
        base.method = Scalar(path, kv.second, key);
        continue;
      }
      if (kv.second.IsSequence()) {
        if (!list_key.empty())
          ThrowInputError(Where(path, kv.first), "one budget axis per run: '{}' and '{}' both list values",
                          list_key, key);
        list_key = key;
        list = kv.second;
        continue;
      }
      base.settings.push_back({key, Scalar(path, kv.second, key)});
    }
    if (base.method.empty()) ThrowInputError(Where(path, n), "a run needs a 'method'");
    std::vector<BenchPoint> points;
    if (list_key.empty()) {
      points.push_back(base);
    } else {
      if (list.size() == 0) ThrowInputError(Where(path, list), "'{}' lists no values", list_key);
      for (const YAML::Node& v : list) {
        BenchPoint p = base;
        p.budget_key = list_key;
        p.budget_value = Scalar(path, v, list_key);
        p.settings.push_back({list_key, p.budget_value});
        points.push_back(p);
      }
    }
    // Every setting is checked now, with its line, not when its run starts.
    for (const BenchPoint& p : points) {
      RenderSettings check;
      check.Set("method", p.method, Where(path, n));
      for (const auto& [k, v] : p.settings) check.Set(k, v, Where(path, n));
      c.points.push_back(p);
    }
  }
  return c;
}

}  // namespace bdlc
