#include "tests/support/bdlc_process.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>

namespace bdlc::test {

CommandResult Bdlc(const std::string& args) {
  std::string cmd = std::string(BDLC_BINARY) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return {-1, "popen failed: " + cmd};
  std::string out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

std::filesystem::path TempDir(const std::string& tag) {
  std::filesystem::path d =
      std::filesystem::temp_directory_path() / ("bdlc_" + tag + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace bdlc::test
