// The coordinator's side of the wire for one frame: joins, the frame data,
// tile leases and results (proto/bdlc.proto), over a TileScheduler. The
// accepted tiles are assembled into the image.
#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <vector>

#include "coordinator/tile_scheduler.h"
#include "proto/bdlc.grpc.pb.h"
#include "proto/wire_version.h"
#include "renderer/image/image.h"

namespace bdlc {

struct FrameServiceStats {
  size_t joined = 0, accepted = 0, duplicates = 0, rejected = 0, reissued = 0;
  RenderCounters counters;
};

class FrameService final : public wire::Coordinator::Service {
 public:
  FrameService(std::string token, std::string frame_data, int width, int height,
               std::vector<Tile> tiles, std::chrono::seconds lease_time);

  grpc::Status Join(grpc::ServerContext* ctx, const wire::JoinRequest* req,
                    wire::JoinReply* reply) override;
  grpc::Status FetchFrame(grpc::ServerContext* ctx, const wire::FetchRequest* req,
                          grpc::ServerWriter<wire::FrameChunk>* out) override;
  grpc::Status Lease(grpc::ServerContext* ctx, const wire::LeaseRequest* req,
                     wire::LeaseReply* reply) override;
  grpc::Status Renew(grpc::ServerContext* ctx, const wire::RenewRequest* req,
                     wire::RenewReply* reply) override;
  grpc::Status Submit(grpc::ServerContext* ctx, const wire::TileResult* req,
                      wire::SubmitReply* reply) override;

  // Blocks until every tile is finished or `timeout` passes; true when done.
  bool WaitDone(std::chrono::steady_clock::duration timeout);
  Image TakeImage();
  FrameServiceStats stats();

 private:
  bool Authorized(grpc::ServerContext* ctx) const;

  const std::string token_, frame_data_, frame_sha256_;
  const int width_, height_;
  const std::chrono::seconds lease_time_;
  std::mutex mu_;
  std::condition_variable done_cv_;
  TileScheduler scheduler_;
  Image image_;
  FrameServiceStats stats_;
};

}  // namespace bdlc
