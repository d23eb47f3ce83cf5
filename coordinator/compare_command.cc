#include "coordinator/compare_command.h"

#include <cstdio>
#include <optional>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "renderer/core/error.h"
#include "renderer/image/image_io.h"
#include "renderer/image/metrics.h"

namespace bdlc {

int RunCompare(const std::vector<std::string>& image_paths, const std::string& reference_path,
               bool json, const std::string& mean_out) {
  Image reference = ReadImage(reference_path);
  std::vector<Image> runs;
  for (const std::string& path : image_paths) {
    runs.push_back(ReadImage(path));
    const Image& image = runs.back();
    if (image.width != reference.width || image.height != reference.height) {
      ThrowInputError(path, "is {}x{} but the reference {} is {}x{}; cannot compare", image.width,
                      image.height, reference_path, reference.width, reference.height);
    }
  }
  // Several runs: the metrics are their mean image's.
  Image image = runs[0];
  std::optional<BiasNoise> split;
  if (runs.size() > 1) {
    for (size_t i = 0; i < image.pixels.size(); ++i) {
      Color sum(0.f);
      for (const Image& run : runs) sum += run.pixels[i];
      image.pixels[i] = sum * (1.f / float(runs.size()));
    }
    split = SplitBiasNoise(runs, reference);
  }
  if (!mean_out.empty()) WriteExr(mean_out, image);
  std::string image_path = runs.size() > 1 ? fmt::format("mean of {} images", runs.size()) : image_paths[0];
  ImageMetrics m = CompareImages(image, reference);
  if (json) {
    nlohmann::json j = {{"image", image_path},
                        {"reference", reference_path},
                        {"width", image.width},
                        {"height", image.height},
                        {"relmse", m.rel_mse},
                        {"relmse_epsilon", 0.01},
                        {"relmse_trimmed", m.rel_mse_trimmed},
                        {"rmse", m.rmse},
                        {"mean_luminance", m.mean_luminance},
                        {"reference_mean_luminance", m.reference_mean_luminance},
                        {"energy_ratio", m.energy_ratio},
                        {"max_abs_error", m.max_abs_error},
                        {"nonfinite_pixels", m.nonfinite_pixels},
                        {"reference_nonfinite_pixels", m.reference_nonfinite_pixels}};
    if (split)
      j["bias_noise"] = {{"runs", split->runs},
                         {"mean_relmse", split->mean_rel_mse},
                         {"relmse_of_mean", split->rel_mse_of_mean},
                         {"bias2", split->bias2},
                         {"noise", split->noise}};
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    fmt::print("relMSE (eps 0.01)    {:.6g}\n", m.rel_mse);
    fmt::print("relMSE, 0.1 % trimmed {:.6g} (without the {} pixels of largest error)\n", m.rel_mse_trimmed,
               (image.pixels.size() - m.nonfinite_pixels) / 1000);
    fmt::print("RMSE                 {:.6g}\n", m.rmse);
    fmt::print("mean luminance       {:.6g} (reference {:.6g})\n", m.mean_luminance,
               m.reference_mean_luminance);
    fmt::print("energy ratio         {:.6f}\n", m.energy_ratio);
    fmt::print("max abs error        {:.6g}\n", m.max_abs_error);
    fmt::print("non-finite pixels    {} (reference {})\n", m.nonfinite_pixels,
               m.reference_nonfinite_pixels);
    if (split) {
      fmt::print("runs                 {} (the metrics above are of their mean)\n", split->runs);
      fmt::print("relMSE of one run    {:.6g} = bias² {:.6g} + noise {:.6g}\n", split->mean_rel_mse,
                 split->bias2, split->noise);
    }
  }
  return 0;
}

}  // namespace bdlc
