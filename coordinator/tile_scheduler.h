// Which worker renders which tile: leases with an expiry and an ownership
// fence. A result counts only while its lease is the tile's current one
// (OpenCue's lost-frame bug: a late result of a re-issued lease); a tile
// whose lease expired (a killed, hung or cut-off worker) is leased again.
// Plain logic with an explicit clock, so tests drive time themselves.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "renderer/render/tile.h"

namespace bdlc {

class TileScheduler {
 public:
  using Clock = std::chrono::steady_clock;

  TileScheduler(std::vector<Tile> tiles, Clock::duration lease_time);

  struct Lease {
    uint64_t id = 0;
    Tile tile;
  };
  // A tile never leased, else one whose lease has expired; nullopt when
  // every unfinished tile is leased and current.
  std::optional<Lease> Acquire(const std::string& worker, Clock::time_point now);

  // Extends the lease by the lease time from `now`; false when it is no
  // longer the tile's current lease (or the tile is finished).
  bool Renew(uint64_t lease_id, int tile_index, const std::string& worker, Clock::time_point now);

  // A tile finished before leasing began (replayed from a journal).
  void Finish(int tile_index);

  enum class Outcome {
    kAccepted,   // the first result of the tile: keep it
    kDuplicate,  // the tile is already finished: drop this one
    kStale,      // the lease was given to another worker since: refuse
    kUnknown,    // no such lease or tile, or `worker` never held it: refuse
  };
  // What Complete would answer, changing nothing.
  Outcome Check(uint64_t lease_id, int tile_index, const std::string& worker) const;
  Outcome Complete(uint64_t lease_id, int tile_index, const std::string& worker, Clock::time_point now);

  bool Done() const { return finished_ == tiles_.size(); }
  size_t finished() const { return finished_; }
  size_t total() const { return tiles_.size(); }
  size_t reissued() const { return reissued_; }
  const Tile& tile(int index) const { return tiles_[size_t(index)]; }

 private:
  struct State {
    uint64_t lease = 0;  // current lease id, 0: never leased
    std::string holder;  // the worker the current lease went to
    Clock::time_point expires;
    bool finished = false;
  };
  std::vector<Tile> tiles_;
  std::vector<State> state_;
  Clock::duration lease_time_;
  uint64_t next_lease_ = 1;
  size_t next_fresh_ = 0, finished_ = 0, reissued_ = 0;
};

}  // namespace bdlc
