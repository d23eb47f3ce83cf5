// Faults injected into a real `bdlc render --workers 2`: a worker killed
// mid-tile, a worker stopped past its lease and woken again. The frame
// completes with the in-process image, bit for bit, and the stats say a
// lease was re-issued.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "renderer/image/image_io.h"
#include "tests/support/bdlc_process.h"

extern char** environ;

namespace bdlc {
namespace {
namespace fs = std::filesystem;
using namespace std::chrono_literals;

// The children of `parent` whose command name is `name` (from /proc).
std::vector<pid_t> Children(pid_t parent, const std::string& name) {
  std::vector<pid_t> out;
  for (const auto& e : fs::directory_iterator("/proc")) {
    std::string pid = e.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(e.path() / "stat");
    std::string line;
    if (!std::getline(in, line)) continue;
    // pid (comm) state ppid ...: comm may hold spaces, so split at the last ')'.
    size_t open = line.find('('), close = line.rfind(')');
    if (open == std::string::npos || close == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 2));
    char state;
    pid_t ppid;
    rest >> state >> ppid;
    if (ppid == parent && line.substr(open + 1, close - open - 1) == name.substr(0, 15))
      out.push_back(pid_t(std::stol(pid)));
  }
  return out;
}

constexpr const char* kArgs = "--method pt --spp 1024 --res 64x64 --set tile_size=16 --seed 4";

enum class Fault { kKill, kStopThenContinue };

class WorkerFaults : public ::testing::TestWithParam<Fault> {};

TEST_P(WorkerFaults, TheFrameCompletesWithTheSameImage) {
  fs::path d = test::TempDir(GetParam() == Fault::kKill ? "fault_kill" : "fault_stop");
  std::string out = (d / "out.exr").string(), stats = (d / "stats.json").string();
  std::string cmd = std::string(BDLC_BINARY) + " render " + kArgs +
                    " --workers 2 --threads 1 --lease-seconds 2 --log-level error -o " + out +
                    " --stats " + stats;
  std::vector<std::string> args = {"/bin/sh", "-c", "exec " + cmd};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t bdlc;
  ASSERT_EQ(posix_spawn(&bdlc, "/bin/sh", nullptr, nullptr, argv.data(), environ), 0);
  std::vector<pid_t> workers;
  for (int i = 0; i < 200 && workers.size() < 2; ++i) {
    std::this_thread::sleep_for(25ms);
    workers = Children(bdlc, "bdlc-worker");
  }
  ASSERT_EQ(workers.size(), 2u) << "bdlc did not start its workers";
  std::this_thread::sleep_for(800ms);  // both are inside a tile (each takes ~0.3 s)
  if (GetParam() == Fault::kKill) {
    kill(workers[0], SIGKILL);
  } else {
    kill(workers[0], SIGSTOP);
    // Its lease expires (2 s without renewal) and, once no fresh tile is
    // left, goes to the other worker, which then finishes the frame and
    // exits. Only then does the stopped one wake, with a result that must
    // not count twice.
    for (int i = 0; i < 2400 && !Children(bdlc, "bdlc-worker").empty() &&
                    Children(bdlc, "bdlc-worker").size() > 1;
         ++i)
      std::this_thread::sleep_for(25ms);
    kill(workers[0], SIGCONT);
  }
  int status = 0;
  ASSERT_EQ(waitpid(bdlc, &status, 0), bdlc);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  std::ifstream in(stats);
  nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_GE(j["tiles"]["requeued"].get<int>(), 1) << j.dump();
  EXPECT_EQ(j["results"]["accepted"].get<int>(), j["tiles"]["total"].get<int>()) << "each tile once";
  if (GetParam() == Fault::kStopThenContinue) {
    EXPECT_GE(j["results"]["duplicates"].get<int>(), 1) << "the woken worker's late tile, dropped";
  }

  test::CommandResult ref = test::Bdlc(std::string("render ") + kArgs + " --log-level error -o " +
                                       (d / "ref.exr").string());
  ASSERT_EQ(ref.exit_code, 0) << ref.output;
  Image a = ReadExr(out), b = ReadExr((d / "ref.exr").string());
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  for (size_t i = 0; i < a.pixels.size(); ++i) ASSERT_EQ(a.pixels[i], b.pixels[i]) << "pixel " << i;
  fs::remove_all(d);
}

INSTANTIATE_TEST_SUITE_P(Signals, WorkerFaults,
                         ::testing::Values(Fault::kKill, Fault::kStopThenContinue),
                         [](const auto& info) {
                           return info.param == Fault::kKill ? std::string("SigkillMidTile")
                                                             : std::string("SigstopPastItsLease");
                         });

}  // namespace
}  // namespace bdlc
