#include "worker/frame_source.h"

#include <filesystem>
#include <functional>
#include <fstream>
#include <sstream>

#include <spdlog/spdlog.h>

#include "renderer/core/sha256.h"

namespace bdlc {
namespace fs = std::filesystem;
namespace {

fs::path CachePath(const std::string& dir, const std::string& sha) { return fs::path(dir) / "frames" / sha; }

std::string ReadCached(const std::string& dir, const wire::JoinReply& join) {
  if (dir.empty()) return {};
  fs::path p = CachePath(dir, join.frame_sha256());
  std::error_code ec;
  if (fs::file_size(p, ec) != join.frame_bytes() || ec) return {};
  std::ifstream in(p, std::ios::binary);
  std::string data(join.frame_bytes(), '\0');
  if (!in.read(data.data(), std::streamsize(data.size()))) return {};
  if (Sha256Hex(data) != join.frame_sha256()) {
    spdlog::warn("cached frame data {} is corrupt: fetching it again", p.string());
    return {};
  }
  return data;
}

void WriteCached(const std::string& dir, const std::string& sha, const std::string& data) {
  if (dir.empty()) return;
  fs::path p = CachePath(dir, sha);
  std::error_code ec;
  fs::create_directories(p.parent_path(), ec);
  fs::path part = p;
  part += ".part." + std::to_string(getpid());
  {
    std::ofstream out(part, std::ios::binary);
    out.write(data.data(), std::streamsize(data.size()));
    if (!out) {
      spdlog::warn("cannot cache the frame data in {}", p.parent_path().string());
      fs::remove(part, ec);
      return;
    }
  }
  fs::rename(part, p, ec);
}

}  // namespace

ObtainedFrame ObtainFrame(const FrameSources& s, const wire::JoinReply& join) {
  ObtainedFrame o;
  if (std::string data = ReadCached(s.cache_dir, join); !data.empty()) {
    o.chunks = std::make_unique<FrameChunks>(std::move(data));
    o.from = "cache";
    return o;
  }
  auto fetch = [&](wire::Coordinator::Stub* stub, const std::string& what) {
    spdlog::debug("fetching the frame data from {}", what);
    FetchedFrame f = FetchFrameData(*stub, s.authorize, join.frame_sha256(), join.frame_bytes());
    o.received_bytes += f.sent_bytes;
    if (f.data.empty()) {
      o.error += (o.error.empty() ? "" : "; ") + what + ": " + f.error;
      return false;
    }
    o.chunks = std::make_unique<FrameChunks>(std::move(f.data), join.frame_sha256(), std::move(f.zstd));
    o.cache_writer = std::thread(WriteCached, s.cache_dir, join.frame_sha256(), std::cref(o.chunks->raw()));
    o.from = what;
    return true;
  };
  if (s.peer && fetch(s.peer, "peer " + s.peer_address)) return o;
  if (s.peer) spdlog::warn("frame data from peer {} failed ({}): asking the coordinator", s.peer_address, o.error);
  fetch(s.coordinator, "coordinator " + s.coordinator_address);
  return o;
}

}  // namespace bdlc
