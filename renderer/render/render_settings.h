// Render settings: one struct, defaults in one place.
//
//   key         type     default            meaning
//   method      string   pt                 rendering method (pt)
//   spp         int      scene's, else 64   camera samples per pixel (pt)
//   max_depth   int      scene's, else -1   max path vertices, -1 unbounded (Mitsuba semantics)
//   rr_depth    int      scene's, else 5    depth from which Russian roulette applies
//   seed        uint64   scene's, else 0    frame seed; every random number derives from it
//   threads     int      0                  render threads, 0 = all hardware threads
//   tile_size   int      32                 tile edge in pixels
//   width       int      scene's            image width (overrides the film)
//   height      int      scene's            image height
//
// Sources, later ones winning: the scene file, each -c CONFIG.yaml in order,
// each --set key=value, then dedicated flags (--spp, --seed, ...). Unknown
// keys are rejected with the file and line (or flag) that named them.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace bdlc {

struct RenderSettings {
  std::string method = "pt";
  std::optional<int> spp;
  std::optional<int> max_depth;
  std::optional<int> rr_depth;
  std::optional<uint64_t> seed;
  int threads = 0;
  int tile_size = 32;
  std::optional<int> width, height;

  // Sets `key` from its text form; throws InputError naming `where`.
  void Set(const std::string& key, const std::string& value, const std::string& where);
  // Applies every key of a YAML mapping file.
  void LoadYaml(const std::string& path);
  // The keys Set() accepts.
  static std::vector<std::string> Keys();
};

}  // namespace bdlc
