// The coordinator's side of the wire for one frame: joins, the frame data,
// tile leases and results (proto/bdlc.proto), over a TileScheduler. The
// accepted tiles go to a FrameAssembly (and so to its journal) before they
// are acknowledged.
#pragma once

#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "coordinator/frame_assembly.h"
#include "coordinator/tile_scheduler.h"
#include "proto/bdlc.grpc.pb.h"
#include "proto/frame_transfer.h"
#include "proto/wire_version.h"

namespace bdlc {

// One joined worker, as the stats report it.
struct WorkerStats {
  std::string id;
  size_t tiles = 0;         // results accepted
  double seconds = 0;       // rendering them, as the worker measured
  size_t rejected = 0;      // results refused
  bool blocked = false;     // dropped from leasing after kMaxRejections
  bool told_done = false;   // heard that the frame is done
  std::chrono::steady_clock::time_point last_call;  // its latest lease, renewal or result
};

// The frame data's broadcast from this coordinator (peers' is not counted).
struct BroadcastStats {
  size_t fetches = 0;        // FetchFrame streams finished
  uint64_t raw_bytes = 0;    // frame data delivered, uncompressed
  uint64_t sent_bytes = 0;   // what went over the wire
  double seconds = 0;        // summed over the streams
};

struct FrameServiceStats {
  size_t joined = 0, accepted = 0, duplicates = 0, rejected = 0, reissued = 0;
  BroadcastStats broadcast;
  std::map<std::string, size_t> rejected_by;  // cause → calls refused
  std::vector<WorkerStats> workers;           // in joining order
};

// A worker whose results are refused this often gets no more leases
// (Flamenco's blocklist): a broken build or machine cannot churn forever.
inline constexpr size_t kMaxRejections = 3;

class FrameService final : public wire::Coordinator::Service {
 public:
  // Leases the tiles `assembly` is missing; `assembly` must outlive the
  // service and is only touched under its lock (see Locked).
  FrameService(std::string token, const FrameChunks& frame, FrameAssembly* assembly,
               std::chrono::seconds lease_time);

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
  // Runs `f(assembly)` under the service's lock (for progress and previews).
  template <typename F>
  auto Locked(F f) {
    std::lock_guard<std::mutex> lock(mu_);
    return f(static_cast<const FrameAssembly&>(*assembly_));
  }
  // Workers that called within `window` and have not heard the frame is done.
  size_t ActiveWorkers(std::chrono::steady_clock::duration window);
  FrameServiceStats stats();
  // Whether every joined worker that may still lease has heard that the
  // frame is done (so stopping the server now strands none of them).
  bool AllWorkersToldDone();
  // Why the frame cannot finish (a tile could not be journalled); empty
  // while it can.
  std::string failure();

 private:
  bool Authorized(grpc::ServerContext* ctx) const;
  // The joined worker `id`, its last call now; null if it never joined. Holds mu_.
  WorkerStats* Known(const std::string& id);
  // Counts a refused call under `cause` and makes its status. Holds mu_.
  grpc::Status Refuse(const std::string& cause, grpc::StatusCode code, const std::string& why);

  const std::string token_;
  const FrameChunks& frame_;
  const std::chrono::seconds lease_time_;
  std::mutex mu_;
  std::condition_variable done_cv_;
  FrameAssembly* assembly_;
  TileScheduler scheduler_;
  FrameServiceStats stats_;
  std::map<std::string, size_t> worker_index_;  // id → stats_.workers
  std::string failure_;
};

}  // namespace bdlc
