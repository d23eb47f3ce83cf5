// The `.vol` reader (MEDIA.md §1): round trips, every encoding it reads,
// the shared test grid, and a clear error for each kind of bad file.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "renderer/core/byte_io.h"
#include "renderer/core/error.h"
#include "renderer/media/voxel_grid.h"

namespace bdlc {
namespace {

VoxelGrid Ramp(int x, int y, int z, int channels) {
  VoxelGrid g;
  g.res[0] = x, g.res[1] = y, g.res[2] = z;
  g.channels = channels;
  g.bounds.lo = Vec3(-1, 0, 2);
  g.bounds.hi = Vec3(1, 0.5f, 3);
  g.data.resize(size_t(x) * y * z * channels);
  for (size_t i = 0; i < g.data.size(); ++i) g.data[i] = 0.25f * float(i) + 0.125f;
  return g;
}

// A header with the given fields and `payload` bytes after it.
std::string Header(int encoding, int x, int y, int z, int channels, Vec3 lo, Vec3 hi,
                   size_t payload) {
  ByteWriter w;
  w.out = "VOL";
  w.Put(uint8_t(3));
  w.Put(int32_t(encoding));
  w.Put(int32_t(x)), w.Put(int32_t(y)), w.Put(int32_t(z));
  w.Put(int32_t(channels));
  w.Put(lo), w.Put(hi);
  return w.out + std::string(payload, '\0');
}

std::string ErrorOf(const std::string& bytes) {
  try {
    DecodeVolFile(bytes, "smoke.vol");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(VoxelGrid, RoundTripsAndIndexesWithXFastest) {
  VoxelGrid g = Ramp(3, 4, 5, 3);
  VoxelGrid back = DecodeVolFile(EncodeVolFile(g), "ramp.vol");
  ASSERT_EQ(back.data, g.data);
  EXPECT_EQ(back.res[0], 3);
  EXPECT_EQ(back.res[2], 5);
  EXPECT_EQ(back.channels, 3);
  EXPECT_EQ(back.bounds.lo, g.bounds.lo);
  EXPECT_EQ(back.bounds.hi, g.bounds.hi);
  // ((z·yres + y)·xres + x)·channels + c
  EXPECT_EQ(back.At(2, 1, 3, 1), g.data[((3 * 4 + 1) * 3 + 2) * 3 + 1]);
  EXPECT_EQ(back.Max(2), g.data.back());
}

TEST(VoxelGrid, ReadsBytesAndQuantisedDirections) {
  Vec3 lo(0, 0, 0), hi(1, 1, 1);
  std::string bytes = Header(3, 2, 1, 1, 1, lo, hi, 0) + std::string("\x00\xff", 2);
  VoxelGrid g = DecodeVolFile(bytes, "u8.vol");
  EXPECT_EQ(g.data[0], 0);
  EXPECT_EQ(g.data[1], 1);
  // θ index 0: +z whatever φ; (255, 255): no direction; θ = π/2, φ = π/2: ≈ +y.
  std::string dirs = Header(4, 3, 1, 1, 3, lo, hi, 0) + std::string("\x00\x40\xff\xff\x80\x40", 6);
  VoxelGrid d = DecodeVolFile(dirs, "dirs.vol");
  EXPECT_NEAR(d.At(0, 0, 0, 2), 1, 1e-6);
  EXPECT_EQ(d.At(1, 0, 0, 0), 0);
  EXPECT_EQ(d.At(1, 0, 0, 2), 0);
  EXPECT_NEAR(d.At(2, 0, 0, 1), 1, 1e-3);
}

TEST(VoxelGrid, ReadsTheSharedTestGrid) {
  std::filesystem::path path = std::filesystem::path(BDLC_SHARED_DIR) / "scenes/volumes/sigmat.vol";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent (../shared/scenes)";
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  VoxelGrid g = DecodeVolFile(ss.str(), path.string());
  EXPECT_EQ(g.res[0], 16);
  EXPECT_EQ(g.res[1], 16);
  EXPECT_EQ(g.res[2], 16);
  EXPECT_EQ(g.channels, 1);
  // MEDIA.md: it peaks at 5.0, above Mitsuba 0.6's assumed maximum of 1.
  EXPECT_NEAR(g.Max(), 5.0, 1e-3);
}

TEST(VoxelGrid, BadFilesAreRefusedNamingTheFileAndTheField) {
  Vec3 lo(0, 0, 0), hi(1, 1, 1);
  std::string good = Header(1, 2, 2, 2, 1, lo, hi, 32);
  ASSERT_EQ(ErrorOf(good), "");
  struct Bad {
    std::string bytes, says;
  };
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::string nan_value = good;
  std::memcpy(&nan_value[48 + 4 * 5], &nan, 4);
  std::string wrong_version = good;
  wrong_version[3] = 2;
  const Bad bad[] = {
      {"", "starts with \"VOL\""},
      {"PNG" + good.substr(3), "starts with \"VOL\""},
      {wrong_version, "version 2"},
      {good.substr(0, 40), "48-byte header"},
      {good.substr(0, good.size() - 1), "79 bytes, but its header"},
      {good + "x", "81 bytes, but its header"},
      {Header(2, 2, 2, 2, 1, lo, hi, 16), "float16"},
      {Header(7, 2, 2, 2, 1, lo, hi, 32), "unknown encoding 7"},
      {Header(1, 2, 0, 2, 1, lo, hi, 0), "resolution 2 x 0 x 2"},
      {Header(1, -4, 2, 2, 1, lo, hi, 0), "resolution -4 x 2 x 2"},
      {Header(1, 2, 2, 2, 2, lo, hi, 64), "2 channels"},
      {Header(4, 2, 2, 2, 1, lo, hi, 16), "needs 3 channels"},
      {Header(1, 100000, 100000, 100000, 1, lo, hi, 0), "more than 2^31 values"},
      {Header(1, 2, 2, 2, 1, lo, Vec3(1, 0, 1), 32), "bounding box"},
      {Header(1, 2, 2, 2, 1, Vec3(nan, 0, 0), hi, 32), "bounding box"},
      {nan_value, "voxel (1, 0, 1) channel 0"},
  };
  for (const Bad& b : bad) {
    std::string message = ErrorOf(b.bytes);
    EXPECT_NE(message.find("smoke.vol"), std::string::npos) << message;
    EXPECT_NE(message.find(b.says), std::string::npos) << "'" << message << "' should say " << b.says;
  }
}

}  // namespace
}  // namespace bdlc
