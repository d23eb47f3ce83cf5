#include "coordinator/journal.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <spdlog/spdlog.h>
#include <zlib.h>

#include "renderer/core/byte_io.h"
#include "renderer/core/error.h"

namespace bdlc {
namespace fs = std::filesystem;
namespace {

constexpr char kMagic[8] = {'B', 'D', 'L', 'C', 'J', 'R', 'N', 'L'};
constexpr uint32_t kVersion = 3;  // 2: per-pixel cut sizes; 3: medium inconsistencies
constexpr size_t kCounters = 12;
constexpr size_t kFixedPayload = 4 + 4 * 4 + kCounters * 8 + 8 + 4;

uint32_t Crc(const char* p, size_t n) {
  return uint32_t(crc32(0, reinterpret_cast<const Bytef*>(p), uInt(n)));
}

// I/O trouble (a full disk, a lost mount) is the user's to fix: InputError.
[[noreturn]] void ThrowSystemError(const std::string& what, const std::string& path) {
  throw InputError(path, what + ": " + std::strerror(errno));
}

void WriteAll(int fd, const std::string& bytes, const std::string& path) {
  for (size_t at = 0; at < bytes.size();) {
    ssize_t n = write(fd, bytes.data() + at, bytes.size() - at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) ThrowSystemError("cannot write the journal", path);
    at += size_t(n);
  }
  if (fsync(fd) != 0) ThrowSystemError("cannot fsync the journal", path);
}

// Opens and locks the journal: two renders appending to one would corrupt it.
int OpenLocked(const std::string& path, int flags) {
  int fd = open(path.c_str(), flags | O_CLOEXEC, 0600);
  if (fd < 0) ThrowInputError(path, "{}", std::strerror(errno));
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    close(fd);
    ThrowInputError(path, "the journal is in use by another render");
  }
  return fd;
}

std::string Header(const JobIdentity& job) {
  ByteWriter w;
  w.PutHeader(kMagic, kVersion);
  w.PutString(job.Text());
  w.Put(Crc(w.out.data(), w.out.size()));
  return std::move(w.out);
}

std::map<std::string, std::string> ParseFields(const std::string& text) {
  std::map<std::string, std::string> f;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    size_t eq = line.find('=');
    if (eq != std::string::npos) f[line.substr(0, eq)] = line.substr(eq + 1);
  }
  return f;
}

std::string Shorten(const std::string& s) { return s.size() <= 80 ? s : s.substr(0, 77) + "..."; }

// The first field in which the journal's job differs from this render's.
std::string Difference(const std::string& journal, const JobIdentity& job) {
  std::map<std::string, std::string> theirs = ParseFields(journal);
  for (const auto& [name, value] : job.fields) {
    auto it = theirs.find(name);
    if (it == theirs.end()) return name + " is missing from the journal";
    if (it->second != value)
      return name + " differs (journal: " + Shorten(it->second) + "; this render: " + Shorten(value) + ")";
  }
  return "it records fields this render does not have";
}

std::string Record(const TileResult& r) {
  ByteWriter w;
  w.Put(uint32_t(r.tile.index));
  w.Put(int32_t(r.tile.x0)), w.Put(int32_t(r.tile.y0)), w.Put(int32_t(r.tile.x1)), w.Put(int32_t(r.tile.y1));
  const RenderCounters& c = r.counters;
  for (uint64_t v : {c.camera_samples, c.rays, c.shadow_rays, c.nonfinite_samples, c.cuts,
                     c.cut_total, c.cut_max, c.cuts_at_max, c.pairs, c.sensor_points, c.pruned_subpaths,
                     c.medium_inconsistencies})
    w.Put(v);
  w.Put(r.seconds);
  for (const Color& p : r.pixels) w.Put(p);
  w.Put(uint32_t(r.cut_sizes.size()));
  for (uint32_t c : r.cut_sizes) w.Put(c);
  ByteWriter framed;
  framed.Put(uint32_t(w.out.size()));
  framed.Put(Crc(w.out.data(), w.out.size()));
  framed.out += w.out;
  return std::move(framed.out);
}

// Decodes one payload; empty string when it is good, else why not.
std::string DecodeRecord(const std::string& bytes, size_t at, size_t n,
                         const std::vector<Tile>& tiles, TileResult* r) {
  ByteReader in(bytes, at + n, "journal record");
  in.Take(at);
  uint32_t index = in.Get<uint32_t>();
  if (index >= tiles.size()) return "tile " + std::to_string(index) + " is not in the frame";
  const Tile& t = tiles[index];
  int32_t x0 = in.Get<int32_t>(), y0 = in.Get<int32_t>(), x1 = in.Get<int32_t>(), y1 = in.Get<int32_t>();
  if (x0 != t.x0 || y0 != t.y0 || x1 != t.x1 || y1 != t.y1)
    return "tile " + std::to_string(index) + " has another rectangle than the frame's";
  size_t pixels = size_t(t.width()) * t.height();
  if (n < kFixedPayload + pixels * 12)
    return "tile " + std::to_string(index) + " has the wrong number of pixels";
  r->tile = t;
  RenderCounters& c = r->counters;
  for (uint64_t* v : {&c.camera_samples, &c.rays, &c.shadow_rays, &c.nonfinite_samples, &c.cuts,
                      &c.cut_total, &c.cut_max, &c.cuts_at_max, &c.pairs, &c.sensor_points, &c.pruned_subpaths,
                      &c.medium_inconsistencies})
    *v = in.Get<uint64_t>();
  r->seconds = in.Get<double>();
  r->pixels.resize(size_t(t.width()) * t.height());
  for (Color& p : r->pixels) {
    p = in.GetColor();
    if (!p.IsFinite()) return "tile " + std::to_string(index) + " has a non-finite pixel";
  }
  uint32_t cut_sizes = in.Get<uint32_t>();
  if (cut_sizes != 0 && cut_sizes != pixels) return "tile " + std::to_string(index) + " has the wrong number of cut sizes";
  if (n != kFixedPayload + pixels * 12 + size_t(cut_sizes) * 4)
    return "tile " + std::to_string(index) + " has the wrong length";
  r->cut_sizes.resize(cut_sizes);
  for (uint32_t& c : r->cut_sizes) c = in.Get<uint32_t>();
  return {};
}

