// Where a worker's frame data comes from, first that answers: its disk
// cache (DIR/frames/<sha256>: a restarted worker does not download
// again), a peer that holds it (--peer), the coordinator.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <thread>

#include "proto/bdlc.grpc.pb.h"
#include "proto/frame_transfer.h"

namespace bdlc {

struct FrameSources {
  std::string cache_dir;  // empty: no cache
  wire::Coordinator::Stub* coordinator = nullptr;
  std::string coordinator_address;
  wire::Coordinator::Stub* peer = nullptr;  // optional
  std::string peer_address;
  std::function<void(grpc::ClientContext*)> authorize;
};

struct ObtainedFrame {
  std::unique_ptr<FrameChunks> chunks;  // null on failure
  // Writing a download to the cache, off the path to the first tile: join
  // it before `chunks` goes.
  std::thread cache_writer;
  std::string from;                     // "cache", "peer ADDR", "coordinator ADDR"
  std::string error;                    // why every source failed
  uint64_t received_bytes = 0;          // over the wire
};

// The frame data `join` names, checked against its SHA-256. A download is
// written to the cache (whole, then renamed) for the next start, by
// `cache_writer`.
ObtainedFrame ObtainFrame(const FrameSources& sources, const wire::JoinReply& join);

}  // namespace bdlc
