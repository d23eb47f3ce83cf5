// The frame data's way to workers: compressed on the wire, fetched from a
// peer instead of the coordinator (--peer / --serve-peers), or read from a
// worker's disk cache after a restart — each time the same image as the
// in-process render, and the coordinator's stats count what it sent.
#include <signal.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "renderer/image/image_io.h"
#include "tests/support/bdlc_process.h"

namespace bdlc {
namespace {
namespace fs = std::filesystem;

// 9 tiles, ~1 s on one thread.
constexpr const char* kFrame = "--method vpl --vpls 20000 --eye-paths 16 --res 48x48 --set tile_size=16 --seed 5";

class Broadcast : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::TempDir("broadcast");
    token_ = (dir_ / "token").string();
    std::ofstream(token_) << "tok\n";
    fs::permissions(token_, fs::perms::owner_read | fs::perms::owner_write, fs::perm_options::replace);
    test::CommandResult ref = test::Bdlc(std::string("render ") + kFrame + " --log-level error -o " +
                                         (dir_ / "ref.exr").string());
    ASSERT_EQ(ref.exit_code, 0) << ref.output;
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Starts a coordinator for the frame; returns its address.
  std::string StartCoordinator(const std::string& name) {
    fs::remove(dir_ / "address");
    coordinator_ = test::Spawn(std::string(BDLC_BINARY) + " coordinator " + kFrame +
                               " --listen 127.0.0.1:0 --log-level error --token-file " + token_ +
                               " --address-file " + (dir_ / "address").string() + " -o " +
                               (dir_ / (name + ".exr")).string() + " --stats " + (dir_ / (name + ".json")).string());
    return test::WaitForLine((dir_ / "address").string());
  }
  std::string Worker(const std::string& address, const std::string& extra) {
    return test::WorkerBinary() + " --coordinator " + address + " --token-file " + token_ + " --threads 1 " + extra;
  }
  nlohmann::json Finish(const std::string& name) {
    EXPECT_EQ(test::WaitExit(coordinator_), 0);
    Image a = ReadExr((dir_ / (name + ".exr")).string()), b = ReadExr((dir_ / "ref.exr").string());
    EXPECT_EQ(a.pixels, b.pixels) << name << ": not the in-process image";
    std::ifstream in(dir_ / (name + ".json"));
    return nlohmann::json::parse(in);
  }

  fs::path dir_;
  std::string token_;
  pid_t coordinator_ = -1;
};

TEST_F(Broadcast, TheStreamIsCompressedAndCounted) {
  std::string address = StartCoordinator("plain");
  test::CommandResult w = test::Run(Worker(address, "--cache " + (dir_ / "cache").string()));
  EXPECT_EQ(w.exit_code, 0) << w.output;
  nlohmann::json j = Finish("plain")["broadcast"];
  EXPECT_EQ(j["fetches"], 1);
  EXPECT_EQ(j["raw_bytes"], j["frame_bytes"]);
  EXPECT_EQ(j["sent_bytes"], j["frame_compressed_bytes"]);
  EXPECT_LT(j["sent_bytes"].get<double>(), 0.5 * j["raw_bytes"].get<double>()) << j.dump();
}

TEST_F(Broadcast, ARestartedWorkerReadsTheFrameDataFromItsCache) {
  std::string cache = "--cache " + (dir_ / "cache").string();
  std::string address = StartCoordinator("first");
  ASSERT_EQ(test::Run(Worker(address, cache)).exit_code, 0);
  EXPECT_EQ(Finish("first")["broadcast"]["fetches"], 1);
  address = StartCoordinator("second");
  test::CommandResult w = test::Run(Worker(address, cache + " --log-level info"));
  EXPECT_EQ(w.exit_code, 0) << w.output;
  EXPECT_NE(w.output.find("frame data from cache"), std::string::npos) << w.output;
  nlohmann::json j = Finish("second")["broadcast"];
  EXPECT_EQ(j["fetches"], 0) << "nothing downloaded again";
  EXPECT_EQ(j["sent_bytes"], 0);
}

TEST_F(Broadcast, AWorkerFetchingFromAPeerRendersTheSameImage) {
  std::string address = StartCoordinator("peer");
  // The first worker serves the frame data once it holds it. It is stopped
  // then and woken only once the second worker is asking it for the data,
  // so it cannot have finished the frame and gone, however fast it renders.
  pid_t seed = test::Spawn(Worker(address, "--cache " + (dir_ / "c1").string() +
                                               " --serve-peers 127.0.0.1:0 --peer-address-file " +
                                               (dir_ / "peer").string()));
  std::string peer = test::WaitForLine((dir_ / "peer").string());
  ASSERT_FALSE(peer.empty());
  ASSERT_TRUE(test::Stop(seed));
  std::string log = (dir_ / "second.log").string();
  pid_t second = test::Spawn(Worker(address, "--cache " + (dir_ / "c2").string() + " --peer " + peer +
                                                 " --log-level debug 2>" + log));
  EXPECT_TRUE(test::WaitUntil([&] {
    return test::Exited(second) ||
           test::ReadText(log).find("fetching the frame data from peer " + peer) != std::string::npos;
  })) << test::ReadText(log);
  kill(seed, SIGCONT);
  EXPECT_EQ(test::WaitExit(second), 0) << test::ReadText(log);
  EXPECT_NE(test::ReadText(log).find("frame data from peer " + peer + ":"), std::string::npos) << test::ReadText(log);
  EXPECT_EQ(test::WaitExit(seed), 0);
  nlohmann::json j = Finish("peer");
  EXPECT_EQ(j["broadcast"]["fetches"], 1) << "only the first worker fetched from the coordinator";
  EXPECT_EQ(j["results"]["workers_joined"], 2);
}

TEST_F(Broadcast, AnUnreachablePeerFallsBackToTheCoordinator) {
  std::string address = StartCoordinator("fallback");
  test::CommandResult w = test::Run(Worker(address, "--peer 127.0.0.1:1 --cache " + (dir_ / "c").string()));
  EXPECT_EQ(w.exit_code, 0) << w.output;
  EXPECT_NE(w.output.find("asking the coordinator"), std::string::npos) << w.output;
  EXPECT_EQ(Finish("fallback")["broadcast"]["fetches"], 1);
}

}  // namespace
}  // namespace bdlc
