// `bdlc render --workers N`: the frame rendered by N bdlc-worker processes
// on loopback, through the real wire (gRPC over a socket), with a fresh
// random token. The image is the in-process render's, bit for bit.
#pragma once

#include <string>

#include "coordinator/frame_service.h"
#include "renderer/image/image.h"

namespace bdlc {

struct DistributedRender {
  Image image;
  FrameServiceStats stats;
  size_t tiles = 0;
  int workers_ok = 0;       // workers that exited 0
  double seconds = 0;       // from the server's start to the last tile
};

// `frame_data`: SerializeFrameData of the prepared frame; `threads`: each
// worker's threads (0: all).
// `lease_seconds`: how long a worker holds a tile without renewing it (it
// renews every third of that while rendering): a dead or hung worker's
// tile is leased again that long after its last renewal.
DistributedRender RenderWithLocalWorkers(const std::string& frame_data, int width, int height,
                                         int tile_size, int workers, int threads,
                                         int lease_seconds = 30);

}  // namespace bdlc
