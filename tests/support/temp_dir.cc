#include "tests/support/temp_dir.h"

#include <unistd.h>

namespace bdlc::test {

std::filesystem::path TempDir(const std::string& tag) {
  std::filesystem::path d =
      std::filesystem::temp_directory_path() / ("bdlc_" + tag + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace bdlc::test
