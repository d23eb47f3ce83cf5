// Every include in renderer/ points down the layers of ARCHITECTURE.md, so
// that a folder can be read, tested and reused with only what is below it.
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>

#include <gtest/gtest.h>

namespace bdlc {
namespace {
namespace fs = std::filesystem;

// From the ground up; a folder may include its own files and those of
// strictly lower layers.
const std::map<std::string, int> kLayer = {
    {"core", 0},      {"sampling", 1},  {"image", 1},       {"textures", 2},
    {"geometry", 2},  {"materials", 3}, {"lights", 3},      {"camera", 3},     {"media", 3},
    {"subsurface", 4}, {"scene", 5},    {"vpl", 6},         {"lightcuts", 7},  {"integrators", 8},
    {"frame", 9},     {"render", 10},
};

TEST(Layering, EveryIncludeInTheRendererPointsDown) {
  fs::path root = fs::path(BDLC_SOURCE_DIR) / "renderer";
  std::regex include(R"(#include "renderer/([a-z_]+)/)");
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    std::string ext = e.path().extension().string();
    if (ext != ".h" && ext != ".cc") continue;
    std::string folder = fs::relative(e.path(), root).begin()->string();
    auto from = kLayer.find(folder);
    ASSERT_NE(from, kLayer.end()) << "renderer/" << folder << " has no layer: add it here and to ARCHITECTURE";
    ++files;
    std::ifstream in(e.path());
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
      std::smatch m;
      if (!std::regex_search(line, m, include)) continue;
      std::string to = m[1].str();
      if (to == folder) continue;
      auto it = kLayer.find(to);
      ASSERT_NE(it, kLayer.end()) << e.path() << ":" << n << " includes an unknown folder " << to;
      EXPECT_LT(it->second, from->second)
          << e.path() << ":" << n << ": " << folder << " includes " << to << ", which is not below it";
    }
  }
  EXPECT_GT(files, 100);
}

}  // namespace
}  // namespace bdlc
