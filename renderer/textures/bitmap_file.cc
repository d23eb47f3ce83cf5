#include "renderer/textures/bitmap_file.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfIO.h>
#include <stb_image.h>

#include "renderer/core/error.h"

namespace bdlc {
namespace {

std::string ReadBytes(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) ThrowInputError(path, "no such image file");
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  if (!in && !in.eof()) ThrowInputError(path, "cannot read the image file");
  return ss.str();
}

void CheckSize(const std::string& path, uint64_t w, uint64_t h) {
  if (w == 0 || h == 0) ThrowInputError(path, "the image is empty ({}x{})", w, h);
  if (w * h > kMaxBitmapTexels)
    ThrowInputError(path, "the image is {}x{}: more than the {} texels a texture may have", w, h,
                    kMaxBitmapTexels);
}

// OpenEXR reads from memory through this stream, so every format is decoded
// from the same bytes that were checked and hashed.
class MemoryStream final : public Imf::IStream {
 public:
  MemoryStream(const std::string& bytes, const std::string& name) : Imf::IStream(name.c_str()), bytes_(bytes) {}
  bool read(char c[], int n) override {
    if (n < 0 || size_t(n) > bytes_.size() - at_) throw std::runtime_error("the file is truncated");
    std::memcpy(c, bytes_.data() + at_, size_t(n));
    at_ += size_t(n);
    return at_ < bytes_.size();
  }
  uint64_t tellg() override { return at_; }
  void seekg(uint64_t pos) override {
    if (pos > bytes_.size()) throw std::runtime_error("a seek past the end of the file");
    at_ = size_t(pos);
  }
  void clear() override {}

