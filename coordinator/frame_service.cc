#include "coordinator/frame_service.h"

#include <cmath>
#include <cstring>

#include <spdlog/spdlog.h>

#include "proto/bearer_token.h"


namespace bdlc {

FrameService::FrameService(std::string token, const FrameChunks& frame, FrameAssembly* assembly,
                           std::chrono::seconds lease_time)
    : token_(std::move(token)),
      frame_(frame),
      lease_time_(lease_time),
      assembly_(assembly),
      scheduler_(assembly->tiles(), lease_time) {
  for (const Tile& t : assembly->tiles())
    if (assembly->Has(t.index)) scheduler_.Finish(t.index);
}

bool FrameService::Authorized(grpc::ServerContext* ctx) const { return HasBearerToken(*ctx, token_); }

WorkerStats* FrameService::Known(const std::string& id) {
  auto w = worker_index_.find(id);
  if (w == worker_index_.end()) return nullptr;
  WorkerStats* worker = &stats_.workers[w->second];
  worker->last_call = std::chrono::steady_clock::now();
  return worker;
}

grpc::Status FrameService::Refuse(const std::string& cause, grpc::StatusCode code,
                                  const std::string& why) {
  ++stats_.rejected_by[cause];
  return {code, why};
}

grpc::Status FrameService::Join(grpc::ServerContext* ctx, const wire::JoinRequest* req,
                                wire::JoinReply* reply) {
  std::lock_guard<std::mutex> lock(mu_);
  if (!Authorized(ctx)) return Refuse("unauthenticated", grpc::StatusCode::UNAUTHENTICATED, "missing or wrong token");
  if (req->build().protocol() != kWireProtocol || req->build().version() != kBuildVersion) {
    spdlog::warn("worker {} refused: bdlc {} protocol {}", req->worker_name(), req->build().version(),
                 req->build().protocol());
    return Refuse("build", grpc::StatusCode::FAILED_PRECONDITION,
                  "this coordinator is bdlc " + std::string(kBuildVersion) + ", protocol " +
                      std::to_string(kWireProtocol) + "; the worker is bdlc " + req->build().version() +
                      ", protocol " + std::to_string(req->build().protocol()));
  }
  ++stats_.joined;
  reply->set_accepted(true);
  reply->set_frame_id(frame_.sha256().substr(0, 16));
  reply->set_worker_id(req->worker_name() + "#" + std::to_string(stats_.joined));
  worker_index_[reply->worker_id()] = stats_.workers.size();
  stats_.workers.push_back({reply->worker_id()});
  stats_.workers.back().last_call = std::chrono::steady_clock::now();
  reply->set_frame_sha256(frame_.sha256());
  reply->set_frame_bytes(frame_.raw().size());
  reply->set_frame_sent_bytes(frame_.sent_bytes());
  reply->set_chunk_bytes(FrameChunks::kChunkBytes);
  spdlog::debug("worker {} joined ({} threads)", reply->worker_id(), req->threads());
  return grpc::Status::OK;
}

grpc::Status FrameService::FetchFrame(grpc::ServerContext* ctx, const wire::FetchRequest* req,
                                      grpc::ServerWriter<wire::FrameChunk>* out) {
  if (!Authorized(ctx)) {
    std::lock_guard<std::mutex> lock(mu_);
    return Refuse("unauthenticated", grpc::StatusCode::UNAUTHENTICATED, "missing or wrong token");
  }
  auto start = std::chrono::steady_clock::now();
  uint64_t sent = 0;
  grpc::Status status = frame_.Stream(*req, out, &sent);
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::lock_guard<std::mutex> lock(mu_);
  BroadcastStats& b = stats_.broadcast;
  b.fetches += status.ok();
  b.sent_bytes += sent;
  b.raw_bytes += status.ok() ? frame_.raw().size() - req->offset() : 0;
  b.seconds += seconds;
  return status;
}

grpc::Status FrameService::Lease(grpc::ServerContext* ctx, const wire::LeaseRequest* req,
                                 wire::LeaseReply* reply) {
  std::lock_guard<std::mutex> lock(mu_);
  if (!Authorized(ctx)) return Refuse("unauthenticated", grpc::StatusCode::UNAUTHENTICATED, "missing or wrong token");
  WorkerStats* worker = Known(req->worker_id());
  if (!worker)
    return Refuse("unknown_worker", grpc::StatusCode::FAILED_PRECONDITION, "unknown worker: Join first");
  if (worker->blocked)
    return Refuse("blocked", grpc::StatusCode::PERMISSION_DENIED,
                  "dropped from leasing after " + std::to_string(kMaxRejections) + " rejected results");
  if (scheduler_.Done()) {
    reply->set_status(wire::LeaseReply::DONE);
    worker->told_done = true;
    return grpc::Status::OK;
  }
  auto lease = scheduler_.Acquire(req->worker_id(), TileScheduler::Clock::now());
  if (!lease) {
    reply->set_status(wire::LeaseReply::WAIT);
    reply->set_retry_ms(50);
    return grpc::Status::OK;
  }
  const Tile& t = lease->tile;
  reply->set_status(wire::LeaseReply::TILE);
  reply->set_lease_id(lease->id);
  reply->set_lease_seconds(uint32_t(lease_time_.count()));
  wire::TileRect* r = reply->mutable_tile();
  r->set_index(uint32_t(t.index));
  r->set_x0(uint32_t(t.x0)), r->set_y0(uint32_t(t.y0)), r->set_x1(uint32_t(t.x1)), r->set_y1(uint32_t(t.y1));
  return grpc::Status::OK;
}

grpc::Status FrameService::Renew(grpc::ServerContext* ctx, const wire::RenewRequest* req,
                                 wire::RenewReply* reply) {
  std::lock_guard<std::mutex> lock(mu_);
  if (!Authorized(ctx)) return Refuse("unauthenticated", grpc::StatusCode::UNAUTHENTICATED, "missing or wrong token");
  Known(req->worker_id());  // a renewal is a sign of life
  reply->set_held(scheduler_.Renew(req->lease_id(), int(req->tile_index()), req->worker_id(),
                                   TileScheduler::Clock::now()));
  return grpc::Status::OK;
}

grpc::Status FrameService::Submit(grpc::ServerContext* ctx, const wire::TileResult* req,
                                  wire::SubmitReply* reply) {
  std::lock_guard<std::mutex> lock(mu_);
  if (!Authorized(ctx)) return Refuse("unauthenticated", grpc::StatusCode::UNAUTHENTICATED, "missing or wrong token");
  WorkerStats* known = Known(req->worker_id());
  if (!known)
    return Refuse("unknown_worker", grpc::StatusCode::FAILED_PRECONDITION, "unknown worker: Join first");
  WorkerStats& worker = *known;
  // A refused result: nothing of it is kept; its sender is one step
  // nearer the blocklist.
  auto reject_as = [&](const std::string& cause, grpc::StatusCode code, const std::string& why) {
    ++stats_.rejected;
    if (++worker.rejected >= kMaxRejections && !worker.blocked) {
      worker.blocked = true;
      spdlog::warn("worker {} dropped from leasing after {} rejected results", worker.id, kMaxRejections);
    }
    spdlog::warn("tile {} from {}: rejected: {}", req->tile().index(), req->worker_id(), why);
    return Refuse(cause, code, why);
  };
  int index = int(req->tile().index());
  if (index < 0 || size_t(index) >= scheduler_.total())
    return reject_as("wrong_tile", grpc::StatusCode::INVALID_ARGUMENT, "no such tile");
  const Tile& t = scheduler_.tile(index);
  if (int(req->tile().x0()) != t.x0 || int(req->tile().y0()) != t.y0 ||
      int(req->tile().x1()) != t.x1 || int(req->tile().y1()) != t.y1)
    return reject_as("wrong_tile", grpc::StatusCode::INVALID_ARGUMENT, "tile rectangle differs from the frame's");
  size_t n = size_t(t.width()) * t.height();
  if (req->pixels().size() != n * 12)
 return reject_as("wrong_size", grpc::StatusCode::INVALID_ARGUMENT,
                  "expected " + std::to_string(n * 12) + " pixel bytes, got " +
                      std::to_string(req->pixels().size()));
  TileResult result;
  result.tile = t;
  result.pixels.resize(n);
  for (size_t i = 0; i < n; ++i) {
    float v[3];
    std::memcpy(v, req->pixels().data() + 12 * i, 12);
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
      return reject_as("nonfinite", grpc::StatusCode::INVALID_ARGUMENT, "non-finite pixel " + std::to_string(i));
    result.pixels[i] = Color(v[0], v[1], v[2]);
  }
  if (!req->cut_sizes().empty() && req->cut_sizes().size() != n * 4)
    return reject_as("wrong_size", grpc::StatusCode::INVALID_ARGUMENT,
                     "expected 0 or " + std::to_string(n * 4) + " cut-size bytes, got " +
                         std::to_string(req->cut_sizes().size()));
  result.cut_sizes.resize(req->cut_sizes().size() / 4);
  // Methods without cuts send none: memcpy must not see the empty vector's null data.
  if (!result.cut_sizes.empty())
    std::memcpy(result.cut_sizes.data(), req->cut_sizes().data(), req->cut_sizes().size());
  switch (scheduler_.Check(req->lease_id(), index, req->worker_id())) {
    case TileScheduler::Outcome::kUnknown:
      return reject_as("unknown_lease", grpc::StatusCode::FAILED_PRECONDITION, "no such lease");
    case TileScheduler::Outcome::kStale:
      return reject_as("stale_lease", grpc::StatusCode::FAILED_PRECONDITION,
                       "the lease expired and was re-issued");
    case TileScheduler::Outcome::kDuplicate: {
      worker.told_done = scheduler_.Done();
      reply->set_frame_done(worker.told_done);
      // Rendering is deterministic: a second result must equal the first.
      ++stats_.duplicates;
      const Image& image = assembly_->image();
      size_t i = 0;
      for (int y = t.y0; y < t.y1; ++y)
        for (int x = t.x0; x < t.x1; ++x)
          if (!(image.at(x, y) == result.pixels[i++]))
            spdlog::error("tile {}: a duplicate result differs from the accepted one", index);
      reply->set_accepted(false);
      return grpc::Status::OK;
    }
    case TileScheduler::Outcome::kAccepted:
      break;
  }
  const wire::TileCounters& c = req->counters();
  result.counters = RenderCounters{c.camera_samples(), c.rays(),        c.shadow_rays(),
                                   c.nonfinite_samples(), c.cuts(),   c.cut_total(),
                                   c.cut_max(),       c.cuts_at_max(), c.pairs(),
                                   c.sensor_points(), c.pruned_subpaths(),
                                   c.medium_inconsistencies()};
  result.seconds = req->seconds();
  try {
    assembly_->Add(result);  // journalled before it is acknowledged
  } catch (const std::runtime_error& e) {
    // A journal that cannot be written ends the frame: acknowledging tiles
    // that a resume would not find loses them.
    spdlog::error("tile {}: {}", index, e.what());
    failure_ = e.what();
    done_cv_.notify_all();
    return grpc::Status(grpc::StatusCode::INTERNAL, e.what());
  }
  scheduler_.Complete(req->lease_id(), index, req->worker_id(), TileScheduler::Clock::now());
  ++stats_.accepted;
  ++worker.tiles;
  worker.seconds += req->seconds();
  reply->set_accepted(true);
  worker.told_done = scheduler_.Done();
  reply->set_frame_done(worker.told_done);
  if (scheduler_.Done()) done_cv_.notify_all();
  return grpc::Status::OK;
}

bool FrameService::WaitDone(std::chrono::steady_clock::duration timeout) {
  std::unique_lock<std::mutex> lock(mu_);
  return done_cv_.wait_for(lock, timeout, [&] { return scheduler_.Done() || !failure_.empty(); }) &&
         failure_.empty();
}

size_t FrameService::ActiveWorkers(std::chrono::steady_clock::duration window) {
  std::lock_guard<std::mutex> lock(mu_);
  auto since = std::chrono::steady_clock::now() - window;
  size_t n = 0;
  for (const WorkerStats& w : stats_.workers) n += !w.told_done && !w.blocked && w.last_call >= since;
  return n;
}

bool FrameService::AllWorkersToldDone() {
  std::lock_guard<std::mutex> lock(mu_);
  for (const WorkerStats& w : stats_.workers)
    if (!w.told_done && !w.blocked) return false;
  return true;
}

std::string FrameService::failure() {
  std::lock_guard<std::mutex> lock(mu_);
  return failure_;
}

FrameServiceStats FrameService::stats() {
  std::lock_guard<std::mutex> lock(mu_);
  FrameServiceStats s = stats_;
  s.reissued = scheduler_.reissued();
  return s;
}

}  // namespace bdlc
