// Faults injected into a real `bdlc render --workers 2`: a worker killed
// mid-tile, a worker stopped mid-tile past its lease and woken again. When
// the fault strikes is decided by the worker's own log (it holds a tile),
// not by the clock. The frame completes with the in-process image, bit for
// bit, and the stats say a lease was re-issued.
#include <signal.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "renderer/image/image_io.h"
#include "tests/support/bdlc_process.h"

namespace bdlc {
namespace {
namespace fs = std::filesystem;

constexpr const char* kArgs = "--method pt --spp 1024 --res 64x64 --set tile_size=16 --seed 4";

// The tile the worker `name` holds by its debug log: the last it leased,
// when it has not said it rendered it (it says so before submitting); -1
// when it holds none.
int HeldTile(const std::string& log, const std::string& name) {
  int held = -1;
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);) {
    if (line.find("[worker " + name + "]") == std::string::npos) continue;
    size_t at = line.find("] tile ");
    if (at == std::string::npos) continue;
    int tile = std::stoi(line.substr(at + 7));
    if (line.find(" leased ", at) != std::string::npos) held = tile;
    if (line.find(" rendered ", at) != std::string::npos && tile == held) held = -1;
  }
  return held;
}

// Stops `worker` (SIGSTOP) while it holds a tile it has not sent back. One
// caught between tiles is let go on until it holds the next. False if it
// exits first.
bool StopHoldingATile(pid_t worker, const std::string& name, const std::string& log) {
  for (;;) {
    test::WaitUntil([&] { return test::Exited(worker) || HeldTile(test::ReadText(log), name) >= 0; });
    if (!test::Stop(worker)) return false;
    if (HeldTile(test::ReadText(log), name) >= 0) return true;
    kill(worker, SIGCONT);
  }
}

enum class Fault { kKill, kStopThenContinue };

class WorkerFaults : public ::testing::TestWithParam<Fault> {};

TEST_P(WorkerFaults, TheFrameCompletesWithTheSameImage) {
  fs::path d = test::TempDir(GetParam() == Fault::kKill ? "fault_kill" : "fault_stop");
  std::string out = (d / "out.exr").string(), stats = (d / "stats.json").string(), log = (d / "log").string();
  std::string cmd = std::string(BDLC_BINARY) + " render " + kArgs +
                    " --workers 2 --threads 1 --lease-seconds 2 --log-level debug -o " + out +
                    " --stats " + stats + " 2>" + log;
  pid_t bdlc = test::Spawn(cmd);
  ASSERT_GT(bdlc, 0);
  std::vector<pid_t> workers;
  test::WaitUntil([&] { return test::Exited(bdlc) || (workers = test::Children(bdlc, "bdlc-worker")).size() == 2; });
  ASSERT_EQ(workers.size(), 2u) << "bdlc did not start its workers";
  if (test::CommandLine(workers[0]).find("--name local-0 ") == std::string::npos) std::swap(workers[0], workers[1]);
  ASSERT_NE(test::CommandLine(workers[0]).find("--name local-0 "), std::string::npos) << test::CommandLine(workers[0]);
  // The fault strikes local-0 while it renders a tile, so that tile must
  // be leased again.
  ASSERT_TRUE(StopHoldingATile(workers[0], "local-0", log)) << test::ReadText(log);
  if (GetParam() == Fault::kKill) {
    kill(workers[0], SIGKILL);
  } else {
    // Its lease expires (2 s without renewal) and, once no fresh tile is
    // left, goes to the other worker, which then finishes the frame and
    // exits. Only then does the stopped one wake, with a result that must
    // not count twice.
    EXPECT_TRUE(test::WaitUntil([&] { return test::Exited(workers[1]); })) << test::ReadText(log);
    kill(workers[0], SIGCONT);
  }
  EXPECT_EQ(test::WaitExit(bdlc), 0) << test::ReadText(log);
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
