// Faults injected into a real `bdlc render --workers 2`: a worker killed
// mid-tile, a worker stopped past its lease and woken again. The frame
// completes with the in-process image, bit for bit, and the stats say a
// lease was re-issued.
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "renderer/image/image_io.h"
#include "tests/support/bdlc_process.h"

namespace bdlc {
namespace {
namespace fs = std::filesystem;
using namespace std::chrono_literals;

constexpr const char* kArgs = "--method pt --spp 1024 --res 64x64 --set tile_size=16 --seed 4";

enum class Fault { kKill, kStopThenContinue };

class WorkerFaults : public ::testing::TestWithParam<Fault> {};

TEST_P(WorkerFaults, TheFrameCompletesWithTheSameImage) {
  fs::path d = test::TempDir(GetParam() == Fault::kKill ? "fault_kill" : "fault_stop");
  std::string out = (d / "out.exr").string(), stats = (d / "stats.json").string();
  std::string cmd = std::string(BDLC_BINARY) + " render " + kArgs +
                    " --workers 2 --threads 1 --lease-seconds 2 --log-level error -o " + out +
                    " --stats " + stats;
  pid_t bdlc = test::Spawn(cmd);
  ASSERT_GT(bdlc, 0);
  std::vector<pid_t> workers;
  for (int i = 0; i < 200 && workers.size() < 2; ++i) {
    std::this_thread::sleep_for(25ms);
    workers = test::Children(bdlc, "bdlc-worker");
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
    for (int i = 0; i < 2400 && !test::Children(bdlc, "bdlc-worker").empty() &&
                    test::Children(bdlc, "bdlc-worker").size() > 1;
         ++i)
      std::this_thread::sleep_for(25ms);
    kill(workers[0], SIGCONT);
  }
  EXPECT_EQ(test::WaitExit(bdlc), 0);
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
