#include "renderer/render/render_image.h"

#include <chrono>
#include <mutex>
#include <optional>

#include <tbb/global_control.h>
#include <tbb/parallel_for_each.h>

namespace bdlc {

void RenderTiles(const Integrator& integrator, const std::vector<Tile>& tiles, int threads,
                 const TileDone& done) {
  std::mutex mu;
  std::optional<tbb::global_control> limit;
  if (threads > 0) limit.emplace(tbb::global_control::max_allowed_parallelism, size_t(threads));
  tbb::parallel_for_each(tiles.begin(), tiles.end(), [&](const Tile& tile) {
    TileResult r = RenderTile(integrator, tile);
    std::lock_guard<std::mutex> lock(mu);
    done(std::move(r));
  });
}

Image RenderImage(const Integrator& integrator, int width, int height, int tile_size, int threads,
                  ImageRenderStats* stats, const TileProgress& progress) {
  auto start = std::chrono::steady_clock::now();
  std::vector<Tile> tiles = MakeTiles(width, height, tile_size);
  Image image(width, height);
  size_t done = 0;
  RenderCounters total;
  RenderTiles(integrator, tiles, threads, [&](TileResult&& r) {
    size_t i = 0;
    for (int y = r.tile.y0; y < r.tile.y1; ++y)
      for (int x = r.tile.x0; x < r.tile.x1; ++x) image.at(x, y) = r.pixels[i++];
    total += r.counters;
    ++done;
    if (progress) progress(done, tiles.size(), total);
  });
  if (stats) {
    stats->counters = total;
    stats->tiles = tiles.size();
    stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return image;
}

}  // namespace bdlc