 private:
  const std::string& bytes_;
  size_t at_ = 0;
};

// Walks the OpenEXR header's attributes (name, type, size, value) and checks
// that each value lies inside the file: OpenEXR allocates an attribute's
// declared size before it reads it, so a corrupt size would cost gigabytes.
void CheckExrHeader(const std::string& path, const std::string& bytes) {
  size_t at = 8;
  bool multipart = bytes.size() >= 8 && (uint8_t(bytes[5]) & 0x10);
  auto text = [&](const char* what) {
    size_t end = bytes.find('\0', at);
    if (end == std::string::npos || end - at > 255)
      ThrowInputError(path, "the OpenEXR header is corrupt (an attribute {} at byte {})", what, at);
    at = end + 1;
  };
  for (int part = 0;; ++part) {
    if (at >= bytes.size()) ThrowInputError(path, "the OpenEXR header is truncated");
    if (bytes[at] == '\0') {  // the end of a header; of all of them when empty
      ++at;
      if (!multipart || part == 0 || (at < bytes.size() && bytes[at] == '\0')) return;
      continue;
    }
    while (at < bytes.size() && bytes[at] != '\0') {
      text("name");
      text("type");
      if (bytes.size() - at < 4) ThrowInputError(path, "the OpenEXR header is truncated");
      int32_t size;
      std::memcpy(&size, bytes.data() + at, 4);
      at += 4;
      if (size < 0 || size_t(size) > bytes.size() - at)
        ThrowInputError(path, "an OpenEXR attribute claims {} bytes, past the end of the file", size);
      at += size_t(size);
    }
    if (!multipart) return;
  }
}

BitmapFile ReadExrBitmap(const std::string& path, const std::string& bytes) {
  CheckExrHeader(path, bytes);
  try {
    MemoryStream stream(bytes, path);
    Imf::InputFile file(stream);
    const Imath::Box2i dw = file.header().dataWindow();
    int64_t w = int64_t(dw.max.x) - dw.min.x + 1, h = int64_t(dw.max.y) - dw.min.y + 1;
    CheckSize(path, uint64_t(std::max<int64_t>(w, 0)), uint64_t(std::max<int64_t>(h, 0)));
    const Imf::ChannelList& list = file.header().channels();
    std::vector<const char*> names;
    if (list.findChannel("R") || list.findChannel("G") || list.findChannel("B")) {
      names = {"R", "G", "B"};
    } else if (list.findChannel("Y")) {
      names = {"Y"};
    } else {
      ThrowInputError(path, "the OpenEXR image has none of the channels R, G, B or Y");
    }
    if (list.findChannel("A")) names.push_back("A");
    // No compression OpenEXR has packs half values more than ~1000:1 (zlib's
    // limit); a header claiming far more than its file could hold is refused
    // before its pixels are allocated.
    if (uint64_t(w) * uint64_t(h) * names.size() * 2 > uint64_t(bytes.size()) * 4096)
      ThrowInputError(path, "the OpenEXR header claims {}x{} texels, more than its {} bytes could hold", w, h,
                      bytes.size());
    BitmapFile b;
    b.width = int(w), b.height = int(h), b.channels = int(names.size()), b.linear = true, b.bits = 32;
    b.values.assign(size_t(w) * size_t(h) * names.size(), 0.f);
    Imf::FrameBuffer fb;
    size_t xs = sizeof(float) * names.size(), ys = xs * size_t(w);
    char* base = reinterpret_cast<char*>(b.values.data()) - (int64_t(dw.min.x) + int64_t(dw.min.y) * w) * int64_t(xs);
    for (size_t c = 0; c < names.size(); ++c)
      fb.insert(names[c], Imf::Slice(Imf::FLOAT, base + c * sizeof(float), xs, ys, 1, 1, names[c][0] == 'A' ? 1.0 : 0.0));
    file.setFrameBuffer(fb);
    file.readPixels(dw.min.y, dw.max.y);
    return b;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    ThrowInputError(path, "cannot decode the OpenEXR image: {}", e.what());
  }
}

// A PNG's size from its header: stb_image refuses a huge one without
// saying why, and an absurd size deserves its own message.
void CheckPngSize(const std::string& path, const std::string& bytes) {
  static const char kPng[8] = {'\x89', 'P', 'N', 'G', '\r', '\n', '\x1a', '\n'};
  if (bytes.size() < 24 || std::memcmp(bytes.data(), kPng, 8) != 0 || bytes.compare(12, 4, "IHDR") != 0) return;
  auto be32 = [&](size_t at) {
    return uint64_t(uint8_t(bytes[at])) << 24 | uint64_t(uint8_t(bytes[at + 1])) << 16 |
           uint64_t(uint8_t(bytes[at + 2])) << 8 | uint64_t(uint8_t(bytes[at + 3]));
  };
  CheckSize(path, be32(16), be32(20));
}

BitmapFile ReadStbBitmap(const std::string& path, const std::string& bytes) {
  CheckPngSize(path, bytes);
  auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
  int len = int(bytes.size()), w = 0, h = 0, n = 0;
  if (!stbi_info_from_memory(data, len, &w, &h, &n))
    ThrowInputError(path, "not an image bdlc reads (PNG, JPEG, TGA, BMP, Radiance HDR, OpenEXR): {}",
                    stbi_failure_reason());
  CheckSize(path, uint64_t(w), uint64_t(h));
  BitmapFile b;
  b.width = w, b.height = h, b.channels = n;
  size_t count = size_t(w) * size_t(h) * size_t(n);
  int got_n = 0;
  if (stbi_is_hdr_from_memory(data, len)) {
    b.linear = true, b.bits = 32;
    float* p = stbi_loadf_from_memory(data, len, &w, &h, &got_n, n);
    if (!p) ThrowInputError(path, "cannot decode the image: {}", stbi_failure_reason());
    b.values.assign(p, p + count);
    stbi_image_free(p);
  } else if (stbi_is_16_bit_from_memory(data, len)) {
    b.bits = 16;
    stbi_us* p = stbi_load_16_from_memory(data, len, &w, &h, &got_n, n);
    if (!p) ThrowInputError(path, "cannot decode the image: {}", stbi_failure_reason());
    b.values.resize(count);  // only once the data decoded: a header may claim much
    for (size_t i = 0; i < count; ++i) b.values[i] = float(p[i]) / 65535.f;
    stbi_image_free(p);
  } else {
    stbi_uc* p = stbi_load_from_memory(data, len, &w, &h, &got_n, n);
    if (!p) ThrowInputError(path, "cannot decode the image: {}", stbi_failure_reason());
    b.values.resize(count);
    for (size_t i = 0; i < count; ++i) b.values[i] = float(p[i]) / 255.f;
    stbi_image_free(p);
  }
  return b;
}

}  // namespace

BitmapFile ReadBitmapFile(const std::string& path) { return DecodeBitmapFile(ReadBytes(path), path); }

BitmapFile DecodeBitmapFile(const std::string& bytes, const std::string& path) {
  if (bytes.empty()) ThrowInputError(path, "the image file is empty");
  static const char kExrMagic[4] = {0x76, 0x2f, 0x31, 0x01};
  BitmapFile b = bytes.size() >= 4 && std::memcmp(bytes.data(), kExrMagic, 4) == 0 ? ReadExrBitmap(path, bytes)
                                                                                 : ReadStbBitmap(path, bytes);
  for (size_t i = 0; i < b.values.size(); ++i)
    if (!std::isfinite(b.values[i]))
      ThrowInputError(path, "texel ({}, {}) is not finite", (i / size_t(b.channels)) % size_t(b.width),
                      (i / size_t(b.channels)) / size_t(b.width));
  return b;
}

}  // namespace bdlc
