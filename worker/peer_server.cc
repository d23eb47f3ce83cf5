#include "worker/peer_server.h"

#include <atomic>
#include <stdexcept>

#include <spdlog/spdlog.h>

#include "proto/bearer_token.h"

namespace bdlc {

class PeerServer::Service final : public wire::Coordinator::Service {
 public:
  Service(std::string token, const FrameChunks& frame) : token_(std::move(token)), frame_(frame) {}

  grpc::Status FetchFrame(grpc::ServerContext* ctx, const wire::FetchRequest* req,
                          grpc::ServerWriter<wire::FrameChunk>* out) override {
    if (!HasBearerToken(*ctx, token_)) return {grpc::StatusCode::UNAUTHENTICATED, "missing or wrong token"};
    uint64_t sent = 0;
    grpc::Status s = frame_.Stream(*req, out, &sent);
    sent_ += sent;
    spdlog::debug("served {} bytes of the frame data to a peer", sent);
    return s;
  }
  std::atomic<uint64_t> sent_{0};

 private:
  const std::string token_;
  const FrameChunks& frame_;
};

PeerServer::PeerServer(const std::string& listen, std::string token, const FrameChunks& frame,
                       const TlsFiles& tls)
    : service_(std::make_unique<Service>(std::move(token), frame)) {
  grpc::ServerBuilder builder;
  int port = 0;
  builder.AddListeningPort(listen, MakeServerCredentials(TlsFiles{{}, tls.cert, tls.key}), &port);
  builder.RegisterService(service_.get());
  server_ = builder.BuildAndStart();
  if (!server_ || port == 0) throw std::runtime_error("cannot listen on " + listen + " for peers");
  address_ = listen.substr(0, listen.rfind(':')) + ":" + std::to_string(port);
}

PeerServer::~PeerServer() {
  if (server_) server_->Shutdown();
}

uint64_t PeerServer::sent_bytes() const { return service_->sent_.load(); }

}  // namespace bdlc
