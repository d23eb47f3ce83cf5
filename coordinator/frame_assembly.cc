#include "coordinator/frame_assembly.h"

#include <stdexcept>

namespace bdlc {

FrameAssembly::FrameAssembly(int width, int height, std::vector<Tile> tiles, Journal* journal)
    : tiles_(std::move(tiles)), held_(tiles_.size()), journal_(journal), image_(width, height) {}

void FrameAssembly::Keep(const TileResult& r) {
  size_t index = size_t(r.tile.index);
  if (index >= tiles_.size() || held_[index])
    throw std::logic_error("tile " + std::to_string(index) + " is not a missing tile of the frame");
  size_t i = 0;
  for (int y = r.tile.y0; y < r.tile.y1; ++y)
    for (int x = r.tile.x0; x < r.tile.x1; ++x) image_.at(x, y) = r.pixels[i++];
  if (!r.cut_sizes.empty()) {
    if (cut_sizes_.empty()) cut_sizes_.resize(size_t(image_.width) * image_.height);
    i = 0;
    for (int y = r.tile.y0; y < r.tile.y1; ++y)
      for (int x = r.tile.x0; x < r.tile.x1; ++x) cut_sizes_[size_t(y) * image_.width + x] = r.cut_sizes[i++];
  }
  held_[index] = true;
}

void FrameAssembly::Restore(const TileResult& r) {
  Keep(r);
  ++restored_;
}

void FrameAssembly::Add(const TileResult& r) {
  size_t index = size_t(r.tile.index);
  if (index >= tiles_.size() || held_[index])
    throw std::logic_error("tile " + std::to_string(index) + " is not a missing tile of the frame");
  if (journal_) journal_->Append(r);
  Keep(r);
  ++rendered_;
  counters_ += r.counters;
}

std::vector<Tile> FrameAssembly::Missing() const {
  std::vector<Tile> m;
  for (size_t i = 0; i < tiles_.size(); ++i)
    if (!held_[i]) m.push_back(tiles_[i]);
  return m;
}

}  // namespace bdlc
