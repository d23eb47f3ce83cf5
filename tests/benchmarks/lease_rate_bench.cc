// The coordinator's lease rate: a real `bdlc coordinator` process serving a
// 512² frame in 8×8 tiles (4096 tiles), and N lightweight workers — client
// threads of this process, each on its own connection — that lease a tile
// and submit it at once (no rendering), until the frame is done. Counts
// leases + results per second, and checks that every tile was accepted
// exactly once (0 lost, 0 duplicated). Target (issue 9): ≥ 5,000/s with 32
// workers. Arg: workers; the second arg 1 adds --journal (fsync per tile).
#include <signal.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <benchmark/benchmark.h>
#include <grpcpp/grpcpp.h>
#include <nlohmann/json.hpp>

#include "proto/bdlc.grpc.pb.h"
#include "proto/wire_version.h"
#include "tests/support/bdlc_process.h"

namespace bdlc {
namespace {
namespace fs = std::filesystem;
using namespace std::chrono_literals;

void BM_CoordinatorLeaseRate(benchmark::State& state) {
  int workers = int(state.range(0));
  bool journal = state.range(1) != 0;
  for (auto _ : state) {
    fs::path dir = test::TempDir("lease_rate");
    std::string cmd = std::string(BDLC_BINARY) +
                      " coordinator --method pt --spp 1 --res 512x512 --set tile_size=8 --listen 127.0.0.1:0"
                      " --log-level error --lease-seconds 600 --address-file " + (dir / "address").string() +
                      " -o " + (dir / "out.exr").string() + " --stats " + (dir / "stats.json").string() +
                      (journal ? " --journal " + (dir / "journal").string() : "");
    pid_t coordinator = test::Spawn(cmd);
    for (int i = 0; i < 3000 && !fs::exists(dir / "address"); ++i) std::this_thread::sleep_for(10ms);
    std::string address;
    std::getline(std::ifstream(dir / "address"), address);
    if (address.empty()) {
      state.SkipWithError("the coordinator did not start");
      return;
    }
    std::atomic<uint64_t> calls{0}, failures{0};
    std::string pixels(8 * 8 * 12, '\0');
    auto start = std::chrono::steady_clock::now();
    std::vector<std::thread> pool;
    for (int w = 0; w < workers; ++w)
      pool.emplace_back([&, w] {
        grpc::ChannelArguments args;
        args.SetInt(GRPC_ARG_USE_LOCAL_SUBCHANNEL_POOL, 1);  // a connection per worker
        args.SetInt("bdlc.worker", w);
        auto stub = wire::Coordinator::NewStub(
            grpc::CreateCustomChannel(address, grpc::InsecureChannelCredentials(), args));
        wire::JoinRequest jr;
        jr.mutable_build()->set_version(kBuildVersion);
        jr.mutable_build()->set_protocol(kWireProtocol);
        jr.set_worker_name("load-" + std::to_string(w));
        wire::JoinReply join;
        grpc::ClientContext jc;
        if (!stub->Join(&jc, jr, &join).ok()) {
          ++failures;
          return;
        }
        for (;;) {
          wire::LeaseRequest lr;
          lr.set_worker_id(join.worker_id());
          wire::LeaseReply lease;
          grpc::ClientContext lc;
          if (!stub->Lease(&lc, lr, &lease).ok()) {
            ++failures;
            return;
          }
          ++calls;
          if (lease.status() == wire::LeaseReply::DONE) return;
          if (lease.status() == wire::LeaseReply::WAIT) {
            std::this_thread::sleep_for(std::chrono::milliseconds(lease.retry_ms()));
            continue;
          }
          wire::TileResult r;
          r.set_worker_id(join.worker_id());
          r.set_lease_id(lease.lease_id());
          *r.mutable_tile() = lease.tile();
          r.set_pixels(pixels);
          wire::SubmitReply ack;
          grpc::ClientContext sc;
          if (!stub->Submit(&sc, r, &ack).ok()) ++failures;
          ++calls;
          if (ack.frame_done()) return;
        }
      });
    for (std::thread& t : pool) t.join();
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    state.SetIterationTime(seconds);
    int status = test::WaitExit(coordinator);
    nlohmann::json j = nlohmann::json::parse(std::ifstream(dir / "stats.json"));
    state.counters["calls_per_second"] = double(calls) / seconds;
    state.counters["accepted"] = j["results"]["accepted"].get<double>();
    state.counters["duplicates"] = j["results"]["duplicates"].get<double>();
    state.counters["rejected"] = j["results"]["rejected"].get<double>();
    state.counters["failed_calls"] = double(failures);
    if (status != 0 || j["results"]["accepted"] != 4096 || j["results"]["duplicates"] != 0 || failures != 0)
      state.SkipWithError("tiles lost, duplicated or refused: see the counters");
    fs::remove_all(dir);
  }
}
BENCHMARK(BM_CoordinatorLeaseRate)
    ->Args({32, 0})
    ->Args({32, 1})
    ->Args({4, 0})
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace bdlc

BENCHMARK_MAIN();