std::string ReadWhole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Checks the header of the journal `bytes` read from `path`; returns where
// its records begin, with the job's text in `job`.
size_t ReadHeader(const std::string& bytes, const std::string& path, std::string* job) {
  ByteReader head(bytes, path);
  head.ExpectHeader(kMagic, kVersion);
  *job = head.GetString();
  size_t end = head.pos();
  if (head.Get<uint32_t>() != Crc(bytes.data(), end)) ThrowInputError(path, "the journal's header is corrupt");
  return end + 4;
}

// Walks the framed records from `at`: each whole one with a good checksum
// goes to visit(payload offset, payload length), which returns false to
// stop there. Returns where the walk stopped (the end of the last record
// taken); when short of the end, `stopped` says why.
template <typename Visit>
size_t ScanRecords(const std::string& bytes, size_t at, std::string* stopped, Visit visit) {
  while (at < bytes.size()) {
    if (bytes.size() - at < 8) {
      *stopped = "a torn record header at byte " + std::to_string(at);
      break;
    }
    uint32_t n, crc;
    std::memcpy(&n, bytes.data() + at, 4);
    std::memcpy(&crc, bytes.data() + at + 4, 4);
    if (n > bytes.size() - at - 8) {
      *stopped = "a torn record at byte " + std::to_string(at);
      break;
    }
    if (Crc(bytes.data() + at + 8, n) != crc) {
      *stopped = "a record with a bad checksum at byte " + std::to_string(at);
      break;
    }
    if (!visit(at + 8, size_t(n))) break;
    at += 8 + n;
  }
  return at;
}

}  // namespace

std::string JobIdentity::Text() const {
  std::string t;
  for (const auto& [name, value] : fields) t += name + "=" + value + "\n";
  return t;
}

std::string JournalFile(const std::string& dir) { return (fs::path(dir) / "tiles.journal").string(); }

std::unique_ptr<Journal> Journal::Create(const std::string& dir, const JobIdentity& job) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) ThrowInputError(dir, "cannot create the journal directory: {}", ec.message());
  std::string path = JournalFile(dir);
  if (fs::exists(path))
    ThrowInputError(path, "a journal already exists: pass --resume to continue its render, or remove it");
  int fd = OpenLocked(path, O_WRONLY | O_CREAT | O_EXCL);
  std::unique_ptr<Journal> j(new Journal(fd, path));
  WriteAll(fd, Header(job), path);
  // The new file's name must survive a crash too.
  if (int d = open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC); d >= 0) {
    fsync(d);
    close(d);
  }
  return j;
}

std::unique_ptr<Journal> Journal::Resume(const std::string& dir, const JobIdentity& job,
                                         const std::vector<Tile>& tiles, Replay* replay) {
  std::string path = JournalFile(dir);
  if (!fs::exists(path)) ThrowInputError(path, "no journal to resume (start the render with --journal alone)");
  int fd = OpenLocked(path, O_RDWR);
  std::unique_ptr<Journal> j(new Journal(fd, path));
  std::string bytes = ReadWhole(path), text;
  size_t header_end = ReadHeader(bytes, path, &text);
  if (text != job.Text())
    ThrowInputError(path, "the journal is of another job: {}", Difference(text, job));

  *replay = {};
  std::vector<bool> seen(tiles.size());
  size_t at = ScanRecords(bytes, header_end, &replay->stopped, [&](size_t payload, size_t n) {
    TileResult r;
    if (std::string why = DecodeRecord(bytes, payload, n, tiles, &r); !why.empty()) {
      replay->stopped = "a bad record at byte " + std::to_string(payload - 8) + ": " + why;
      return false;
    }
    if (!seen[size_t(r.tile.index)]) {  // never written twice; harmless if it were
      seen[size_t(r.tile.index)] = true;
      replay->tiles.push_back(std::move(r));
    }
    return true;
  });
  if (at < bytes.size()) {
    replay->dropped_bytes = bytes.size() - at;
    if (ftruncate(fd, off_t(at)) != 0 || fsync(fd) != 0)
      ThrowSystemError("cannot cut the journal", path);
  }
  if (lseek(fd, 0, SEEK_END) < 0) ThrowSystemError("cannot seek the journal", path);
  return j;
}

void Journal::Append(const TileResult& tile) { WriteAll(fd_, Record(tile), path_); }

size_t Journal::CountIntactRecords(const std::string& dir) {
  std::string path = JournalFile(dir);
  if (!fs::exists(path)) ThrowInputError(path, "no journal");
  std::string bytes = ReadWhole(path), job, stopped;
  size_t count = 0;
  ScanRecords(bytes, ReadHeader(bytes, path, &job), &stopped, [&](size_t, size_t) {
    ++count;
    return true;
  });
  return count;
}

Journal::~Journal() { close(fd_); }

}  // namespace bdlc
