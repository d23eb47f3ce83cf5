// Image tiles: the unit of work that threads, and later workers, render.
#pragma once

#include <cstdint>
#include <vector>

#include "renderer/core/vec.h"
#include "renderer/integrators/integrator.h"

namespace bdlc {

struct Tile {
  int index = 0;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // half-open pixel rectangle
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
};

struct TileResult {
  Tile tile;
  std::vector<Color> pixels;  // row-major within the tile
  // Per pixel, the summed size of its cuts (pairs evaluated): where the
  // solver spent its work. Empty when the method makes no cuts.
  std::vector<uint32_t> cut_sizes;
  RenderCounters counters;
  double seconds = 0;
};

// Row-major tiles of at most `size`×`size` pixels covering the image.
std::vector<Tile> MakeTiles(int width, int height, int size);

// Renders one tile: pure, depends only on the integrator and the tile.
TileResult RenderTile(const Integrator& integrator, const Tile& tile);
// The same, its pixels spread over the threads TBB may use (a worker
// renders one tile at a time with all its cores). Same pixels and counters.
TileResult RenderTileInParallel(const Integrator& integrator, const Tile& tile);

}  // namespace bdlc
