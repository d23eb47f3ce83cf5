// Runs the fuzz target over the committed corpus and deterministic
// mutations of it in the regular suite (and so under the sanitizer preset),
// so a parser crash is caught without clang or libFuzzer.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "renderer/core/rng.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);
extern "C" int LLVMFuzzerTestOneInputBitmap(const uint8_t* data, size_t size);
extern "C" int LLVMFuzzerTestOneInputVol(const uint8_t* data, size_t size);

namespace bdlc {
namespace {

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(FuzzCorpus, EveryFileAndMutationIsHandled) {
  namespace fs = std::filesystem;
  fs::path dir = fs::path(BDLC_SOURCE_DIR) / "tests/renderer/scene/corpus";
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".xml") continue;
    std::string base = ReadFile(e.path());
    LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(base.data()), base.size());
    // Byte flips, insertions of XML metacharacters, truncations.
    Sampler s(2024, 9, uint64_t(files), 0);
    const char kMeta[] = "<>/=\"'$&;:-.0123456789 \n";
    for (int m = 0; m < 300; ++m) {
      std::string v = base;
      int edits = 1 + int(s.Next1D() * 4);
      for (int k = 0; k < edits && !v.empty(); ++k) {
        size_t pos = size_t(s.Next1D() * v.size()) % v.size();
        float op = s.Next1D();
        if (op < 0.4f) v[pos] = kMeta[size_t(s.Next1D() * (sizeof kMeta - 1))];
        else if (op < 0.7f) v.insert(pos, 1, kMeta[size_t(s.Next1D() * (sizeof kMeta - 1))]);
        else if (op < 0.9f) v.erase(pos, 1 + size_t(s.Next1D() * 8));
        else v.resize(pos);
      }
      LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(v.data()), v.size());
    }
    ++files;
  }
  EXPECT_GE(files, 30);
}

// Feeds every seed in `dir` to `fuzz`, then 500 mutations of each: 1–3
// edits by `edit(sampler, bytes, position)` (a byte flip, an insertion, a
// truncation, ...), drawn from (salt, seed index). Returns the seeds read.
template <class Edit>
int ReplaySeedsAndMutations(const std::string& dir, uint64_t salt,
                            int (*fuzz)(const uint8_t*, size_t), Edit&& edit) {
  namespace fs = std::filesystem;
  int files = 0;
  for (const auto& e : fs::directory_iterator(fs::path(BDLC_SOURCE_DIR) / dir)) {
    std::string base = ReadFile(e.path());
    fuzz(reinterpret_cast<const uint8_t*>(base.data()), base.size());
    Sampler s(salt, 9, uint64_t(files), 0);
    for (int m = 0; m < 500; ++m) {
      std::string v = base;
      int edits = 1 + int(s.Next1D() * 3);
      for (int k = 0; k < edits && !v.empty(); ++k) edit(s, v, size_t(s.Next1D() * v.size()) % v.size());
      fuzz(reinterpret_cast<const uint8_t*>(v.data()), v.size());
    }
    ++files;
  }
  return files;
}

TEST(FuzzCorpus, EveryImageSeedAndMutationIsDecodedOrRefused) {
  // The texture decoder's seeds (one file per format) with byte flips,
  // truncations and bytes inserted: each decodes or throws InputError.
  int files = ReplaySeedsAndMutations("tests/fuzz/bitmap_corpus", 77, LLVMFuzzerTestOneInputBitmap,
                                      [](Sampler& s, std::string& v, size_t pos) {
                                        float op = s.Next1D();
                                        if (op < 0.5f) v[pos] = char(int(s.Next1D() * 256));
                                        else if (op < 0.7f) v.insert(pos, 1, char(int(s.Next1D() * 256)));
                                        else if (op < 0.85f) v[pos] = char(0xff);
                                        else v.resize(pos);
                                      });
  EXPECT_GE(files, 8);
}

TEST(FuzzCorpus, EveryGridSeedAndMutationIsDecodedOrRefused) {
  // The .vol decoder's seeds (make_vol_corpus.py) with byte flips, header
  // fields set to extremes, truncations and insertions.
  int files = ReplaySeedsAndMutations(
      "tests/fuzz/vol_corpus", 78, LLVMFuzzerTestOneInputVol, [](Sampler& s, std::string& v, size_t pos) {
        float op = s.Next1D();
        if (op < 0.4f) {
          v[pos] = char(int(s.Next1D() * 256));
        } else if (op < 0.6f && v.size() >= 48) {
          // A header int (encoding, resolution, channels) or float (box).
          size_t field = 4 + 4 * size_t(s.Next1D() * 11);
          const char* kExtremes[] = {"\xff\xff\xff\x7f", "\x00\x00\x00\x80", "\x00\x00\xc0\x7f", "\x00\x00\x00\x00"};
          v.replace(field, 4, kExtremes[size_t(s.Next1D() * 4) % 4], 4);
        } else if (op < 0.8f) {
          v.insert(pos, 1, char(int(s.Next1D() * 256)));
        } else {
          v.resize(pos);
        }
      });
  EXPECT_GE(files, 4);
}

}  // namespace
}  // namespace bdlc
