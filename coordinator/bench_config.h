// A `bdlc bench` sweep, as declared in YAML: scenes × methods × budgets ×
// seeds, each run an ordinary render.
//
//   scenes:
//     - name: builtin            # names the scene in results and file names
//       scene: ""                # a Mitsuba XML path, relative to this file; "" = the built-in scene
//       res: 64x64
//       reference: {method: pt, spp: 4096}   # rendered as two halves (cached, see bench_command.h)
//       # or given: two independent halves, their noise measured from each other
//       # reference: {images: [half1.exr, half2.exr]}   (relative to this file)
//       crops: [[8, 40, 16, 16]] # report regions x, y, w, h (default: the worst)
//   runs:
//     - method: pt
//       spp: [16, 64, 256]       # one key may list values: the budget axis
//     - method: bdlc
//       vpls: 20000              # any render setting (render_settings.h)
//       eye_paths: [4, 16]
//   seeds: 4                     # K renders per budget, seeds 1 .. K
//
// A scene whose file is missing (public scenes outside the project, say) is
// skipped with a message, not an error. Other errors name the file and line.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace bdlc {

// A region of the image the report shows close up.
struct BenchCrop {
  int x = 0, y = 0, w = 0, h = 0;
};

struct BenchScene {
  std::string name, scene, res;  // scene: resolved against the config's directory
  bool missing = false;          // its file does not exist: skipped
  std::string reference_method = "pt";
  int reference_spp = 0;
  std::vector<std::string> reference_images;  // given halves: nothing rendered
  std::vector<BenchCrop> crops;
};

// One point of the sweep: a method at one budget, rendered K times.
struct BenchPoint {
  std::string method;
  std::vector<std::pair<std::string, std::string>> settings;  // key, value (the budget included)
  std::string budget_key, budget_value;                        // empty key: no budget axis
};

struct BenchConfig {
  std::string path;
  std::vector<BenchScene> scenes;
  std::vector<BenchPoint> points;
  int seeds = 1;
};

BenchConfig LoadBenchConfig(const std::string& path);

}  // namespace bdlc
