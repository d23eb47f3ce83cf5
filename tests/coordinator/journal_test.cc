// The tile journal: what is appended comes back; a torn tail or a flipped
// byte loses only the records from there on; another job's journal, an
// existing journal and one in use are refused with the reason.
#include "coordinator/journal.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "renderer/core/error.h"
#include "tests/support/temp_dir.h"

namespace bdlc {
namespace {
namespace fs = std::filesystem;

JobIdentity Job(const std::string& seed = "7") {
  return {{{"build", "test"}, {"scene", "abc"}, {"settings.method", "pt"}, {"seed", seed}}};
}

TileResult Rendered(const Tile& t) {
  TileResult r;
  r.tile = t;
  for (int i = 0; i < t.width() * t.height(); ++i)
    r.pixels.push_back(Color(float(t.index), float(i), 0.25f * float(i % 7)));
  r.counters.camera_samples = uint64_t(t.index) * 10 + 1;
  r.counters.pairs = 12345;
  r.counters.cut_max = uint64_t(t.index);
  // Odd tiles made cuts (a lightcut method), even ones none (pt).
  if (t.index % 2)
    for (int i = 0; i < t.width() * t.height(); ++i) r.cut_sizes.push_back(uint32_t(1000 * t.index + i));
  r.seconds = 0.5;
  return r;
}

class JournalTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::TempDir("journal").string(); }
  void TearDown() override { fs::remove_all(dir_); }

  // Writes tiles [0, n) and closes the journal; returns each record's end offset.
  std::vector<uintmax_t> WriteTiles(int n) {
    std::vector<uintmax_t> ends;
    auto j = Journal::Create(dir_, Job());
    for (int i = 0; i < n; ++i) {
      j->Append(Rendered(tiles_[size_t(i)]));
      ends.push_back(fs::file_size(JournalFile(dir_)));
    }
    return ends;
  }

  std::string dir_;
  std::vector<Tile> tiles_ = MakeTiles(40, 24, 8);  // 5 × 3 tiles
};

TEST_F(JournalTest, ReplaysEveryTileAsWritten) {
  WriteTiles(6);
  Journal::Replay replay;
  auto j = Journal::Resume(dir_, Job(), tiles_, &replay);
  ASSERT_EQ(replay.tiles.size(), 6u);
  EXPECT_TRUE(replay.stopped.empty()) << replay.stopped;
  for (int i = 0; i < 6; ++i) {
    TileResult want = Rendered(tiles_[size_t(i)]);
    const TileResult& got = replay.tiles[size_t(i)];
    EXPECT_EQ(got.tile.index, i);
    EXPECT_EQ(got.pixels, want.pixels);
    EXPECT_EQ(got.cut_sizes, want.cut_sizes);
    EXPECT_EQ(got.counters, want.counters);
    EXPECT_EQ(got.seconds, want.seconds);
  }
}

TEST_F(JournalTest, ATornTailLosesOnlyTheTornRecordAndAppendingGoesOn) {
  std::vector<uintmax_t> ends = WriteTiles(5);
  fs::resize_file(JournalFile(dir_), ends[3] + (ends[4] - ends[3]) / 2);  // killed mid-write
  {
    Journal::Replay replay;
    auto j = Journal::Resume(dir_, Job(), tiles_, &replay);
    EXPECT_EQ(replay.tiles.size(), 4u);
    EXPECT_NE(replay.stopped.find("torn"), std::string::npos) << replay.stopped;
    EXPECT_EQ(fs::file_size(JournalFile(dir_)), ends[3]) << "cut after the last good record";
    j->Append(Rendered(tiles_[4]));
    j->Append(Rendered(tiles_[9]));
  }
  Journal::Replay replay;
  Journal::Resume(dir_, Job(), tiles_, &replay);
  ASSERT_EQ(replay.tiles.size(), 6u);
  EXPECT_TRUE(replay.stopped.empty()) << replay.stopped;
  EXPECT_EQ(replay.tiles[5].tile.index, 9);
  EXPECT_EQ(replay.tiles[5].pixels, Rendered(tiles_[9]).pixels);
}

TEST_F(JournalTest, ATornRecordHeaderIsCutToo) {
  std::vector<uintmax_t> ends = WriteTiles(3);
  fs::resize_file(JournalFile(dir_), ends[1] + 5);
  Journal::Replay replay;
  Journal::Resume(dir_, Job(), tiles_, &replay);
  EXPECT_EQ(replay.tiles.size(), 2u);
  EXPECT_EQ(replay.dropped_bytes, 5u);
}

