// The frame data's transfer over a real gRPC socket: compressed chunks come
// back as the same bytes; a stream broken after two chunks resumes at the
// third, not from the start; a corrupted chunk or an unknown digest fails
// with the reason.
#include "proto/frame_transfer.h"

#include <atomic>
#include <mutex>
#include <random>

#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

namespace bdlc {
namespace {

// Streams `frame`'s chunks itself: its first stream breaks after
// `break_after` chunks (-1: never); `corrupt` flips a byte of chunk 1.
class Source final : public wire::Coordinator::Service {
 public:
  Source(const FrameChunks& frame, int break_after, bool corrupt)
      : frame_(frame), break_after_(break_after), corrupt_(corrupt) {}

  grpc::Status FetchFrame(grpc::ServerContext*, const wire::FetchRequest* req,
                          grpc::ServerWriter<wire::FrameChunk>* out) override {
    bool first;
    {
      std::lock_guard<std::mutex> lock(mu_);
      offsets_.push_back(req->offset());
      first = offsets_.size() == 1;
    }
    if (req->frame_sha256() != frame_.sha256()) return {grpc::StatusCode::NOT_FOUND, "unknown frame"};
    int written = 0;
    for (size_t i = req->offset() / FrameChunks::kChunkBytes; i < frame_.chunk_count(); ++i) {
      if (first && written == break_after_) return {grpc::StatusCode::UNAVAILABLE, "connection lost"};
      wire::FrameChunk c;
      c.set_offset(i * FrameChunks::kChunkBytes);
      c.set_raw_size(uint32_t(std::min<size_t>(FrameChunks::kChunkBytes, frame_.raw().size() - c.offset())));
      c.set_zstd(frame_.chunk(i));
      if (corrupt_ && i == 1) (*c.mutable_zstd())[c.zstd().size() / 2] ^= 0x5a;
      out->Write(c);
      ++written;
    }
    return grpc::Status::OK;
  }
  std::vector<uint64_t> offsets() {
    std::lock_guard<std::mutex> lock(mu_);
    return offsets_;
  }

 private:
  const FrameChunks& frame_;
  int break_after_;
  bool corrupt_;
  std::mutex mu_;
  std::vector<uint64_t> offsets_;
};

// 3.5 MiB that compress (repeated words with random digits).
std::string Data() {
  std::mt19937 rng(2);
  std::string s;
  while (s.size() < 3 * FrameChunks::kChunkBytes + FrameChunks::kChunkBytes / 2)
    s += "vpl " + std::to_string(rng() % 1000) + " ";
  return s;
}

struct Served {
  std::unique_ptr<Source> source;
  std::unique_ptr<grpc::Server> server;
  std::unique_ptr<wire::Coordinator::Stub> stub;
};
Served Serve(const FrameChunks& frame, int break_after, bool corrupt) {
  Served s;
  s.source = std::make_unique<Source>(frame, break_after, corrupt);
  grpc::ServerBuilder b;
  int port = 0;
  b.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port);
  b.RegisterService(s.source.get());
  s.server = b.BuildAndStart();
  s.stub = wire::Coordinator::NewStub(
      grpc::CreateChannel("127.0.0.1:" + std::to_string(port), grpc::InsecureChannelCredentials()));
  return s;
}

const auto kNoToken = [](grpc::ClientContext*) {};

TEST(FrameTransfer, ChunksComeBackAsTheSameBytes) {
  FrameChunks frame(Data());
  ASSERT_EQ(frame.chunk_count(), 4u);
  EXPECT_LT(frame.sent_bytes(), frame.raw().size() / 2) << "compressed";
  Served s = Serve(frame, -1, false);
  FetchedFrame f = FetchFrameData(*s.stub, kNoToken, frame.sha256(), frame.raw().size());
  ASSERT_TRUE(f.error.empty()) << f.error;
  EXPECT_EQ(f.data, frame.raw());
  EXPECT_EQ(f.sent_bytes, frame.sent_bytes());
  ASSERT_EQ(f.zstd.size(), 4u);
  EXPECT_EQ(f.zstd[3], frame.chunk(3)) << "kept as received, to serve peers";
  s.server->Shutdown();
}

TEST(FrameTransfer, ABrokenStreamResumesAtTheNextChunk) {
  FrameChunks frame(Data());
  Served s = Serve(frame, 2, false);
  FetchedFrame f = FetchFrameData(*s.stub, kNoToken, frame.sha256(), frame.raw().size());
  ASSERT_TRUE(f.error.empty()) << f.error;
  EXPECT_EQ(f.data, frame.raw());
  EXPECT_EQ(s.source->offsets(), (std::vector<uint64_t>{0, 2 * FrameChunks::kChunkBytes}))
      << "the second request starts after the two chunks received";
  EXPECT_EQ(f.sent_bytes, frame.sent_bytes()) << "nothing received twice";
  s.server->Shutdown();
}

TEST(FrameTransfer, ACorruptChunkOrAnUnknownFrameFailsWithTheReason) {
  FrameChunks frame(Data());
  {
    Served s = Serve(frame, -1, true);
    FetchedFrame f = FetchFrameData(*s.stub, kNoToken, frame.sha256(), frame.raw().size(), 2);
    EXPECT_TRUE(f.data.empty());
    EXPECT_FALSE(f.error.empty());
    s.server->Shutdown();
  }
  {
    Served s = Serve(frame, -1, false);
    FetchedFrame f = FetchFrameData(*s.stub, kNoToken, std::string(64, '0'), frame.raw().size());
    EXPECT_TRUE(f.data.empty());
    EXPECT_NE(f.error.find("unknown frame"), std::string::npos) << f.error;
    EXPECT_EQ(s.source->offsets().size(), 1u) << "NOT_FOUND is not retried";
    s.server->Shutdown();
  }
}

}  // namespace
}  // namespace bdlc
