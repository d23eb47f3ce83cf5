// Renders tiles, or a whole image, on this machine's threads.
#pragma once

#include <functional>
#include <vector>

#include "renderer/image/image.h"
#include "renderer/render/tile.h"

namespace bdlc {

struct ImageRenderStats {
  RenderCounters counters;
  size_t tiles = 0;
  double seconds = 0;  // wall clock
};

// Called with each finished tile, from the thread that rendered it, one
// call at a time.
using TileDone = std::function<void(TileResult&& result)>;

// Renders `tiles` in any order on `threads` threads (0: every hardware
// thread).
void RenderTiles(const Integrator& integrator, const std::vector<Tile>& tiles, int threads,
                 const TileDone& done);

// Called after each finished tile, as TileDone is: tiles done, total
// tiles, counters so far.
using TileProgress = std::function<void(size_t done, size_t total, const RenderCounters&)>;

// The image is identical for any thread count: each pixel depends only on
// its own seeds.
Image RenderImage(const Integrator& integrator, int width, int height, int tile_size, int threads,
                  ImageRenderStats* stats, const TileProgress& progress = {});

}  // namespace bdlc