TEST_F(JournalTest, AFlippedByteKeepsEveryGoodRecordBeforeIt) {
  std::vector<uintmax_t> ends = WriteTiles(5);
  for (uintmax_t at : {ends[1] + 3, ends[1] + 40, ends[2] - 1}) {  // length, counters, last pixel
    fs::remove_all(dir_);
    WriteTiles(5);
    {
      std::fstream f(JournalFile(dir_), std::ios::in | std::ios::out | std::ios::binary);
      f.seekg(std::streamoff(at));
      char c = char(f.get());
      f.seekp(std::streamoff(at));
      f.put(char(c ^ 0x10));
    }
    Journal::Replay replay;
    Journal::Resume(dir_, Job(), tiles_, &replay);
    EXPECT_EQ(replay.tiles.size(), 2u) << "byte " << at;
    EXPECT_FALSE(replay.stopped.empty()) << "byte " << at;
    for (size_t i = 0; i < replay.tiles.size(); ++i)
      EXPECT_EQ(replay.tiles[i].pixels, Rendered(tiles_[i]).pixels);
  }
}

TEST_F(JournalTest, AnotherJobsJournalIsRefusedNamingWhatDiffers) {
  WriteTiles(2);
  Journal::Replay replay;
  try {
    Journal::Resume(dir_, Job("8"), tiles_, &replay);
    FAIL() << "resumed another job's journal";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("another job: seed differs (journal: 7; this render: 8)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(fs::file_size(JournalFile(dir_)) > 0, true) << "the journal is left as it was";
}

TEST_F(JournalTest, AnExistingJournalIsNeverOverwritten) {
  WriteTiles(2);
  uintmax_t size = fs::file_size(JournalFile(dir_));
  EXPECT_THROW(Journal::Create(dir_, Job()), InputError);
  EXPECT_EQ(fs::file_size(JournalFile(dir_)), size);
}

TEST_F(JournalTest, AJournalInUseIsRefused) {
  auto j = Journal::Create(dir_, Job());
  Journal::Replay replay;
  try {
    Journal::Resume(dir_, Job(), tiles_, &replay);
    FAIL() << "opened a journal another render holds";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("in use"), std::string::npos) << e.what();
  }
}

TEST_F(JournalTest, ResumingWithoutAJournalSaysSo) {
  Journal::Replay replay;
  EXPECT_THROW(Journal::Resume(dir_, Job(), tiles_, &replay), InputError);
}

TEST_F(JournalTest, ACorruptHeaderIsRefused) {
  WriteTiles(1);
  {
    std::fstream f(JournalFile(dir_), std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(20);
    f.put('#');
  }
  Journal::Replay replay;
  EXPECT_THROW(Journal::Resume(dir_, Job(), tiles_, &replay), InputError);
}

TEST_F(JournalTest, CountsTheRecordsAResumeWouldFindWhileARenderAppends) {
  auto j = Journal::Create(dir_, Job());
  EXPECT_EQ(Journal::CountIntactRecords(dir_), 0u);
  std::vector<uintmax_t> ends;
  for (int i = 0; i < 3; ++i) {
    j->Append(Rendered(tiles_[size_t(i)]));
    ends.push_back(fs::file_size(JournalFile(dir_)));
    EXPECT_EQ(Journal::CountIntactRecords(dir_), size_t(i + 1)) << "read while the journal is held";
  }
  j.reset();
  // A record cut short or with a flipped byte is not counted, nor any after it.
  fs::resize_file(JournalFile(dir_), ends[2] - 1);
  EXPECT_EQ(Journal::CountIntactRecords(dir_), 2u);
  fs::resize_file(JournalFile(dir_), ends[1] + 7);
  EXPECT_EQ(Journal::CountIntactRecords(dir_), 2u);
  {
    std::fstream f(JournalFile(dir_), std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(std::streamoff(ends[0] + 40));
    char c = char(f.get());
    f.seekp(std::streamoff(ends[0] + 40));
    f.put(char(c ^ 0x10));
  }
  EXPECT_EQ(Journal::CountIntactRecords(dir_), 1u);
  Journal::Replay replay;
  Journal::Resume(dir_, Job(), tiles_, &replay);
  EXPECT_EQ(replay.tiles.size(), 1u) << "the count is what a resume finds";
  fs::remove(JournalFile(dir_));
  EXPECT_THROW(Journal::CountIntactRecords(dir_), InputError);
}

}  // namespace
}  // namespace bdlc
