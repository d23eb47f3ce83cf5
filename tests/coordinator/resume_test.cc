// Resuming a killed render from its journal (`--journal DIR --resume`),
// with real processes and real signals: the in-process render and the
// coordinator with its workers are SIGKILLed mid-frame; the resumed render
// renders only the missing tiles and its image is the uninterrupted one,
// bit for bit. A torn or corrupt journal keeps its good tiles; another
// job's journal is refused.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "coordinator/journal.h"
#include "renderer/core/error.h"
#include "renderer/image/image_io.h"
#include "tests/support/bdlc_process.h"

namespace bdlc {
namespace {
namespace fs = std::filesystem;

// 16 tiles of 16², ~0.3 s each on one thread.
constexpr const char* kArgs = "--method pt --spp 1024 --res 64x64 --set tile_size=16 --seed 4";
constexpr size_t kTiles = 16;

nlohmann::json ReadJson(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

void ExpectSamePixels(const fs::path& a, const fs::path& b) {
  Image x = ReadExr(a.string()), y = ReadExr(b.string());
  ASSERT_EQ(x.pixels.size(), y.pixels.size());
  for (size_t i = 0; i < x.pixels.size(); ++i) ASSERT_EQ(x.pixels[i], y.pixels[i]) << "pixel " << i;
}

// The tiles journalled in `dir` so far; 0 while its header is being written.
size_t Journalled(const std::string& dir) {
  try {
    return fs::exists(JournalFile(dir)) ? Journal::CountIntactRecords(dir) : 0;
  } catch (const InputError&) {
    return 0;
  }
}

// Waits until `n` tiles are journalled in `dir` while `pid` renders; false
// when it exited first (or the wait would never end).
bool WaitForJournalled(const std::string& dir, size_t n, pid_t pid) {
  return test::WaitUntil([&] { return test::Exited(pid) || Journalled(dir) >= n; }) && !test::Exited(pid);
}

struct Killed {
  const char* name;
  int workers;
  std::string args;  // the render's, always 16 tiles of 16²
  int spp;
};
class KilledRender : public ::testing::TestWithParam<Killed> {};

TEST_P(KilledRender, ResumesRenderingOnlyTheMissingTilesToTheSameImage) {
  int workers = GetParam().workers;
  const std::string args = GetParam().args;
  fs::path d = test::TempDir(std::string("resume_") + GetParam().name);
  std::string journal = (d / "journal").string();
  std::string mode = workers ? " --workers " + std::to_string(workers) : std::string();
  std::string run = std::string(BDLC_BINARY) + " render " + args + mode +
                    " --threads 1 --log-level error --journal " + journal + " -o " + (d / "out.exr").string();
  pid_t bdlc = test::Spawn(run);
  ASSERT_GT(bdlc, 0);
  // Killed once 4 tiles are journalled, with a dozen still to render;
  // however many more made it to the journal by then is what resumes.
  ASSERT_TRUE(WaitForJournalled(journal, 4, bdlc)) << "the render ended before it journalled 4 tiles";
  std::vector<pid_t> worker_pids = test::Children(bdlc, "bdlc-worker");
  ASSERT_EQ(worker_pids.size(), size_t(workers));
  kill(bdlc, SIGKILL);
  EXPECT_EQ(test::WaitExit(bdlc), -1);
  size_t at_kill = Journal::CountIntactRecords(journal);
  ASSERT_LT(at_kill, kTiles) << "the render finished before it was killed";
  for (pid_t w : worker_pids)
    EXPECT_TRUE(test::WaitUntil([&] { return test::Exited(w); })) << "worker " << w << " outlived its coordinator";

  test::CommandResult resumed = test::Bdlc(std::string("render ") + args + mode +
                                           " --log-level error --journal " + journal + " --resume -o " +
                                           (d / "out.exr").string() + " --stats " + (d / "stats.json").string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  nlohmann::json j = ReadJson(d / "stats.json");
  int from_journal = j["tiles"]["from_journal"], rendered = j["tiles"]["rendered"];
  EXPECT_EQ(size_t(from_journal), at_kill) << "every tile journalled before the kill, and only those: " << j.dump();
  EXPECT_EQ(size_t(from_journal + rendered), kTiles);
  EXPECT_EQ(j["camera_samples"].get<uint64_t>(), uint64_t(rendered) * 16 * 16 * GetParam().spp)
      << "only the missing tiles were rendered";

  test::CommandResult ref = test::Bdlc(std::string("render ") + args + " --log-level error -o " +
                                       (d / "ref.exr").string());
  ASSERT_EQ(ref.exit_code, 0) << ref.output;
  ExpectSamePixels(d / "out.exr", d / "ref.exr");
  fs::remove_all(d);
}

// A free loopback port, for a coordinator restarted on the same address.
int FreePort() {
  int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t n = sizeof a;
  getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n);
  close(fd);
  return ntohs(a.sin_port);
}

TEST(KilledCoordinator, ARemoteWorkerRejoinsTheRestartedCoordinatorAndTheFrameCompletes) {
  fs::path d = test::TempDir("resume_remote");
  std::string journal = (d / "journal").string(), address = "127.0.0.1:" + std::to_string(FreePort());
  std::string coordinator = std::string(BDLC_BINARY) + " coordinator " + kArgs + " --listen " + address +
                            " --log-level error --journal " + journal + " -o " + (d / "out.exr").string();
  std::string worker_log = (d / "worker.log").string();
  pid_t first = test::Spawn(coordinator);
  pid_t worker = test::Spawn(test::WorkerBinary() + " --coordinator " + address +
                             " --threads 1 --give-up 120 --log-level warn 2>" + worker_log);
  ASSERT_TRUE(WaitForJournalled(journal, 4, first)) << "the coordinator ended before it journalled 4 tiles";
  kill(first, SIGKILL);
  EXPECT_EQ(test::WaitExit(first), -1);
  size_t at_kill = Journal::CountIntactRecords(journal);
  ASSERT_LT(at_kill, kTiles) << "the frame finished before the kill";
  // The restarted coordinator comes up only once the worker has found the
  // first gone and is retrying.
  ASSERT_TRUE(test::WaitUntil([&] {
    return test::Exited(worker) || test::ReadText(worker_log).find(address + " unavailable") != std::string::npos;
  }));
  ASSERT_FALSE(test::Exited(worker)) << test::ReadText(worker_log);
  pid_t second = test::Spawn(coordinator + " --resume --stats " + (d / "stats.json").string());
  EXPECT_EQ(test::WaitExit(second), 0);
  EXPECT_EQ(test::WaitExit(worker), 0) << "the worker joined again and finished: " << test::ReadText(worker_log);
  nlohmann::json j = ReadJson(d / "stats.json");
  EXPECT_EQ(j["tiles"]["from_journal"].get<size_t>(), at_kill) << j.dump();
  EXPECT_EQ(j["results"]["workers_joined"], 1);
  test::CommandResult ref = test::Bdlc(std::string("render ") + kArgs + " --log-level error -o " +
                                       (d / "ref.exr").string());
  ASSERT_EQ(ref.exit_code, 0) << ref.output;
  ExpectSamePixels(d / "out.exr", d / "ref.exr");
  fs::remove_all(d);
}

INSTANTIATE_TEST_SUITE_P(
    Sigkill, KilledRender,
    ::testing::Values(Killed{"InProcess", 0, kArgs, 1024}, Killed{"CoordinatorAndWorkers", 2, kArgs, 1024},
                      // A medium: the fog box's free flights resume from each pixel's own numbers.
                      Killed{"FogBoxWithWorkers", 2,
                             std::string(BDLC_SOURCE_DIR) + "/scenes/media/fog-box-g05.xml --method pt --spp 1024 "
                             "--res 64x64 --set tile_size=16 --seed 4", 1024}),
    [](const auto& info) { return std::string(info.param.name); });

// Small and quick: 4 tiles.
std::string Small(int spp = 16) {
  return "render --method pt --res 32x32 --set tile_size=16 --seed 2 --log-level warn --spp " +
         std::to_string(spp);
}
// A 16² tile's journal record: framing, index, rectangle, counters, seconds,
// pixels, no cut sizes.
constexpr uintmax_t kSmallRecord = 8 + 4 + 16 + 96 + 8 + 16 * 16 * 12 + 4;

TEST(Resume, ATornJournalKeepsItsGoodTilesAndRendersTheRest) {
  fs::path d = test::TempDir("resume_torn");
  std::string journal = (d / "j").string(), out = (d / "out.exr").string();
  ASSERT_EQ(test::Bdlc(Small() + " --journal " + journal + " -o " + out).exit_code, 0);
  fs::path file = fs::path(journal) / "tiles.journal";
  fs::resize_file(file, fs::file_size(file) - kSmallRecord / 2);  // the fourth record, torn
  test::CommandResult r = test::Bdlc(Small() + " --journal " + journal +
                                     " --resume -o " + out + " --stats " + (d / "s.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("torn record"), std::string::npos) << r.output;
  nlohmann::json j = ReadJson(d / "s.json");
  EXPECT_EQ(j["tiles"]["from_journal"], 3);
  EXPECT_EQ(j["tiles"]["rendered"], 1);
  ASSERT_EQ(test::Bdlc(Small() + " -o " + (d / "ref.exr").string()).exit_code, 0);
  ExpectSamePixels(out, d / "ref.exr");
  fs::remove_all(d);
}

TEST(Resume, RefusesAnotherJobsJournalAndAnExistingOneWithoutResume) {
  fs::path d = test::TempDir("resume_refuse");
  std::string journal = (d / "j").string(), out = (d / "out.exr").string();
  ASSERT_EQ(test::Bdlc(Small() + " --journal " + journal + " -o " + out).exit_code, 0);
  uintmax_t size = fs::file_size(fs::path(journal) / "tiles.journal");

  test::CommandResult other = test::Bdlc(Small(32) + " --journal " +
                                         journal + " --resume -o " + out);
  EXPECT_EQ(other.exit_code, 1) << other.output;
  EXPECT_NE(other.output.find("another job: settings.spp differs (journal: 16; this render: 32)"),
            std::string::npos)
      << other.output;

  test::CommandResult again = test::Bdlc(Small() + " --journal " + journal + " -o " + out);
  EXPECT_EQ(again.exit_code, 1) << again.output;
  EXPECT_NE(again.output.find("pass --resume"), std::string::npos) << again.output;
  EXPECT_EQ(fs::file_size(fs::path(journal) / "tiles.journal"), size) << "left as it was";

  test::CommandResult bare = test::Bdlc(Small() + " --resume -o " + out);
  EXPECT_EQ(bare.exit_code, 2) << bare.output;
  EXPECT_NE(bare.output.find("needs --journal"), std::string::npos) << bare.output;
  fs::remove_all(d);
}

}  // namespace
}  // namespace bdlc
