// A worker serving the frame data it holds to other workers
// (`bdlc-worker --serve-peers ADDR`), so the coordinator's egress need not
// grow as N × the frame data: FetchFrame only, with the frame's token.
#pragma once

#include <memory>
#include <string>

#include <grpcpp/grpcpp.h>

#include "proto/frame_transfer.h"
#include "proto/tls.h"

namespace bdlc {

class PeerServer {
 public:
  // Listens on `listen` (HOST:PORT, port 0: any); throws runtime_error when it cannot.
  // TLS when `tls` has a certificate and key.
  PeerServer(const std::string& listen, std::string token, const FrameChunks& frame, const TlsFiles& tls);
  ~PeerServer();
  const std::string& address() const { return address_; }
  uint64_t sent_bytes() const;

 private:
  class Service;
  std::unique_ptr<Service> service_;
  std::unique_ptr<grpc::Server> server_;
  std::string address_;
};

}  // namespace bdlc
