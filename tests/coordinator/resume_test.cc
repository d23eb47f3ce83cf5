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

// 16 tiles of 16², ~0.3 s each on one thread.
constexpr const char* kArgs = "--method pt --spp 1024 --res 64x64 --set tile_size=16 --seed 4";
constexpr uintmax_t kRecordBytes = 8 + 4 + 16 + 80 + 8 + 16 * 16 * 12;

nlohmann::json ReadJson(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

void ExpectSamePixels(const fs::path& a, const fs::path& b) {
  Image x = ReadExr(a.string()), y = ReadExr(b.string());
  ASSERT_EQ(x.pixels.size(), y.pixels.size());
  for (size_t i = 0; i < x.pixels.size(); ++i) ASSERT_EQ(x.pixels[i], y.pixels[i]) << "pixel " << i;
}

bool Dead(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(in, line)) return true;
  return line.substr(line.rfind(')') + 2, 1) == "Z";
}

class KilledRender : public ::testing::TestWithParam<int> {};  // the number of workers

TEST_P(KilledRender, ResumesRenderingOnlyTheMissingTilesToTheSameImage) {
  int workers = GetParam();
  fs::path d = test::TempDir("resume_" + std::to_string(workers));
  std::string journal = (d / "journal").string();
  std::string mode = workers ? " --workers " + std::to_string(workers) : std::string();
  std::string run = std::string(BDLC_BINARY) + " render " + kArgs + mode +
                    " --threads 1 --log-level error --journal " + journal + " -o " + (d / "out.exr").string();
  pid_t bdlc = test::Spawn(run);
  ASSERT_GT(bdlc, 0);
  // Killed once at least 4 tiles are journalled, well before the 16th.
  fs::path file = fs::path(journal) / "tiles.journal";
  std::error_code ec;
  for (int i = 0; i < 2000 && !(fs::file_size(file, ec) > 4 * kRecordBytes && !ec); ++i)
    std::this_thread::sleep_for(5ms);
  std::vector<pid_t> worker_pids = test::Children(bdlc, "bdlc-worker");
  ASSERT_EQ(worker_pids.size(), size_t(workers));
  kill(bdlc, SIGKILL);
  EXPECT_EQ(test::WaitExit(bdlc), -1);
  uintmax_t at_kill = fs::file_size(file);
  ASSERT_LT(at_kill, 15 * kRecordBytes) << "the render finished before it was killed";
  for (pid_t w : worker_pids) {
    for (int i = 0; i < 400 && !Dead(w); ++i) std::this_thread::sleep_for(10ms);
    EXPECT_TRUE(Dead(w)) << "worker " << w << " outlived its coordinator";
  }

  test::CommandResult resumed = test::Bdlc(std::string("render ") + kArgs + mode +
                                           " --log-level error --journal " + journal + " --resume -o " +
                                           (d / "out.exr").string() + " --stats " + (d / "stats.json").string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  nlohmann::json j = ReadJson(d / "stats.json");
  int from_journal = j["tiles"]["from_journal"], rendered = j["tiles"]["rendered"];
  EXPECT_GE(from_journal, 4) << j.dump();
  EXPECT_LE(uintmax_t(from_journal), at_kill / kRecordBytes) << "no more tiles than the journal held";
  EXPECT_EQ(from_journal + rendered, 16);
  EXPECT_EQ(j["camera_samples"].get<uint64_t>(), uint64_t(rendered) * 16 * 16 * 1024)
      << "only the missing tiles were rendered";

  test::CommandResult ref = test::Bdlc(std::string("render ") + kArgs + " --log-level error -o " +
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
  pid_t first = test::Spawn(coordinator);
  pid_t worker = test::Spawn(test::WorkerBinary() + " --coordinator " + address +
                             " --threads 1 --give-up 60 --log-level error");
  fs::path file = fs::path(journal) / "tiles.journal";
  std::error_code ec;
  for (int i = 0; i < 2000 && !(fs::file_size(file, ec) > 4 * kRecordBytes && !ec); ++i)
    std::this_thread::sleep_for(5ms);
  kill(first, SIGKILL);
  EXPECT_EQ(test::WaitExit(first), -1);
  ASSERT_LT(fs::file_size(file), 15 * kRecordBytes) << "the frame finished before the kill";
  std::this_thread::sleep_for(500ms);  // the worker is left retrying
  pid_t second = test::Spawn(coordinator + " --resume --stats " + (d / "stats.json").string());
  EXPECT_EQ(test::WaitExit(second), 0);
  EXPECT_EQ(test::WaitExit(worker), 0) << "the worker joined again and finished";
  nlohmann::json j = ReadJson(d / "stats.json");
  EXPECT_GE(j["tiles"]["from_journal"].get<int>(), 4) << j.dump();
  EXPECT_EQ(j["results"]["workers_joined"], 1);
  test::CommandResult ref = test::Bdlc(std::string("render ") + kArgs + " --log-level error -o " +
                                       (d / "ref.exr").string());
  ASSERT_EQ(ref.exit_code, 0) << ref.output;
  ExpectSamePixels(d / "out.exr", d / "ref.exr");
  fs::remove_all(d);
}

INSTANTIATE_TEST_SUITE_P(Sigkill, KilledRender, ::testing::Values(0, 2), [](const auto& info) {
  return info.param ? "CoordinatorAndWorkers" : std::string("InProcess");
});

// Small and quick: 4 tiles.
std::string Small(int spp = 16) {
  return "render --method pt --res 32x32 --set tile_size=16 --seed 2 --log-level warn --spp " +
         std::to_string(spp);
}
constexpr uintmax_t kSmallRecord = kRecordBytes;  // the same 16² tiles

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
