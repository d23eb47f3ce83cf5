// bdlc-worker: joins a coordinator, fetches the frame's shared data once,
// then leases tiles, renders them with all its threads and submits them
// until the frame is done (exit 0). Needs no shared filesystem: the scene
// arrives as a bundle and is cached under --cache by content.
#include <sys/prctl.h>
#include <unistd.h>

#include <csignal>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <thread>

#include <CLI/CLI.hpp>
#include <grpcpp/grpcpp.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <tbb/global_control.h>

#include "proto/bdlc.grpc.pb.h"
#include "proto/tls.h"
#include "proto/token_file.h"
#include "proto/wire_version.h"
#include "renderer/core/error.h"
#include "renderer/frame/frame_data.h"
#include "renderer/frame/scene_bundle.h"
#include "renderer/render/tile.h"
#include "worker/frame_source.h"
#include "worker/peer_server.h"

namespace {

using bdlc::wire::Coordinator;

struct Options {
  std::string coordinator, token_file, cache, name;
  int threads = 0;
  int give_up_seconds = 30;
  int parent_pid = 0;
  std::string peer;         // fetch the frame data from this worker first
  std::string serve_peers;  // serve the frame data to other workers here
  std::string peer_address_file;  // where to write the address served on
  bdlc::TlsFiles tls;       // --tls-ca, --tls-cert, --tls-key
  bool frame_cache = true;  // keep the frame data under --cache for a restart
};

class Worker {
 public:
  ~Worker() {
    if (cache_writer_.joinable()) cache_writer_.join();
  }
  Worker(const Options& o, std::string token)
      : o_(o), token_(std::move(token)),
        stub_(Coordinator::NewStub(grpc::CreateChannel(o.coordinator, bdlc::MakeChannelCredentials(o.tls)))) {
    if (!o.peer.empty())
      peer_ = Coordinator::NewStub(grpc::CreateChannel(o.peer, bdlc::MakeChannelCredentials(o.tls)));
  }

  // Joins, renders until the frame is done; joins again when the
  // coordinator restarted (it resumes its journal and knows no one).
  int Run() {
    for (;;) {
      bdlc::wire::JoinReply join;
      if (!Join(&join) || !Prepare(join)) return 1;
      switch (RenderLeases(join)) {
        case Outcome::kDone:
          return 0;
        case Outcome::kFailed:
          return 1;
        case Outcome::kRejoin:
          spdlog::warn("the coordinator no longer knows this worker (it restarted?): joining again");
          break;
      }
    }
  }

 private:
  enum class Outcome { kDone, kFailed, kRejoin };

  bool Join(bdlc::wire::JoinReply* join) {
    return Retry("join", [&](grpc::ClientContext* c) {
      bdlc::wire::JoinRequest req;
      req.mutable_build()->set_version(bdlc::kBuildVersion);
      req.mutable_build()->set_protocol(bdlc::kWireProtocol);
      req.set_worker_name(o_.name);
      req.set_threads(uint32_t(o_.threads));
      return stub_->Join(c, req, join);
    });
  }

