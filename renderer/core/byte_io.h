// Little-endian binary records for the frame's shared data (light data,
// scene bundles, frame data): plain values and length-prefixed strings. A
// reader never reads past its end; it throws InputError naming `what`.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <algorithm>
#include <string>
#include <string_view>
#include <type_traits>

#include "renderer/core/error.h"
#include "renderer/core/vec.h"

namespace bdlc {

static_assert(std::endian::native == std::endian::little, "the records are little-endian");

class ByteWriter {
 public:
  template <typename T>
  void Put(T v) {
    static_assert(std::is_trivially_copyable_v<T>);
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    out.append(b, sizeof(T));
  }
  void Put(const Vec3& v) { Put(v.x), Put(v.y), Put(v.z); }
  void Put(const Color& c) { Put(c.r), Put(c.g), Put(c.b); }
  void Put(const Vec2& v) { Put(v.x), Put(v.y); }
  // An 8-byte magic naming the format, then its version.
  void PutHeader(const char (&magic)[8], uint32_t version) {
    out.append(magic, 8);
    Put(version);
  }
  void PutString(const std::string& s) {
    Put(uint64_t(s.size()));
    out += s;
  }
  std::string out;
};

class ByteReader {
 public:
  // Reads `s`, which must outlive the reader, up to `end`.
  ByteReader(std::string_view s, size_t end, std::string what)
      : s_(s), end_(std::min(end, s.size())), what_(std::move(what)) {}
  ByteReader(std::string_view s, std::string what) : ByteReader(s, s.size(), std::move(what)) {}

  template <typename T>
  T Get() {
    T v;
    std::memcpy(&v, Take(sizeof(T)), sizeof(T));
    return v;
  }
  Vec3 GetVec3() {
    float x = Get<float>(), y = Get<float>();
    return Vec3(x, y, Get<float>());
  }
  Color GetColor() {
    float r = Get<float>(), g = Get<float>();
    return Color(r, g, Get<float>());
  }
  Vec2 GetVec2() {
    float x = Get<float>();
    return Vec2(x, Get<float>());
  }
  std::string GetString() { return std::string(GetStringView()); }
  // The string in place: valid as long as the bytes read.
  std::string_view GetStringView() {
    uint64_t n = Get<uint64_t>();
    if (n > end_ - pos_) ThrowInputError(what_, "truncated at byte {}", pos_);
    return std::string_view(Take(size_t(n)), size_t(n));
  }
  const char* Take(size_t n) {
    if (n > end_ - pos_) ThrowInputError(what_, "truncated at byte {}", pos_);
    const char* p = s_.data() + pos_;
    pos_ += n;
    return p;
  }
  // Checks what PutHeader wrote: the magic, and exactly this version.
  void ExpectHeader(const char (&magic)[8], uint32_t version) {
    if (end_ - pos_ < 8 || std::memcmp(s_.data() + pos_, magic, 8) != 0)
      ThrowInputError(what_, "not bdlc {}", what_);
    pos_ += 8;
    uint32_t v = Get<uint32_t>();
    if (v != version) ThrowInputError(what_, "version {} but this build reads {}", v, version);
  }
  size_t pos() const { return pos_; }
  bool done() const { return pos_ == end_; }

 private:
  std::string_view s_;
  size_t end_, pos_ = 0;
  std::string what_;
};

}  // namespace bdlc
