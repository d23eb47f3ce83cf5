#include "coordinator/serve_frame.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <thread>

#include <grpcpp/grpcpp.h>
#include <grpcpp/health_check_service_interface.h>
#include <spdlog/spdlog.h>

#include "coordinator/local_workers.h"
#include "proto/tls.h"
#include "renderer/core/error.h"

namespace bdlc {

std::string RandomToken() {
  std::random_device rd;
  std::string t;
  static const char* kHex = "0123456789abcdef";
  for (int i = 0; i < 64; ++i) t += kHex[rd() & 15];
  return t;
}

bool IsLoopbackAddress(const std::string& address) {
  std::string host = address.substr(0, address.rfind(':'));
  return host == "localhost" || host == "[::1]" || host.rfind("127.", 0) == 0;
}

ServedFrame ServeFrame(std::string frame_data, FrameAssembly* assembly, const ServeOptions& o) {
  auto start = std::chrono::steady_clock::now();
  FrameChunks chunks(std::move(frame_data));  // compressed once for every worker
  double compress_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  spdlog::info("frame data: {:.1f} MB, {:.1f} MB compressed in {:.2f} s", chunks.raw().size() * 1e-6,
               chunks.sent_bytes() * 1e-6, compress_seconds);
  FrameService service(o.token, chunks, assembly, std::chrono::seconds(o.lease_seconds));
  grpc::EnableDefaultHealthCheckService(true);
  grpc::ServerBuilder builder;
  int port = 0;
  builder.AddListeningPort(o.listen, MakeServerCredentials(o.tls), &port);
  builder.RegisterService(&service);
  std::unique_ptr<grpc::Server> server = builder.BuildAndStart();
  if (!server || port == 0) ThrowInputError("--listen " + o.listen, "cannot listen on this address");
  std::string address = o.listen.substr(0, o.listen.rfind(':')) + ":" + std::to_string(port);
  size_t missing = service.Locked([](const FrameAssembly& a) { return a.Missing().size(); });
  spdlog::info("coordinator on {}: {} tiles to render", address, missing);
  if (!o.address_file.empty()) {
    // Written whole, then renamed: a reader never sees half an address.
    std::string part = o.address_file + ".part";
    std::ofstream(part) << address << "\n";
    std::filesystem::rename(part, o.address_file);
  }

  auto Report = [&] {
    size_t active = service.ActiveWorkers(std::chrono::seconds(o.lease_seconds));
    service.Locked([&](const FrameAssembly& a) {
      o.progress(a, active);
      return 0;
    });
  };
  ServedFrame r;
  {
    std::optional<LocalWorkers> pool;
    if (o.local_workers > 0)
      pool.emplace(o.local_workers, address, o.token_file, o.threads, o.cache_dir);
    while (!service.WaitDone(std::chrono::milliseconds(200))) {
      if (o.progress) Report();
      if (std::string why = service.failure(); !why.empty()) {
        server->Shutdown();
        throw std::runtime_error(why);
      }
      if (o.interrupted && o.interrupted()) {
        server->Shutdown();
        throw Interrupted();
      }
      if (pool) {
        // A frame of this machine's workers: if they all exit and tiles
        // remain, nothing will finish them.
        pool->Wait(std::chrono::milliseconds(0));
        if (pool->AllExited() && !service.WaitDone({})) {
          server->Shutdown();
          throw std::runtime_error("every worker exited before the frame was done");
        }
      }
    }
    if (o.progress) Report();
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // Every worker hears that the frame is done (in its last Submit's
    // reply, or from its next Lease) before the server stops; one that has
    // gone silent is not waited for long.
    auto grace = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (!service.AllWorkersToldDone() && std::chrono::steady_clock::now() < grace)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (pool) r.workers_ok = pool->Wait(std::chrono::seconds(30));
  }
  server->Shutdown();
  r.stats = service.stats();
  r.frame_bytes = chunks.raw().size();
  r.frame_sent_bytes = chunks.sent_bytes();
  r.compress_seconds = compress_seconds;
  return r;
}

}  // namespace bdlc
