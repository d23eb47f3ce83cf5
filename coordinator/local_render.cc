#include "coordinator/local_render.h"

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>

#include <grpcpp/grpcpp.h>
#include <grpcpp/health_check_service_interface.h>
#include <spdlog/spdlog.h>

#include "coordinator/local_workers.h"
#include "renderer/core/error.h"

namespace bdlc {
namespace fs = std::filesystem;
namespace {

// 256 bits from the system's entropy source, as hex.
std::string RandomToken() {
  std::random_device rd;
  std::string t;
  static const char* kHex = "0123456789abcdef";
  for (int i = 0; i < 64; ++i) t += kHex[rd() & 15];
  return t;
}

}  // namespace

DistributedRender RenderWithLocalWorkers(const std::string& frame_data, int width, int height,
                                         int tile_size, int workers, int threads,
                                         int lease_seconds) {
  auto start = std::chrono::steady_clock::now();
  // The token goes to the workers in a file only the user can read, never
  // on a command line that `ps` shows.
  fs::path dir = fs::temp_directory_path() / ("bdlc-frame-" + std::to_string(getpid()));
  fs::create_directories(dir);
  fs::permissions(dir, fs::perms::owner_all, fs::perm_options::replace);
  std::string token = RandomToken();
  fs::path token_file = dir / "token";
  {
    std::ofstream out(token_file);
    out << token << "\n";
  }
  fs::permissions(token_file, fs::perms::owner_read | fs::perms::owner_write, fs::perm_options::replace);

  std::vector<Tile> tiles = MakeTiles(width, height, tile_size);
  size_t n_tiles = tiles.size();
  FrameService service(token, frame_data, width, height, std::move(tiles),
                       std::chrono::seconds(lease_seconds));
  grpc::EnableDefaultHealthCheckService(true);
  grpc::ServerBuilder builder;
  int port = 0;
  builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port);
  builder.RegisterService(&service);
  std::unique_ptr<grpc::Server> server = builder.BuildAndStart();
  if (!server || port == 0) throw std::runtime_error("cannot listen on 127.0.0.1");
  std::string address = "127.0.0.1:" + std::to_string(port);
  spdlog::info("coordinator on {}: {} tiles for {} workers", address, n_tiles, workers);

  DistributedRender r;
  {
    LocalWorkers pool(workers, address, token_file.string(), threads, (dir / "cache").string());
    // A frame of this machine's workers: if they all exit and tiles remain,
    // nothing will finish them.
    while (!service.WaitDone(std::chrono::milliseconds(200))) {
      pool.Wait(std::chrono::milliseconds(0));
      if (pool.AllExited() && !service.WaitDone({})) {
        server->Shutdown();
        fs::remove_all(dir);
        throw std::runtime_error("every worker exited before the frame was done");
      }
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.workers_ok = pool.Wait(std::chrono::seconds(30));
  }
  server->Shutdown();
  r.image = service.TakeImage();
  r.stats = service.stats();
  r.tiles = n_tiles;
  fs::remove_all(dir);
  return r;
}

}  // namespace bdlc
