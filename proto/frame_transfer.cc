#include "proto/frame_transfer.h"

#include <zstd.h>

#include <algorithm>
#include <thread>

#include "renderer/core/sha256.h"

namespace bdlc {
namespace {

// zstd's fastest regular level: twice level 3's speed (zstd -b on this
// machine) for 6 % more bytes (paper settings: 212.8 MB to 52.2 MB, level 3
// 49.1 MB); compression is on the path to every worker's first tile.
constexpr int kLevel = 1;

}  // namespace

FrameChunks::FrameChunks(std::string raw) : raw_(std::move(raw)), sha256_(Sha256Hex(raw_)) {
  size_t n = (raw_.size() + kChunkBytes - 1) / kChunkBytes;
  zstd_.resize(n);
  unsigned threads = std::max(1u, std::min<unsigned>(std::thread::hardware_concurrency(), unsigned(n)));
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      ZSTD_CCtx* ctx = ZSTD_createCCtx();
      for (size_t i = t; i < n; i += threads) {
        size_t begin = i * kChunkBytes, len = std::min<size_t>(kChunkBytes, raw_.size() - begin);
        std::string& z = zstd_[i];
        z.resize(ZSTD_compressBound(len));
        size_t got = ZSTD_compressCCtx(ctx, z.data(), z.size(), raw_.data() + begin, len, kLevel);
        if (ZSTD_isError(got)) got = 0;  // cannot happen with a bound-sized buffer
        z.resize(got);
      }
      ZSTD_freeCCtx(ctx);
    });
  for (std::thread& t : pool) t.join();
  for (const std::string& z : zstd_) sent_bytes_ += z.size();
}

FrameChunks::FrameChunks(std::string raw, std::string sha256, std::vector<std::string> zstd)
    : raw_(std::move(raw)), sha256_(std::move(sha256)), zstd_(std::move(zstd)) {
  for (const std::string& z : zstd_) sent_bytes_ += z.size();
}

grpc::Status FrameChunks::Stream(const wire::FetchRequest& req, grpc::ServerWriter<wire::FrameChunk>* out,
                                 uint64_t* sent) const {
  if (req.frame_sha256() != sha256_) return {grpc::StatusCode::NOT_FOUND, "no frame data with that SHA-256"};
  if (req.offset() % kChunkBytes != 0 || req.offset() > raw_.size())
    return {grpc::StatusCode::OUT_OF_RANGE, "the offset is not a chunk of the frame data"};
  for (size_t i = req.offset() / kChunkBytes; i < zstd_.size(); ++i) {
    wire::FrameChunk c;
    c.set_offset(uint64_t(i) * kChunkBytes);
    c.set_raw_size(uint32_t(std::min<size_t>(kChunkBytes, raw_.size() - i * kChunkBytes)));
    c.set_zstd(zstd_[i]);
    if (!out->Write(c)) return {grpc::StatusCode::CANCELLED, "the receiver went away"};
    *sent += zstd_[i].size();
  }
  return grpc::Status::OK;
}

FetchedFrame FetchFrameData(wire::Coordinator::Stub& source,
                            const std::function<void(grpc::ClientContext*)>& authorize,
                            const std::string& sha256, uint64_t raw_bytes, int attempts) {
  FetchedFrame f;
  f.data.resize(raw_bytes);
  uint64_t have = 0;  // raw bytes received, a whole number of chunks
  std::string last_error = "no answer";
  ZSTD_DCtx* ctx = ZSTD_createDCtx();
  for (int attempt = 0; attempt < attempts && have < raw_bytes; ++attempt) {
    grpc::ClientContext c;
    authorize(&c);
    wire::FetchRequest req;
    req.set_frame_sha256(sha256);
    req.set_offset(have);
    auto reader = source.FetchFrame(&c, req);
    wire::FrameChunk chunk;
    bool bad = false;
    while (!bad && reader->Read(&chunk)) {
      if (chunk.offset() != have || chunk.raw_size() > raw_bytes - have) {
        last_error = "a chunk out of order";
        bad = true;
        break;
      }
      size_t got = ZSTD_decompressDCtx(ctx, f.data.data() + have, chunk.raw_size(), chunk.zstd().data(),
                                       chunk.zstd().size());
      if (ZSTD_isError(got) || got != chunk.raw_size()) {
        last_error = "a chunk that does not decompress";
        bad = true;
        break;
      }
      have += got;
      f.sent_bytes += chunk.zstd().size();
      f.zstd.push_back(std::move(*chunk.mutable_zstd()));
    }
    if (bad) c.TryCancel();
    grpc::Status s = reader->Finish();
    if (!s.ok() && !bad) last_error = s.error_message();
    if (s.error_code() == grpc::StatusCode::NOT_FOUND || s.error_code() == grpc::StatusCode::UNAUTHENTICATED ||
        s.error_code() == grpc::StatusCode::UNIMPLEMENTED)
      break;  // asking again will not help
  }
  ZSTD_freeDCtx(ctx);
  if (have != raw_bytes) {
    f.error = "received " + std::to_string(have) + " of " + std::to_string(raw_bytes) + " bytes: " + last_error;
    f.data.clear();
    f.zstd.clear();
  } else if (Sha256Hex(f.data) != sha256) {
    f.error = "the frame data's SHA-256 differs";
    f.data.clear();
    f.zstd.clear();
  }
  return f;
}

}  // namespace bdlc