  // The frame `join` names, loaded unless it is the one already held.
  bool Prepare(const bdlc::wire::JoinReply& join) {
    if (frame_ && join.frame_sha256() == frame_sha256_) return true;
    auto fetch_start = std::chrono::steady_clock::now();
    bdlc::FrameSources sources{o_.frame_cache ? o_.cache : std::string(), stub_.get(), o_.coordinator, peer_.get(), o_.peer,
                               [this](grpc::ClientContext* c) { Authorize(c); }};
    bdlc::ObtainedFrame obtained = bdlc::ObtainFrame(sources, join);
    if (!obtained.chunks) {
      spdlog::error("no frame data: {}", obtained.error);
      return false;
    }
    spdlog::info("frame data from {}: {:.1f} MB ({:.1f} MB over the wire) in {:.2f} s", obtained.from,
                 join.frame_bytes() * 1e-6, obtained.received_bytes * 1e-6,
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - fetch_start).count());
    peers_.reset();
    if (cache_writer_.joinable()) cache_writer_.join();
    chunks_ = std::move(obtained.chunks);
    cache_writer_ = std::move(obtained.cache_writer);
    if (!o_.serve_peers.empty()) {
      peers_ = std::make_unique<bdlc::PeerServer>(o_.serve_peers, token_, *chunks_, o_.tls);
      spdlog::info("serving the frame data to peers on {}", peers_->address());
      if (!o_.peer_address_file.empty()) {
        std::string part = o_.peer_address_file + ".part";
        std::ofstream(part) << peers_->address() << "\n";
        std::rename(part.c_str(), o_.peer_address_file.c_str());
      }
    }
    auto load_start = std::chrono::steady_clock::now();
    frame_ = bdlc::LoadFrame(std::string_view(chunks_->raw()), o_.cache);
    frame_sha256_ = join.frame_sha256();
    spdlog::info("frame loaded in {:.2f} s",
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - load_start).count());
    return true;
  }

  static bool Forgotten(const grpc::Status& s) {
    return s.error_code() == grpc::StatusCode::FAILED_PRECONDITION &&
           s.error_message().find("unknown worker") != std::string::npos;
  }

  Outcome RenderLeases(const bdlc::wire::JoinReply& join) {
    std::optional<tbb::global_control> limit;
    if (o_.threads > 0) limit.emplace(tbb::global_control::max_allowed_parallelism, size_t(o_.threads));
    for (;;) {
      bdlc::wire::LeaseReply lease;
      grpc::Status refused;
      if (!Retry("lease", [&](grpc::ClientContext* c) {
            bdlc::wire::LeaseRequest req;
            req.set_worker_id(join.worker_id());
            refused = stub_->Lease(c, req, &lease);
            return refused;
          }))
        return Forgotten(refused) ? Outcome::kRejoin : Outcome::kFailed;
      if (lease.status() == bdlc::wire::LeaseReply::DONE) return Outcome::kDone;
      if (lease.status() == bdlc::wire::LeaseReply::WAIT) {
        std::this_thread::sleep_for(std::chrono::milliseconds(lease.retry_ms()));
        continue;
      }
      const bdlc::wire::TileRect& r = lease.tile();
      spdlog::debug("tile {} leased (lease {})", r.index(), lease.lease_id());
      bdlc::Tile tile{int(r.index()), int(r.x0()), int(r.y0()), int(r.x1()), int(r.y1())};
      bdlc::TileResult result = RenderRenewing(*frame_, tile, join.worker_id(), lease);
      spdlog::debug("tile {} rendered in {:.2f} s: submitting it", r.index(), result.seconds);
      bdlc::wire::TileResult msg;
      msg.set_worker_id(join.worker_id());
      msg.set_lease_id(lease.lease_id());
      *msg.mutable_tile() = r;
      std::string* px = msg.mutable_pixels();
      px->resize(result.pixels.size() * 12);
      for (size_t i = 0; i < result.pixels.size(); ++i) {
        float v[3] = {result.pixels[i].r, result.pixels[i].g, result.pixels[i].b};
        std::memcpy(px->data() + 12 * i, v, 12);
      }
      msg.mutable_cut_sizes()->assign(reinterpret_cast<const char*>(result.cut_sizes.data()),
                                      result.cut_sizes.size() * 4);
      bdlc::wire::TileCounters* c = msg.mutable_counters();
      const bdlc::RenderCounters& k = result.counters;
      c->set_camera_samples(k.camera_samples);
      c->set_rays(k.rays);
      c->set_shadow_rays(k.shadow_rays);
      c->set_nonfinite_samples(k.nonfinite_samples);
      c->set_cuts(k.cuts);
      c->set_cut_total(k.cut_total);
      c->set_cut_max(k.cut_max);
      c->set_cuts_at_max(k.cuts_at_max);
      c->set_pairs(k.pairs);
      c->set_sensor_points(k.sensor_points);
      c->set_pruned_subpaths(k.pruned_subpaths);
      c->set_medium_inconsistencies(k.medium_inconsistencies);
      msg.set_seconds(result.seconds);
      bdlc::wire::SubmitReply ack;
      grpc::ClientContext ctx;
      Authorize(&ctx);
      grpc::Status s = stub_->Submit(&ctx, msg, &ack);
      if (Forgotten(s)) return Outcome::kRejoin;
      if (!s.ok()) spdlog::warn("tile {}: {}", r.index(), s.error_message());
      if (s.ok() && ack.frame_done()) return Outcome::kDone;
    }
  }

  void Authorize(grpc::ClientContext* c) const {
    if (!token_.empty()) c->AddMetadata("authorization", "Bearer " + token_);
  }

  // Renders the tile while a second thread renews its lease every third of
  // the lease time.
  bdlc::TileResult RenderRenewing(const bdlc::RenderFrame& frame, const bdlc::Tile& tile,
                                  const std::string& worker_id, const bdlc::wire::LeaseReply& lease) {
    std::mutex mu;
    std::condition_variable cv;
    bool finished = false;
    auto period = std::chrono::milliseconds(std::max<uint32_t>(lease.lease_seconds(), 1) * 1000 / 3);
    std::thread renewer([&] {
      std::unique_lock<std::mutex> lock(mu);
      while (!cv.wait_for(lock, period, [&] { return finished; })) {
        grpc::ClientContext ctx;
        Authorize(&ctx);
        ctx.set_deadline(std::chrono::system_clock::now() + period);
        bdlc::wire::RenewRequest req;
        req.set_worker_id(worker_id);
        req.set_lease_id(lease.lease_id());
        req.set_tile_index(lease.tile().index());
        bdlc::wire::RenewReply reply;
        stub_->Renew(&ctx, req, &reply);
      }
    });
    bdlc::TileResult result = bdlc::RenderTileInParallel(*frame.integrator, tile);
    {
      std::lock_guard<std::mutex> lock(mu);
      finished = true;
    }
    cv.notify_all();
    renewer.join();
    return result;
  }

  // Calls `rpc` until it succeeds, backing off from 100 ms to 2 s, for at
  // most give_up_seconds; an answer that is not UNAVAILABLE ends at once.
  template <typename Rpc>
  bool Retry(const char* what, Rpc rpc) {
    auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(o_.give_up_seconds);
    auto backoff = std::chrono::milliseconds(100);
    for (int attempt = 0;; ++attempt) {
      grpc::ClientContext ctx;
      Authorize(&ctx);
      grpc::Status s = rpc(&ctx);
      if (s.ok()) return true;
      if (s.error_code() != grpc::StatusCode::UNAVAILABLE || std::chrono::steady_clock::now() > deadline) {
        if (!Forgotten(s)) spdlog::error("{}: coordinator {}: {}", what, o_.coordinator, s.error_message());
        return false;
      }
      if (attempt == 0)
        spdlog::warn("{}: coordinator {} unavailable ({}): retrying for up to {} s", what, o_.coordinator,
                     s.error_message(), o_.give_up_seconds);
      std::this_thread::sleep_for(backoff);
      backoff = std::min(backoff * 2, std::chrono::milliseconds(2000));
    }
  }

  Options o_;
  std::string token_;
  std::unique_ptr<Coordinator::Stub> stub_, peer_;
  std::unique_ptr<bdlc::FrameChunks> chunks_;
  std::thread cache_writer_;  // of chunks_
  std::unique_ptr<bdlc::PeerServer> peers_;
  std::unique_ptr<bdlc::RenderFrame> frame_;
  std::string frame_sha256_;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bdlc-worker: renders tiles of a frame for a bdlc coordinator"};
  Options o;
  char host[256] = "worker";
  gethostname(host, sizeof host - 1);
  o.name = host;
  o.cache = "/tmp/bdlc-cache-" + std::to_string(getuid());
  std::string log_level = "warn";
  app.add_option("--coordinator", o.coordinator, "coordinator address HOST:PORT")->required();
  app.add_option("--token-file", o.token_file, "file holding the frame's token (none: a loopback coordinator without one)");
  app.add_option("--threads", o.threads, "render threads (0: all)");
  app.add_option("--cache", o.cache, "cache of scene files, by content")->capture_default_str();
  app.add_option("--name", o.name, "name in the coordinator's logs")->capture_default_str();
  app.add_option("--give-up", o.give_up_seconds, "seconds to keep retrying an unreachable coordinator")
      ->capture_default_str();
  app.add_option("--peer", o.peer, "fetch the frame data from this worker (HOST:PORT) before the coordinator");
  app.add_option("--serve-peers", o.serve_peers,
                 "serve the frame data to other workers on HOST:PORT (port 0: any)");
  app.add_option("--peer-address-file", o.peer_address_file, "write the address served to peers here");
  app.add_option("--tls-ca", o.tls.ca, "TLS: trust the coordinator (and peers) signed by this PEM CA");
  app.add_option("--tls-cert", o.tls.cert, "TLS: this worker's PEM certificate (mutual TLS, serving peers)");
  app.add_option("--tls-key", o.tls.key, "TLS: the PEM private key of --tls-cert");
  app.add_flag("!--no-frame-cache", o.frame_cache,
               "do not keep the frame data on disk (scene files are still cached)");
  app.add_option("--parent-pid", o.parent_pid,
                 "exit when this process (the parent that started the worker) exits");
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error, off");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (o.parent_pid > 0) {
    // A worker of `bdlc render --workers N` dies with it, even by SIGKILL,
    // instead of retrying against a coordinator that is gone.
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != o.parent_pid) return 1;  // the parent died before prctl
  }
  spdlog::set_default_logger(spdlog::stderr_color_mt("bdlc-worker"));
  spdlog::set_level(spdlog::level::from_str(log_level));
  spdlog::set_pattern("[%T.%e] [worker " + o.name + "] [%^%l%$] %v");
  try {
    std::string token = o.token_file.empty() ? "" : bdlc::ReadTokenFile(o.token_file);
    return Worker(o, token).Run();
  } catch (const bdlc::UsageError& e) {
    std::fprintf(stderr, "bdlc-worker: usage error: %s\n", e.what());
    return 2;
  } catch (const bdlc::InputError& e) {
    std::fprintf(stderr, "bdlc-worker: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bdlc-worker: internal error: %s\n", e.what());
    return 70;
  }
}
