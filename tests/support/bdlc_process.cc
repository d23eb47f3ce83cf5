#include "tests/support/bdlc_process.h"

#include <sys/wait.h>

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

}  // namespace bdlc::test
