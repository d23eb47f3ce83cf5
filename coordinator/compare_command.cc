#include "coordinator/compare_command.h"

#include <cstdio>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "renderer/core/error.h"
#include "renderer/image/image_io.h"
#include "renderer/image/metrics.h"

namespace bdlc {

int RunCompare(const std::string& image_path, const std::string& reference_path, bool json) {
  Image image = ReadImage(image_path);
  Image reference = ReadImage(reference_path);
  if (image.width != reference.width || image.height != reference.height) {
    ThrowInputError(image_path, "is {}x{} but the reference {} is {}x{}; cannot compare",
                    image.width, image.height, reference_path, reference.width, reference.height);
  }
  ImageMetrics m = CompareImages(image, reference);
  if (json) {
    nlohmann::json j = {{"image", image_path},
                        {"reference", reference_path},
                        {"width", image.width},
                        {"height", image.height},
                        {"relmse", m.rel_mse},
                        {"relmse_epsilon", 0.01},
                        {"rmse", m.rmse},
                        {"mean_luminance", m.mean_luminance},
                        {"reference_mean_luminance", m.reference_mean_luminance},
                        {"energy_ratio", m.energy_ratio},
                        {"max_abs_error", m.max_abs_error},
                        {"nonfinite_pixels", m.nonfinite_pixels},
                        {"reference_nonfinite_pixels", m.reference_nonfinite_pixels}};
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    fmt::print("relMSE (eps 0.01)    {:.6g}\n", m.rel_mse);
    fmt::print("RMSE                 {:.6g}\n", m.rmse);
    fmt::print("mean luminance       {:.6g} (reference {:.6g})\n", m.mean_luminance,
               m.reference_mean_luminance);
    fmt::print("energy ratio         {:.6f}\n", m.energy_ratio);
    fmt::print("max abs error        {:.6g}\n", m.max_abs_error);
    fmt::print("non-finite pixels    {} (reference {})\n", m.nonfinite_pixels,
               m.reference_nonfinite_pixels);
  }
  return 0;
}

}  // namespace bdlc
