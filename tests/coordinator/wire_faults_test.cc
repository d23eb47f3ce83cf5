// A real `bdlc coordinator` on a real socket, sent what a broken, outdated
// or hostile client sends: no token, a wrong token, another build, a
// lease it does not hold, a wrong-sized, misplaced or NaN tile, a 100 MB
// message, garbage bytes. Each is refused with a gRPC status and counted;
// the coordinator keeps serving, a worker that keeps failing is dropped
// from leasing, and a real worker then finishes the frame with the
// in-process image.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <future>
#include <limits>
#include <random>
#include <thread>

#include <grpcpp/generic/generic_stub.h>
#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "proto/bdlc.grpc.pb.h"
#include "proto/wire_version.h"
#include "renderer/image/image_io.h"
#include "tests/support/bdlc_process.h"

namespace bdlc {
namespace {
namespace fs = std::filesystem;
using namespace std::chrono_literals;
using grpc::StatusCode;

constexpr const char* kFrame = "--method pt --spp 4 --res 32x32 --set tile_size=16 --seed 9";

std::string WriteToken(const fs::path& dir, const std::string& name, const std::string& token) {
  fs::path p = dir / name;
  std::ofstream(p) << token << "\n";
  fs::permissions(p, fs::perms::owner_read | fs::perms::owner_write, fs::perm_options::replace);
  return p.string();
}

class WireFaults : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::TempDir("wire_faults");
    token_file_ = WriteToken(dir_, "token", "secret-token");
    coordinator_ = test::Spawn(std::string(BDLC_BINARY) + " coordinator " + kFrame +
                               " --listen 127.0.0.1:0 --lease-seconds 2 --log-level error --address-file " +
                               (dir_ / "address").string() + " --token-file " + token_file_ + " -o " +
                               (dir_ / "out.exr").string() + " --stats " + (dir_ / "stats.json").string());
    ASSERT_GT(coordinator_, 0);
    address_ = test::WaitForLine((dir_ / "address").string());
    ASSERT_FALSE(address_.empty()) << "the coordinator never listened";
    grpc::ChannelArguments args;
    args.SetMaxSendMessageSize(-1);  // so the 100 MB message reaches the server
    stub_ = wire::Coordinator::NewStub(
        grpc::CreateCustomChannel(address_, grpc::InsecureChannelCredentials(), args));
  }
  void TearDown() override {
    if (coordinator_ > 0 && kill(coordinator_, 0) == 0) {
      kill(coordinator_, SIGKILL);
      test::WaitExit(coordinator_);
    }
    fs::remove_all(dir_);
  }

  std::unique_ptr<grpc::ClientContext> Context(const std::string& token = "secret-token") {
    auto c = std::make_unique<grpc::ClientContext>();
    if (!token.empty()) c->AddMetadata("authorization", "Bearer " + token);
    c->set_deadline(std::chrono::system_clock::now() + 20s);
    return c;
  }
  grpc::Status Join(const std::string& token, const std::string& version, wire::JoinReply* reply) {
    wire::JoinRequest req;
    req.mutable_build()->set_version(version);
    req.mutable_build()->set_protocol(kWireProtocol);
    req.set_worker_name("probe");
    return stub_->Join(Context(token).get(), req, reply);
  }
  std::string JoinOk() {
    wire::JoinReply r;
    EXPECT_TRUE(Join("secret-token", kBuildVersion, &r).ok());
    return r.worker_id();
  }
  grpc::Status Submit(const std::string& worker, uint64_t lease, const wire::TileRect& tile,
                      std::string pixels, std::string cut_sizes = "") {
    wire::TileResult req;
    req.set_worker_id(worker);
    req.set_lease_id(lease);
    *req.mutable_tile() = tile;
    req.set_pixels(std::move(pixels));
    req.set_cut_sizes(std::move(cut_sizes));
    wire::SubmitReply reply;
    return stub_->Submit(Context().get(), req, &reply);
  }
  static std::string Pixels(size_t n, float value = 0.5f) {
    std::string p(n * 12, '\0');
    for (size_t i = 0; i < n * 3; ++i) std::memcpy(p.data() + 4 * i, &value, 4);
    return p;
  }

  fs::path dir_;
  std::string token_file_, address_;
  pid_t coordinator_ = -1;
  std::unique_ptr<wire::Coordinator::Stub> stub_;
};

