// Serving a frame over the wire: the coordinator's gRPC server (the frame
// service and grpc.health.v1) on an address, until every tile the
// assembly is missing has come back — from workers this process starts
// (`bdlc render --workers N`) or from workers elsewhere (`bdlc coordinator`).
#pragma once

#include <functional>
#include <string>

#include "coordinator/frame_assembly.h"
#include "coordinator/frame_service.h"
#include "proto/tls.h"

namespace bdlc {

struct ServeOptions {
  std::string listen = "127.0.0.1:0";  // HOST:PORT; port 0 picks a free one
  std::string token;                   // every call must carry it
  TlsFiles tls;                        // none: plaintext
  std::string token_file;              // where local workers read it
  int local_workers = 0;               // bdlc-worker processes to start on loopback
  int threads = 0;                     // each local worker's (0: all)
  // How long a worker holds a tile without renewing it (it renews every
  // third of that while rendering): a dead or hung worker's tile is leased
  // again that long after its last renewal.
  int lease_seconds = 30;
  std::string cache_dir;               // local workers' scene cache
  std::string address_file;            // if set: HOST:PORT listened on is written there
  // Called every 200 ms with the assembly (under the service's lock) and
  // the workers heard from within the lease time.
  std::function<void(const FrameAssembly&, size_t active_workers)> progress;
  // Polled as often: true stops serving (Interrupted is thrown).
  std::function<bool()> interrupted;
};

struct ServedFrame {
  FrameServiceStats stats;
  int workers_ok = 0;   // local workers that exited 0
  double seconds = 0;   // from the server's start to the last tile
  uint64_t frame_bytes = 0, frame_sent_bytes = 0;  // the frame data, raw and compressed
  double compress_seconds = 0;
};

// Thrown by ServeFrame when `interrupted` said so: every accepted tile is
// in the assembly (and its journal).
struct Interrupted : std::runtime_error {
  Interrupted() : std::runtime_error("interrupted") {}
};

// Returns when the assembly is complete. Throws InputError when the address
// cannot be listened on, runtime_error when local workers all exited early
// or a tile could not be journalled.
ServedFrame ServeFrame(std::string frame_data, FrameAssembly* assembly, const ServeOptions& options);

// 256 bits from the system's entropy source, as hex.
std::string RandomToken();

// Whether HOST:PORT names this machine's loopback only.
bool IsLoopbackAddress(const std::string& address);

}  // namespace bdlc
