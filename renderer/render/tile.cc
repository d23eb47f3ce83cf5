#include "renderer/render/tile.h"

#include <algorithm>
#include <chrono>
#include <mutex>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace bdlc {
namespace {

// A pixel's cuts are at most eye paths × VPSs × max_cut pairs, far below
// 2^32; saturate rather than wrap should a setting ever get there.
uint32_t CutSize(uint64_t pairs) { return uint32_t(std::min<uint64_t>(pairs, UINT32_MAX)); }

}  // namespace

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
  r.cut_sizes.resize(r.pixels.size());
  size_t i = 0;
  for (int y = tile.y0; y < tile.y1; ++y)
    for (int x = tile.x0; x < tile.x1; ++x, ++i) {
      uint64_t before = r.counters.cut_total;
      r.pixels[i] = integrator.RenderPixel(x, y, &r.counters);
      r.cut_sizes[i] = CutSize(r.counters.cut_total - before);
    }
  if (r.counters.cuts == 0) r.cut_sizes.clear();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

TileResult RenderTileInParallel(const Integrator& integrator, const Tile& tile) {
  auto start = std::chrono::steady_clock::now();
  TileResult r;
  r.tile = tile;
  int w = tile.width();
  r.pixels.resize(size_t(w) * tile.height());
  r.cut_sizes.resize(r.pixels.size());
  std::mutex mu;
  // Counters are sums and a maximum: the order chunks finish in changes nothing.
  tbb::parallel_for(tbb::blocked_range<size_t>(0, r.pixels.size(), 16), [&](const tbb::blocked_range<size_t>& b) {
    RenderCounters c;
    for (size_t i = b.begin(); i < b.end(); ++i) {
      uint64_t before = c.cut_total;
      r.pixels[i] = integrator.RenderPixel(tile.x0 + int(i % size_t(w)), tile.y0 + int(i / size_t(w)), &c);
      r.cut_sizes[i] = CutSize(c.cut_total - before);
    }
    std::lock_guard<std::mutex> lock(mu);
    r.counters += c;
  });
  if (r.counters.cuts == 0) r.cut_sizes.clear();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace bdlc