TEST_F(WireFaults, EveryBadRequestIsRefusedAndTheFrameStillComesOutRight) {
  wire::JoinReply join;
  EXPECT_EQ(Join("", kBuildVersion, &join).error_code(), StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(Join("wrong-token", kBuildVersion, &join).error_code(), StatusCode::UNAUTHENTICATED);
  grpc::Status other = Join("secret-token", "0.0.0-other", &join);
  EXPECT_EQ(other.error_code(), StatusCode::FAILED_PRECONDITION);
  EXPECT_NE(other.error_message().find("the worker is bdlc 0.0.0-other"), std::string::npos)
      << other.error_message();

  {  // the frame data: only by its digest, never past its end
    wire::FetchRequest req;
    req.set_frame_sha256("0000");
    auto ctx = Context();
    auto reader = stub_->FetchFrame(ctx.get(), req);
    wire::FrameChunk c;
    while (reader->Read(&c)) {
    }
    EXPECT_EQ(reader->Finish().error_code(), StatusCode::NOT_FOUND);
  }

  wire::LeaseRequest lease_req;
  lease_req.set_worker_id("never-joined");
  wire::LeaseReply lease;
  EXPECT_EQ(stub_->Lease(Context().get(), lease_req, &lease).error_code(), StatusCode::FAILED_PRECONDITION);

  // A tile without a lease, by a joined worker.
  std::string w1 = JoinOk();
  wire::TileRect t0;
  t0.set_index(0), t0.set_x0(0), t0.set_y0(0), t0.set_x1(16), t0.set_y1(16);
  EXPECT_EQ(Submit(w1, 999, t0, Pixels(256)).error_code(), StatusCode::FAILED_PRECONDITION);
  // Cut sizes, when sent, are 4 bytes a pixel.
  grpc::Status cuts = Submit(w1, 999, t0, Pixels(256), std::string(4 * 256 - 1, '\0'));
  EXPECT_EQ(cuts.error_code(), StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(cuts.error_message().find("cut-size bytes"), std::string::npos) << cuts.error_message();

  // A leased tile sent wrong three ways: the worker is then dropped.
  std::string w2 = JoinOk();
  lease_req.set_worker_id(w2);
  ASSERT_TRUE(stub_->Lease(Context().get(), lease_req, &lease).ok());
  ASSERT_EQ(lease.status(), wire::LeaseReply::TILE);
  EXPECT_EQ(Submit(w2, lease.lease_id(), lease.tile(), Pixels(255)).error_code(), StatusCode::INVALID_ARGUMENT);
  std::string nan = Pixels(256);
  float q = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(nan.data() + 12 * 17 + 4, &q, 4);
  EXPECT_EQ(Submit(w2, lease.lease_id(), lease.tile(), nan).error_code(), StatusCode::INVALID_ARGUMENT);
  wire::TileRect moved = lease.tile();
  moved.set_x0(moved.x0() + 1);
  EXPECT_EQ(Submit(w2, lease.lease_id(), moved, Pixels(256)).error_code(), StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(stub_->Lease(Context().get(), lease_req, &lease).error_code(), StatusCode::PERMISSION_DENIED)
      << "three rejected results: no more leases";

  // 100 MB in one message: gRPC's 4 MB limit refuses it before any of it is read.
  EXPECT_EQ(Submit(w1, 1, t0, std::string(100u << 20, 'x')).error_code(), StatusCode::RESOURCE_EXHAUSTED);

  {  // garbage bytes on the port
    int fd = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(uint16_t(std::stoi(address_.substr(address_.rfind(':') + 1))));
    inet_pton(AF_INET, "127.0.0.1", &addr.sin_addr);
    ASSERT_EQ(connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
    std::mt19937 rng(1);
    std::string junk = "GET / HTTP/1.1\r\nHost: x\r\n\r\n";
    for (int i = 0; i < 65536; ++i) junk += char(rng());
    EXPECT_GT(write(fd, junk.data(), junk.size()), 0);
    close(fd);
  }
  EXPECT_FALSE(JoinOk().empty()) << "still serving after the garbage";

  // A real worker finishes the frame (w2's tile comes back when its lease lapses).
  test::CommandResult worker = test::Run(test::WorkerBinary() + " --coordinator " +
                                          address_ + " --token-file " + token_file_ + " --threads 1");
  EXPECT_EQ(worker.exit_code, 0) << worker.output;
  EXPECT_EQ(test::WaitExit(coordinator_), 0);
  coordinator_ = -1;

  std::ifstream in(dir_ / "stats.json");
  nlohmann::json j = nlohmann::json::parse(in);
  const nlohmann::json& by = j["results"]["rejected_by"];
  EXPECT_EQ(by["unauthenticated"], 2) << by.dump();
  EXPECT_EQ(by["build"], 1) << by.dump();
  EXPECT_EQ(by["unknown_worker"], 1) << by.dump();
  EXPECT_EQ(by["unknown_lease"], 1) << by.dump();
  EXPECT_EQ(by["wrong_size"], 2) << by.dump();
  EXPECT_EQ(by["nonfinite"], 1) << by.dump();
  EXPECT_EQ(by["wrong_tile"], 1) << by.dump();
  EXPECT_EQ(by["blocked"], 1) << by.dump();
  EXPECT_EQ(j["results"]["accepted"], 4);
  EXPECT_GE(j["tiles"]["requeued"], 1) << "the blocked worker's tile";

  test::CommandResult ref = test::Bdlc(std::string("render ") + kFrame + " --log-level error -o " +
                                       (dir_ / "ref.exr").string());
  ASSERT_EQ(ref.exit_code, 0) << ref.output;
  Image a = ReadExr((dir_ / "out.exr").string()), b = ReadExr((dir_ / "ref.exr").string());
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  for (size_t i = 0; i < a.pixels.size(); ++i) ASSERT_EQ(a.pixels[i], b.pixels[i]) << "pixel " << i;
}

TEST_F(WireFaults, TheStandardHealthServiceSaysServing) {
  // grpc.health.v1.Health/Check by name, without its generated stubs: the
  // request (service "") is empty, the answer {status: SERVING} is 08 01.
  grpc::GenericStub health(grpc::CreateChannel(address_, grpc::InsecureChannelCredentials()));
  grpc::Slice nothing("");
  grpc::ByteBuffer request(&nothing, 1), response;
  std::promise<grpc::Status> done;
  grpc::ClientContext ctx;
  ctx.set_deadline(std::chrono::system_clock::now() + 20s);
  health.UnaryCall(&ctx, "/grpc.health.v1.Health/Check", grpc::StubOptions(), &request, &response,
                   [&](grpc::Status s) { done.set_value(s); });
  grpc::Status status = done.get_future().get();
  ASSERT_TRUE(status.ok()) << status.error_message();
  std::vector<grpc::Slice> slices;
  ASSERT_TRUE(response.Dump(&slices).ok());
  std::string bytes;
  for (const grpc::Slice& sl : slices) bytes.append(reinterpret_cast<const char*>(sl.begin()), sl.size());
  EXPECT_EQ(bytes, std::string("\x08\x01", 2)) << "SERVING";
}

TEST(WorkerStart, AWrongTokenEndsTheWorkerAtOnceWithTheReason) {
  fs::path dir = test::TempDir("worker_token");
  std::string good = WriteToken(dir, "good", "right"), bad = WriteToken(dir, "bad", "wrong");
  pid_t c = test::Spawn(std::string(BDLC_BINARY) + " coordinator " + kFrame +
                        " --listen 127.0.0.1:0 --log-level error --address-file " + (dir / "address").string() +
                        " --token-file " + good + " -o " + (dir / "out.exr").string());
  std::string address = test::WaitForLine((dir / "address").string());
  test::CommandResult w = test::Run(test::WorkerBinary() + " --coordinator " + address +
                                     " --token-file " + bad);
  EXPECT_EQ(w.exit_code, 1) << w.output;
  EXPECT_NE(w.output.find("missing or wrong token"), std::string::npos) << w.output;
  kill(c, SIGTERM);
  EXPECT_EQ(test::WaitExit(c), 75) << "a clean stop on SIGTERM";
  fs::remove_all(dir);
}

TEST(WorkerStart, AnUnreachableCoordinatorEndsTheWorkerWithinItsGiveUpTime) {
  fs::path dir = test::TempDir("worker_unreachable");
  std::string token = WriteToken(dir, "token", "t");
  auto start = std::chrono::steady_clock::now();
  test::CommandResult w = test::Run(test::WorkerBinary() +
                                     " --coordinator 127.0.0.1:1 --give-up 2 --token-file " + token);
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(w.exit_code, 1) << w.output;
  EXPECT_NE(w.output.find("127.0.0.1:1"), std::string::npos) << w.output;
  EXPECT_LT(seconds, 20) << "retried with backoff for --give-up 2 seconds, then gave up";
  fs::remove_all(dir);
}

TEST(CoordinatorStart, RefusesToListenBeyondLoopbackWithoutAToken) {
  test::CommandResult r = test::Bdlc(std::string("coordinator ") + kFrame + " --listen 0.0.0.0:0");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("needs --token-file"), std::string::npos) << r.output;
}

TEST(CoordinatorStart, RefusesATokenFileOthersCanRead) {
  fs::path dir = test::TempDir("token_mode");
  fs::path t = dir / "token";
  std::ofstream(t) << "x\n";
  fs::permissions(t, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read,
                  fs::perm_options::replace);
  test::CommandResult r = test::Bdlc(std::string("coordinator ") + kFrame + " --token-file " + t.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("chmod 600"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace bdlc
