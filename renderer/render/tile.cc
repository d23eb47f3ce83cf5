#include "renderer/render/tile.h"

#include <algorithm>
#include <chrono>
#include <mutex>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace bdlc {

std::vector<Tile> MakeTiles(int width, int height, int size) {
  std::vector<Tile> tiles;
  size = std::max(size, 1);
  for (int y = 0; y < height; y += size)
    for (int x = 0; x < width; x += size)
      tiles.push_back({int(tiles.size()), x, y, std::min(x + size, width), std::min(y + size, height)});
  return tiles;
}

TileResult RenderTile(const Integrator& integrator, const Tile& tile) {
  auto start = std::chrono::steady_clock::now();
  TileResult r;
  r.tile = tile;
  r.pixels.resize(size_t(tile.width()) * tile.height());
  size_t i = 0;
  for (int y = tile.y0; y < tile.y1; ++y)
    for (int x = tile.x0; x < tile.x1; ++x) r.pixels[i++] = integrator.RenderPixel(x, y, &r.counters);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

TileResult RenderTileInParallel(const Integrator& integrator, const Tile& tile) {
  auto start = std::chrono::steady_clock::now();
  TileResult r;
  r.tile = tile;
  int w = tile.width();
  r.pixels.resize(size_t(w) * tile.height());
  std::mutex mu;
  // Counters are sums and a maximum: the order chunks finish in changes nothing.
  tbb::parallel_for(tbb::blocked_range<size_t>(0, r.pixels.size(), 16), [&](const tbb::blocked_range<size_t>& b) {
    RenderCounters c;
    for (size_t i = b.begin(); i < b.end(); ++i)
      r.pixels[i] = integrator.RenderPixel(tile.x0 + int(i % size_t(w)), tile.y0 + int(i / size_t(w)), &c);
    std::lock_guard<std::mutex> lock(mu);
    r.counters += c;
  });
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace bdlc
