// The image as its tiles arrive — from this process's threads, from
// workers, or replayed from a journal: each tile kept once, journalled (if
// there is a journal) before it counts.
#pragma once

#include <vector>

#include "coordinator/journal.h"
#include "renderer/image/image.h"
#include "renderer/render/tile.h"

namespace bdlc {

class FrameAssembly {
 public:
  // `journal` may be null (no journal) and must outlive the assembly.
  FrameAssembly(int width, int height, std::vector<Tile> tiles, Journal* journal);

  // A tile replayed from the journal: kept, not journalled again.
  void Restore(const TileResult& tile);
  // A freshly rendered tile: journalled, then kept. Its tile must be one
  // of the frame's, not yet held.
  void Add(const TileResult& tile);

  bool Has(int index) const { return held_[size_t(index)]; }
  bool Done() const { return restored_ + rendered_ == tiles_.size(); }
  std::vector<Tile> Missing() const;  // in tile order

  const std::vector<Tile>& tiles() const { return tiles_; }
  const Image& image() const { return image_; }
  Image& image() { return image_; }
  // Per pixel (row-major), the summed size of its cuts; empty until a tile
  // that made cuts arrives.
  const std::vector<uint32_t>& cut_sizes() const { return cut_sizes_; }
  size_t restored() const { return restored_; }  // tiles from the journal
  size_t rendered() const { return rendered_; }  // tiles added by this run
  // The work of this run's tiles (journalled tiles are not counted again).
  const RenderCounters& counters() const { return counters_; }

 private:
  void Keep(const TileResult& tile);

  std::vector<Tile> tiles_;
  std::vector<bool> held_;
  Journal* journal_;
  Image image_;
  std::vector<uint32_t> cut_sizes_;
  size_t restored_ = 0, rendered_ = 0;
  RenderCounters counters_;
};

}  // namespace bdlc
