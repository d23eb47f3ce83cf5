#include "coordinator/tile_scheduler.h"

namespace bdlc {

TileScheduler::TileScheduler(std::vector<Tile> tiles, Clock::duration lease_time)
    : tiles_(std::move(tiles)), state_(tiles_.size()), lease_time_(lease_time) {}

std::optional<TileScheduler::Lease> TileScheduler::Acquire(const std::string& worker,
                                                           Clock::time_point now) {
  size_t pick = tiles_.size();
  while (next_fresh_ < tiles_.size() && state_[next_fresh_].finished) ++next_fresh_;
  if (next_fresh_ < tiles_.size()) {
    pick = next_fresh_++;
  } else {
    for (size_t i = 0; i < tiles_.size(); ++i) {
      if (!state_[i].finished && state_[i].expires <= now) {
        pick = i;
        ++reissued_;
        break;
      }
    }
  }
  if (pick == tiles_.size()) return std::nullopt;
  State& s = state_[pick];
  s.lease = next_lease_++;
  s.holder = worker;
  s.expires = now + lease_time_;
  return Lease{s.lease, tiles_[pick]};
}

bool TileScheduler::Renew(uint64_t lease_id, int tile_index, const std::string& worker,
                          Clock::time_point now) {
  if (tile_index < 0 || size_t(tile_index) >= tiles_.size()) return false;
  State& s = state_[size_t(tile_index)];
  if (s.finished || s.lease != lease_id || lease_id == 0 || s.holder != worker) return false;
  s.expires = now + lease_time_;
  return true;
}

void TileScheduler::Finish(int tile_index) {
  State& s = state_.at(size_t(tile_index));
  if (!s.finished) ++finished_;
  s.finished = true;
}

TileScheduler::Outcome TileScheduler::Check(uint64_t lease_id, int tile_index,
                                            const std::string& worker) const {
  if (tile_index < 0 || size_t(tile_index) >= tiles_.size() || lease_id == 0 ||
      lease_id >= next_lease_)
    return Outcome::kUnknown;
  const State& s = state_[size_t(tile_index)];
  if (s.finished) return Outcome::kDuplicate;
  if (s.lease != lease_id) return Outcome::kStale;
  if (s.holder != worker) return Outcome::kUnknown;
  return Outcome::kAccepted;
}

TileScheduler::Outcome TileScheduler::Complete(uint64_t lease_id, int tile_index,
                                               const std::string& worker, Clock::time_point) {
  Outcome o = Check(lease_id, tile_index, worker);
  if (o == Outcome::kAccepted) {
    state_[size_t(tile_index)].finished = true;
    ++finished_;
  }
  return o;
}

}  // namespace bdlc
