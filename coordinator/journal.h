// The render's journal: every accepted tile is appended — length, CRC-32,
// tile, counters, pixels — and fsync'd before it counts, so a render that
// was killed resumes without redoing a finished tile. The header records
// the job (build, scene digest, settings, seed, size): a journal resumes
// only the render that wrote it.
//
// File: DIR/tiles.journal, locked (flock) while a render uses it.
//   header: "BDLCJRNL", u32 version, u64 length, job text, u32 CRC-32 of all before
//   record: u32 payload length, u32 CRC-32 of the payload, payload:
//           u32 index, 4 × i32 rectangle, 10 × u64 RenderCounters, f64 seconds,
//           width × height × 3 float32 pixels,
//           u32 n (0, or width × height), n × u32 per-pixel cut sizes
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "renderer/render/tile.h"

namespace bdlc {

// What makes two renders the same job, as (name, value) pairs; a
// different value in any field is another job.
struct JobIdentity {
  std::vector<std::pair<std::string, std::string>> fields;
  std::string Text() const;  // "name=value\n"...
};

class Journal {
 public:
  // Starts an empty journal in `dir` (created when missing). Throws
  // InputError if `dir` already holds one: it is resumed or removed, never
  // overwritten.
  static std::unique_ptr<Journal> Create(const std::string& dir, const JobIdentity& job);

  struct Replay {
    std::vector<TileResult> tiles;  // intact records, in the order written
    // Where reading stopped short of the end, and why (a torn tail after a
    // kill, a corrupt record); the file is cut there. Empty: read to the end.
    std::string stopped;
    uint64_t dropped_bytes = 0;
  };
  // Opens the journal in `dir` for `job`, reads every intact record of a
  // tile of `tiles` and cuts the file after the last one. Throws InputError
  // when there is no journal or it belongs to another job (naming the
  // field that differs).
  static std::unique_ptr<Journal> Resume(const std::string& dir, const JobIdentity& job,
                                         const std::vector<Tile>& tiles, Replay* replay);

  // On return the record is on disk (fsync'd). Throws InputError when it
  // cannot be written.
  void Append(const TileResult& tile);

  // How many records of the journal in `dir` are whole, with a good
  // checksum, up to the first that is not: the tiles a resume would find,
  // when each is of the frame. Reads without the lock, so a render may be
  // appending meanwhile (a record being written is not counted). Throws
  // InputError when there is no journal or its header is bad.
  static size_t CountIntactRecords(const std::string& dir);

  const std::string& path() const { return path_; }
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

 private:
  Journal(int fd, std::string path) : fd_(fd), path_(std::move(path)) {}
  int fd_;
  std::string path_;
};

// The journal file inside a journal directory.
std::string JournalFile(const std::string& dir);

}  // namespace bdlc
