// Renders a whole image on this machine's threads, tile by tile.
#pragma once

#include <functional>

#include "renderer/image/image.h"
#include "renderer/render/tile.h"

namespace bdlc {

struct ImageRenderStats {
  RenderCounters counters;
  size_t tiles = 0;
  double seconds = 0;  // wall clock
};

// Called after each finished tile (from the thread that finished it, under a
// lock): tiles done, total tiles, counters so far.
using TileProgress = std::function<void(size_t done, size_t total, const RenderCounters&)>;

// `threads` = 0 uses every hardware thread. The image is identical for any
// thread count: each pixel depends only on its own seeds.
Image RenderImage(const Integrator& integrator, int width, int height, int tile_size, int threads,
                  ImageRenderStats* stats, const TileProgress& progress = {});

}  // namespace bdlc
