// Leases with expiry and an ownership fence, on a clock the test drives.
#include "coordinator/tile_scheduler.h"

#include <gtest/gtest.h>

namespace bdlc {
namespace {

using namespace std::chrono_literals;
using Outcome = TileScheduler::Outcome;

TEST(TileScheduler, LeasesEveryTileOnceThenWaitsThenFinishes) {
  TileScheduler s(MakeTiles(64, 32, 16), 10s);  // 4 × 2 tiles
  auto t0 = TileScheduler::Clock::now();
  std::vector<TileScheduler::Lease> leases;
  while (auto l = s.Acquire("a", t0)) leases.push_back(*l);
  ASSERT_EQ(leases.size(), 8u);
  EXPECT_FALSE(s.Acquire("b", t0 + 5s)) << "all leased and current: nothing to give";
  for (const auto& l : leases) EXPECT_EQ(s.Complete(l.id, l.tile.index, "a", t0 + 1s), Outcome::kAccepted);
  EXPECT_TRUE(s.Done());
  EXPECT_EQ(s.reissued(), 0u);
  EXPECT_FALSE(s.Acquire("a", t0 + 1h)) << "finished tiles are never leased again";
}

TEST(TileScheduler, AnExpiredLeaseIsReissuedAndItsLateResultFencedOff) {
  TileScheduler s(MakeTiles(16, 16, 16), 10s);  // one tile
  auto t0 = TileScheduler::Clock::now();
  auto first = s.Acquire("hung", t0);
  ASSERT_TRUE(first);
  EXPECT_FALSE(s.Acquire("other", t0 + 9s));
  auto second = s.Acquire("other", t0 + 11s);  // the first lease expired
  ASSERT_TRUE(second);
  EXPECT_EQ(second->tile.index, first->tile.index);
  EXPECT_NE(second->id, first->id);
  EXPECT_EQ(s.reissued(), 1u);
  // The hung worker wakes up: it no longer holds the tile.
  EXPECT_EQ(s.Complete(first->id, 0, "hung", t0 + 12s), Outcome::kStale);
  EXPECT_EQ(s.Complete(second->id, 0, "other", t0 + 13s), Outcome::kAccepted);
  // A result after the tile is finished is a duplicate, whichever lease.
  EXPECT_EQ(s.Complete(first->id, 0, "hung", t0 + 14s), Outcome::kDuplicate);
  EXPECT_EQ(s.Complete(second->id, 0, "other", t0 + 14s), Outcome::kDuplicate);
  EXPECT_EQ(s.finished(), 1u);
}

TEST(TileScheduler, UnknownLeasesAndTilesAreRefused) {
  TileScheduler s(MakeTiles(32, 16, 16), 10s);
  auto t0 = TileScheduler::Clock::now();
  auto l = s.Acquire("a", t0);
  ASSERT_TRUE(l);
  EXPECT_EQ(s.Complete(0, l->tile.index, "a", t0), Outcome::kUnknown);
  EXPECT_EQ(s.Complete(l->id + 100, l->tile.index, "a", t0), Outcome::kUnknown);
  EXPECT_EQ(s.Complete(l->id, 7, "a", t0), Outcome::kUnknown);
  EXPECT_EQ(s.Complete(l->id, -1, "a", t0), Outcome::kUnknown);
  EXPECT_EQ(s.Complete(l->id, 1, "a", t0), Outcome::kStale) << "a lease of another tile";
  EXPECT_EQ(s.finished(), 0u);
}

TEST(TileScheduler, OnlyTheLeaseHolderMaySubmitOrRenew) {
  TileScheduler s(MakeTiles(16, 16, 16), 10s);
  auto t0 = TileScheduler::Clock::now();
  auto l = s.Acquire("a", t0);
  ASSERT_TRUE(l);
  EXPECT_FALSE(s.Renew(l->id, 0, "b", t0 + 1s));
  EXPECT_EQ(s.Complete(l->id, 0, "b", t0 + 1s), Outcome::kUnknown) << "b never held the lease";
  EXPECT_TRUE(s.Renew(l->id, 0, "a", t0 + 1s));
  EXPECT_EQ(s.Complete(l->id, 0, "a", t0 + 2s), Outcome::kAccepted);
}

TEST(TileScheduler, TilesFinishedBeforehandAreNeverLeased) {
  TileScheduler s(MakeTiles(48, 16, 16), 10s);  // three tiles
  s.Finish(0);
  s.Finish(2);
  auto t0 = TileScheduler::Clock::now();
  auto l = s.Acquire("a", t0);
  ASSERT_TRUE(l);
  EXPECT_EQ(l->tile.index, 1);
  EXPECT_FALSE(s.Acquire("b", t0 + 5s)) << "only tile 1 was missing, and it is leased";
  EXPECT_EQ(s.Complete(l->id, 1, "a", t0 + 1s), Outcome::kAccepted);
  EXPECT_TRUE(s.Done());
}

}  // namespace
}  // namespace bdlc
