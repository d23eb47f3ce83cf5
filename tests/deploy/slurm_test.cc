// Cluster submission on a real Slurm: a private single-node cluster
// (Debian's munged, slurmctld, slurmd under a temporary directory) runs
// deploy/slurm/render-frame.sbatch — coordinator on the first task, two
// workers on the others. The frame equals the in-process render bit for
// bit; a job told to stop (USR1, as Slurm does before its time limit) is
// requeued and resumes from its journal to the same image.
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "coordinator/journal.h"
#include "renderer/core/error.h"
#include "renderer/image/image_io.h"
#include "tests/support/bdlc_process.h"

namespace bdlc {
namespace {
namespace fs = std::filesystem;
using namespace std::chrono_literals;

const std::string kDeploy = std::string(BDLC_SOURCE_DIR) + "/deploy/slurm";

std::string Trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

class Slurm : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* exe : {"/usr/sbin/slurmctld", "/usr/sbin/slurmd", "/usr/sbin/munged", "/usr/bin/sbatch"})
      if (!fs::exists(exe))
        GTEST_SKIP() << exe << " is missing: deploy/install-deps.sh installs Slurm and munge";
    if (geteuid() != 0) GTEST_SKIP() << "a local Slurm needs root (slurmd launches the tasks)";
    dir_ = test::TempDir("slurm");
    // A port of its own, so a developer's cluster on 6817 is left alone.
    env_ = "LOCAL_SLURM_PORT=" + std::to_string(20000 + getpid() % 20000) +
           " SLURM_CONF=" + (dir_ / "cluster/etc/slurm.conf").string() + " ";
    test::CommandResult start = test::Run(env_ + kDeploy + "/local-cluster.sh start " + (dir_ / "cluster").string());
    started_ = true;
    ASSERT_EQ(start.exit_code, 0) << start.output;
  }
  void TearDown() override {
    if (started_) {
      test::CommandResult stop = test::Run(env_ + kDeploy + "/local-cluster.sh stop " + (dir_ / "cluster").string());
      EXPECT_EQ(stop.exit_code, 0) << stop.output;
    }
    if (!dir_.empty()) fs::remove_all(dir_);
  }

  // Submits the frame job from `dir_`; returns its id.
  std::string Submit(const std::string& out, const std::string& args) {
    test::CommandResult r = test::Run("cd " + dir_.string() + " && " + env_ +
                                      "sbatch --parsable --overcommit -n3 --time=10 --output=slurm-%j.out " +
                                      kDeploy + "/render-frame.sbatch " + out + " " + args);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return Trim(r.output);
  }
  std::string JobField(const std::string& job, const std::string& field) {
    std::string s = test::Run(env_ + "scontrol show job -o " + job).output;
    size_t at = s.find(" " + field + "=");
    if (at == std::string::npos) return {};
    at += field.size() + 2;
    return s.substr(at, s.find(' ', at) - at);
  }
  // Polls the job's state (scontrol: it outlives the queue) every 100 ms
  // until `done` says yes; false after `limit`.
  template <typename Done>
  bool WaitFor(const std::string& job, std::chrono::seconds limit, Done done) {
    auto end = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < end) {
      if (done(JobField(job, "JobState"), JobField(job, "Restarts"))) return true;
      std::this_thread::sleep_for(100ms);
    }
    return false;
  }
  bool WaitGone(const std::string& job, std::chrono::seconds limit, const std::string& restarts = "0") {
    return WaitFor(job, limit, [&](const std::string& state, const std::string& r) {
      return r == restarts && (state == "COMPLETED" || state == "FAILED" || state == "CANCELLED" ||
                               state == "TIMEOUT" || state == "NODE_FAIL");
    });
  }
  std::string Log(const std::string& job) {
    std::ifstream in(dir_ / ("slurm-" + job + ".out"));
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  void ExpectInProcessImage(const std::string& out, const std::string& args) {
    test::CommandResult ref = test::Bdlc("render " + args + " --log-level error -o " + (dir_ / "ref.exr").string());
    ASSERT_EQ(ref.exit_code, 0) << ref.output;
    Image a = ReadExr((dir_ / out).string()), b = ReadExr((dir_ / "ref.exr").string());
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    for (size_t i = 0; i < a.pixels.size(); ++i) ASSERT_EQ(a.pixels[i], b.pixels[i]) << "pixel " << i;
  }
  nlohmann::json Stats(const std::string& name) {
    std::ifstream in(dir_ / name);
    return nlohmann::json::parse(in);
  }

  fs::path dir_;
  std::string env_;
  bool started_ = false;
};

TEST_F(Slurm, AFrameJobRendersTheInProcessImage) {
  const std::string args = "--method vpl --vpls 20000 --eye-paths 8 --res 64x64 --set tile_size=16";
  std::string job = Submit("frame.exr", args + " --stats frame.json");
  ASSERT_TRUE(WaitGone(job, test::kHangLimit)) << Log(job);
  EXPECT_EQ(JobField(job, "JobState"), "COMPLETED") << Log(job);
  EXPECT_EQ(JobField(job, "ExitCode"), "0:0") << Log(job);
  nlohmann::json j = Stats("frame.json");
  EXPECT_EQ(j["results"]["workers_joined"], 2) << "both worker tasks joined";
  EXPECT_EQ(j["tiles"]["rendered"], 16);
  ExpectInProcessImage("frame.exr", args);
}

TEST_F(Slurm, AJobStoppedBeforeItsTimeLimitIsRequeuedAndResumesFromItsJournal) {
  // ~20 s of rendering on two single-CPU workers: 16 tiles.
  const std::string args = "--method pt --spp 4096 --res 64x64 --set tile_size=16 --seed 3";
  std::string job = Submit("long.exr", args + " --stats long.json");
  std::string journal = (dir_ / ("bdlc-job-" + job) / "journal").string();
  auto journalled = [&]() -> size_t {
    try {
      return fs::exists(JournalFile(journal)) ? Journal::CountIntactRecords(journal) : 0;
    } catch (const InputError&) {  // its header is being written
      return 0;
    }
  };
  ASSERT_TRUE(test::WaitUntil([&] { return journalled() >= 2; })) << Log(job);
  size_t at_signal = journalled();
  // What `--signal=B:USR1@120` sends to the batch shell.
  ASSERT_EQ(test::Run(env_ + "scancel --signal=USR1 --batch " + job).exit_code, 0);
  // Requeued, Slurm holds it back (BeginTime, 60 s in 22.05): released 3 s
  // on, since a launch in the second of the requeue is refused ("Job
  // credential revoked").
  ASSERT_TRUE(WaitFor(job, test::kHangLimit, [](const std::string& state, const std::string& restarts) {
    return state == "PENDING" && restarts == "1";
  })) << Log(job);
  test::Run(env_ + "scontrol update JobId=" + job + " StartTime=now+3");
  ASSERT_TRUE(WaitGone(job, test::kHangLimit, "1")) << Log(job);
  EXPECT_EQ(JobField(job, "JobState"), "COMPLETED") << Log(job);
  EXPECT_NE(Log(job).find("requeueing to resume"), std::string::npos) << Log(job);
  nlohmann::json j = Stats("long.json");
  EXPECT_GE(j["tiles"]["from_journal"].get<size_t>(), at_signal) << "every tile journalled before the stop: " << j.dump();
  EXPECT_EQ(j["tiles"]["from_journal"].get<int>() + j["tiles"]["rendered"].get<int>(), 16);
  ExpectInProcessImage("long.exr", args);
}

}  // namespace
}  // namespace bdlc
