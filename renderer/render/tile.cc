#include "renderer/render/tile.h"

#include <algorithm>
#include <chrono>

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

}  // namespace bdlc
