// The frame data on the wire, both ends: cut into 1 MiB chunks, each
// compressed with zstd once (on every core) and streamed from any chunk;
// fetched with resumption after a broken stream, decompressed chunk by
// chunk as it arrives, checked against its SHA-256. The coordinator and
// workers that serve their peers stream from the same FrameChunks.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "proto/bdlc.grpc.pb.h"

namespace bdlc {

class FrameChunks {
 public:
  static constexpr uint32_t kChunkBytes = 1u << 20;

  explicit FrameChunks(std::string raw);  // compresses every chunk
  // Chunks as a fetch received them (already compressed); `sha256` checked by the fetch.
  FrameChunks(std::string raw, std::string sha256, std::vector<std::string> zstd);

  const std::string& raw() const { return raw_; }
  const std::string& sha256() const { return sha256_; }
  uint64_t sent_bytes() const { return sent_bytes_; }  // all chunks, compressed
  size_t chunk_count() const { return zstd_.size(); }
  const std::string& chunk(size_t i) const { return zstd_[i]; }  // compressed

  // Streams the chunks from req.offset on. `sent`: compressed bytes written.
  grpc::Status Stream(const wire::FetchRequest& req, grpc::ServerWriter<wire::FrameChunk>* out,
                      uint64_t* sent) const;

 private:
  std::string raw_, sha256_;
  std::vector<std::string> zstd_;  // chunk i: raw bytes [i, i + 1) × kChunkBytes
  uint64_t sent_bytes_ = 0;
};

struct FetchedFrame {
  std::string data;     // the raw frame data; empty on failure
  std::vector<std::string> zstd;  // its chunks as received, to serve peers
  std::string error;    // why it failed
  uint64_t sent_bytes = 0;  // compressed bytes received
};

// Fetches `raw_bytes` bytes of frame data with digest `sha256` from
// `source` (the coordinator or a peer). `authorize` adds the token to each
// call's context. A broken stream resumes at the last whole chunk, up to
// `attempts` times.
FetchedFrame FetchFrameData(wire::Coordinator::Stub& source,
                            const std::function<void(grpc::ClientContext*)>& authorize,
                            const std::string& sha256, uint64_t raw_bytes, int attempts = 5);

}  // namespace bdlc
