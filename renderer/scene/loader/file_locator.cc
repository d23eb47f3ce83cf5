#include "renderer/scene/loader/file_locator.h"

#include <filesystem>

namespace bdlc {

std::string LocateOnDisk(const std::string& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec) ? path : std::string();
}

}  // namespace bdlc
