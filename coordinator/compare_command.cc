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

namespace {

// The pixels `keep` of an image, as one row.
Image Select(const Image& image, const std::vector<size_t>& keep) {
  Image out;
  out.width = int(keep.size());
  out.height = 1;
  out.pixels.reserve(keep.size());
  for (size_t i : keep) out.pixels.push_back(image.pixels[i]);
  return out;
}

}  // namespace

int RunCompare(const std::vector<std::string>& image_paths, const std::string& reference_path,
               bool json, const std::string& mean_out, const std::string& mask_path) {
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
  size_t region = image.pixels.size();
  if (!mask_path.empty()) {
    Image mask = ReadImage(mask_path);
    if (mask.width != reference.width || mask.height != reference.height)
      ThrowInputError(mask_path, "is {}x{} but the reference {} is {}x{}; cannot mask it", mask.width, mask.height,
                      reference_path, reference.width, reference.height);
    std::vector<size_t> keep;
    for (size_t i = 0; i < mask.pixels.size(); ++i)
      if (mask.pixels[i].Luminance() >= 0.5f) keep.push_back(i);
    if (keep.empty()) ThrowInputError(mask_path, "has no pixel of luminance 0.5 or more: an empty region");
    region = keep.size();
    image = Select(image, keep);
    reference = Select(reference, keep);
    for (Image& run : runs) run = Select(run, keep);
    if (split) split = SplitBiasNoise(runs, reference);
  }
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
    if (!mask_path.empty()) j["mask"] = {{"path", mask_path}, {"pixels", region}};
    if (split)
      j["bias_noise"] = {{"runs", split->runs},
                         {"mean_relmse", split->mean_rel_mse},
                         {"relmse_of_mean", split->rel_mse_of_mean},
                         {"bias2", split->bias2},
                         {"noise", split->noise}};
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    if (!mask_path.empty()) fmt::print("region               {} pixels of {}\n", region, mask_path);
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
