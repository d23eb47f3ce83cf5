// Bitmap textures end to end: every file format decodes to the values it
// stores, 8-bit files are sRGB unless told otherwise, channels and uv
// transforms follow Mitsuba's parameters, one file's textures share their
// texels, and every bad file is refused naming the file, the XML line and
// the field.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <stb_image_write.h>

#include "renderer/core/error.h"
#include "renderer/image/image_io.h"
#include "renderer/materials/diffuse.h"
#include "renderer/scene/loader/scene_loader.h"
#include "renderer/textures/bitmap_file.h"
#include "renderer/textures/bitmap_texture.h"
#include "tests/support/temp_dir.h"

namespace bdlc {
namespace {
namespace fs = std::filesystem;

float Srgb(int k) {
  float v = float(k) / 255;
  return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

class BitmapTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::TempDir("bitmap"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string F(const std::string& name) const { return (dir_ / name).string(); }

  // A 4 × 2 image of `n` channels whose value at (x, y, c) is 30 x + 100 y + 7 c.
  static std::vector<uint8_t> Pattern(int n) {
    std::vector<uint8_t> p;
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 4; ++x)
        for (int c = 0; c < n; ++c) p.push_back(uint8_t(30 * x + 100 * y + 7 * c));
    return p;
  }
  std::string WritePng(const std::string& name, int n) {
    std::vector<uint8_t> p = Pattern(n);
    EXPECT_TRUE(stbi_write_png(F(name).c_str(), 4, 2, n, p.data(), 4 * n));
    return F(name);
  }
  std::string Write(const std::string& name, const std::string& bytes) {
    std::ofstream(F(name), std::ios::binary) << bytes;
    return F(name);
  }
  // Loads a scene of one rectangle whose diffuse reflectance is `texture`.
  std::unique_ptr<Scene> Load(const std::string& texture, const std::string& version = "0.6.0") {
    std::string xml = "<scene version=\"" + version + "\"><sensor type=\"perspective\"/>\n<shape type=\"rectangle\">\n<bsdf type=\"diffuse\">\n" +
                      texture + "\n</bsdf>\n</shape>\n<emitter type=\"constant\"/>\n</scene>\n";
    std::ofstream(F("scene.xml")) << xml;
    return LoadScene(F("scene.xml"));
  }
  // The reflectance the scene's rectangle has at `uv`.
  static Color Reflectance(const Scene& s, Vec2 uv, float width = 0) {
    return s.shapes()[0].bsdf->Albedo(Vec3(0, 0, 1), BsdfContext{uv, Transport::kRadiance, width});
  }
  // The message of the InputError that loading throws, or "" when none.
  std::string LoadError(const std::string& texture) {
    try {
      Load(texture);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
};

TEST_F(BitmapTest, EachFormatDecodesToTheValuesItStores) {
  for (int n : {1, 2, 3, 4}) {
    BitmapFile b = ReadBitmapFile(WritePng(fmt::format("p{}.png", n), n));
    ASSERT_EQ(b.channels, n);
    EXPECT_EQ(b.width, 4);
    EXPECT_EQ(b.height, 2);
    EXPECT_FALSE(b.linear);
    EXPECT_EQ(b.bits, 8);
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 4; ++x)
        for (int c = 0; c < n; ++c) ASSERT_EQ(b.at(x, y, c), float(30 * x + 100 * y + 7 * c) / 255) << n;
  }
  std::vector<uint8_t> p = Pattern(3);
  ASSERT_TRUE(stbi_write_tga(F("t.tga").c_str(), 4, 2, 3, p.data()));
  ASSERT_TRUE(stbi_write_bmp(F("t.bmp").c_str(), 4, 2, 3, p.data()));
  for (const char* name : {"t.tga", "t.bmp"}) {
    BitmapFile b = ReadBitmapFile(F(name));
    ASSERT_EQ(b.channels, 3) << name;
    EXPECT_EQ(b.at(3, 1, 2), float(30 * 3 + 100 + 14) / 255) << name;
  }
  // JPEG is lossy: near the values.
  ASSERT_TRUE(stbi_write_jpg(F("t.jpg").c_str(), 4, 2, 3, p.data(), 100));
  BitmapFile jpg = ReadBitmapFile(F("t.jpg"));
  ASSERT_EQ(jpg.channels, 3);
  for (int x = 0; x < 4; ++x) EXPECT_NEAR(jpg.at(x, 1, 0), float(30 * x + 100) / 255, 0.05f);
  // Linear formats: Radiance HDR (8-bit mantissas) and OpenEXR (exact).
  Image img(3, 2);
  for (int i = 0; i < 6; ++i) img.pixels[size_t(i)] = Color(0.5f * float(i), 2.f, 100.f + float(i));
  std::vector<float> flat;
  for (const Color& c : img.pixels) flat.insert(flat.end(), {c.r, c.g, c.b});
  ASSERT_TRUE(stbi_write_hdr(F("t.hdr").c_str(), 3, 2, 3, flat.data()));
  BitmapFile hdr = ReadBitmapFile(F("t.hdr"));
  EXPECT_TRUE(hdr.linear);
  EXPECT_NEAR(hdr.at(2, 1, 0), 2.5f, 2.5f * 0.01f);
  EXPECT_NEAR(hdr.at(2, 1, 2), 105.f, 105.f * 0.01f);
  WriteExr(F("t.exr"), img);
  fs::rename(F("t.exr"), F("named-wrongly.png"));  // the bytes decide, not the name
  BitmapFile exr = ReadBitmapFile(F("named-wrongly.png"));
  EXPECT_TRUE(exr.linear);
  ASSERT_EQ(exr.channels, 3);
  for (int i = 0; i < 6; ++i)
    for (int c = 0; c < 3; ++c) ASSERT_EQ(exr.values[size_t(3 * i + c)], img.pixels[size_t(i)][c]);
}

TEST_F(BitmapTest, EightBitFilesAreSrgbUnlessAGammaOrRawSaysOtherwise) {
  WritePng("p.png", 3);
  auto scene = Load(R"(<texture type="bitmap" name="reflectance"><string name="filename" value="p.png"/>
                       <string name="filterType" value="nearest"/></texture>)");
  // Texel (1, 1): 130, 137, 144.
  Color c = Reflectance(*scene, Vec2(1.5f / 4, 1.5f / 2));
  EXPECT_FLOAT_EQ(c.r, Srgb(130));
  EXPECT_FLOAT_EQ(c.g, Srgb(137));
  EXPECT_FLOAT_EQ(c.b, Srgb(144));
  scene = Load(R"(<texture type="bitmap" name="reflectance"><string name="filename" value="p.png"/>
                  <float name="gamma" value="2.2"/><string name="filterType" value="nearest"/></texture>)");
  EXPECT_FLOAT_EQ(Reflectance(*scene, Vec2(1.5f / 4, 1.5f / 2)).r, std::pow(130.f / 255, 2.2f));
  scene = Load(R"(<texture type="bitmap" name="reflectance"><string name="filename" value="p.png"/>
                  <boolean name="raw" value="true"/><string name="filter_type" value="nearest"/></texture>)",
               "3.0.0");
  EXPECT_FLOAT_EQ(Reflectance(*scene, Vec2(1.5f / 4, 1.5f / 2)).r, 130.f / 255);
}

TEST_F(BitmapTest, AChannelGivesOneValueAndTheUvTransformMovesTheImage) {
  WritePng("p.png", 4);
  auto scene = Load(R"(<texture type="bitmap" name="reflectance"><string name="filename" value="p.png"/>
                       <string name="channel" value="a"/><string name="filterType" value="nearest"/></texture>)");
  EXPECT_EQ(Reflectance(*scene, Vec2(2.5f / 4, 0.5f / 2)), Color((60 + 21) / 255.f)) << "alpha: linear";
  // uscale 2, uoffset 0.25: u = 0.1 reads at 0.45, texel 1; repeat wraps u = 0.6 to 0.45 too.
  scene = Load(R"(<texture type="bitmap" name="reflectance"><string name="filename" value="p.png"/>
                  <float name="uscale" value="2"/><float name="uoffset" value="0.25"/>
                  <string name="filterType" value="nearest"/></texture>)");
  EXPECT_FLOAT_EQ(Reflectance(*scene, Vec2(0.1f, 0.25f)).r, Srgb(30));
  EXPECT_FLOAT_EQ(Reflectance(*scene, Vec2(0.6f, 0.25f)).r, Srgb(30));
  // Mitsuba 3's to_uv, and clamp beyond the edge.
  scene = Load(R"(<texture type="bitmap" name="reflectance"><string name="filename" value="p.png"/>
                  <transform name="to_uv"><scale x="0.5"/></transform><string name="wrap_mode" value="clamp"/>
                  <string name="filter_type" value="nearest"/></texture>)",
               "3.0.0");
  EXPECT_FLOAT_EQ(Reflectance(*scene, Vec2(1.9f, 0.25f)).r, Srgb(90)) << "u 0.95: the last texel";
  EXPECT_FLOAT_EQ(Reflectance(*scene, Vec2(5.f, 0.25f)).r, Srgb(90)) << "clamped";
}

TEST_F(BitmapTest, TheFilterFollowsTheDialectAndTheFootprintBlursTrilinearLookupsOnly) {
  WritePng("p.png", 3);
  // Mitsuba 0.6 (default EWA, here trilinear): a footprint as wide as the
  // texture reads the mean; Mitsuba 3's default (bilinear) ignores it.
  auto v06 = Load(R"(<texture type="bitmap" name="reflectance"><string name="filename" value="p.png"/></texture>)");
  auto v3 = Load(R"(<texture type="bitmap" name="reflectance"><string name="filename" value="p.png"/></texture>)",
                 "3.0.0");
  Vec2 uv(0.375f, 0.25f);
  EXPECT_EQ(Reflectance(*v06, uv, 0), Reflectance(*v3, uv, 0)) << "both bilinear at level 0";
  EXPECT_NE(Reflectance(*v06, uv, 1), Reflectance(*v06, uv, 0));
  EXPECT_EQ(Reflectance(*v3, uv, 1), Reflectance(*v3, uv, 0));
}

TEST_F(BitmapTest, BadFilesAreRefusedNamingTheFileTheLineAndTheField) {
  WritePng("good.png", 3);
  auto error_for = [&](const std::string& file) {
    return LoadError("<texture type=\"bitmap\" name=\"reflectance\">\n<string name=\"filename\" value=\"" + file +
                     "\"/></texture>");
  };
  std::ifstream in(F("good.png"), std::ios::binary);
  std::string png((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Write("empty.png", "");
  Write("truncated.png", png.substr(0, png.size() / 2));
  Write("garbage.jpg", std::string(300, 'x'));
  // A PNG header that claims 100000 × 100000 texels.
  std::string huge = png.substr(0, 16) + std::string("\x00\x01\x86\xa0\x00\x01\x86\xa0", 8) + png.substr(24);
  Write("huge.png", huge);
  Write("nothing.png", png.substr(0, 16) + std::string(8, '\0') + png.substr(24));
  // An OpenEXR attribute whose size runs past the end of the file.
  Image two(2, 1);
  WriteExr(F("good.exr"), two);
  std::ifstream exr_in(F("good.exr"), std::ios::binary);
  std::string exr((std::istreambuf_iterator<char>(exr_in)), std::istreambuf_iterator<char>());
  size_t size_at = exr.find(std::string("chlist\0", 7)) + 7;
  exr.replace(size_at, 4, std::string("\xff\xff\xff\x7f", 4));
  Write("liar.exr", exr);
  struct Case {
    std::string file, says;
  };
  for (const Case& c : {Case{"missing.png", "not found"}, Case{"empty.png", "empty"},
                        Case{"truncated.png", "cannot decode"}, Case{"garbage.jpg", "not an image"},
                        Case{"huge.png", "100000x100000"}, Case{"nothing.png", "empty (0x0)"},
                        Case{"liar.exr", "past the end of the file"}}) {
    std::string e = error_for(c.file);
    EXPECT_NE(e.find(c.says), std::string::npos) << c.file << ": " << e;
    EXPECT_NE(e.find(c.file), std::string::npos) << c.file << ": " << e;
    EXPECT_NE(e.find("scene.xml:5"), std::string::npos) << c.file << ": " << e;
    EXPECT_NE(e.find("filename"), std::string::npos) << c.file << ": " << e;
  }
  EXPECT_NE(LoadError(R"(<texture type="bitmap" name="reflectance"><string name="filename" value="good.png"/>
                         <string name="channel" value="a"/></texture>)")
                .find("no alpha channel"),
            std::string::npos);
  EXPECT_NE(LoadError(R"(<texture type="bitmap" name="reflectance"><string name="filename" value="good.png"/>
                         <string name="wrapMode" value="spiral"/></texture>)")
                .find("unknown wrap mode 'spiral'"),
            std::string::npos);
  EXPECT_NE(LoadError(R"(<texture type="bitmap" name="reflectance"><string name="filename" value="good.png"/>
                         <float name="gamma" value="-3"/></texture>)")
                .find("gamma"),
            std::string::npos);
}

TEST_F(BitmapTest, AScaleTextureScalesItsNestedTexture) {
  WritePng("p.png", 3);
  auto plain = Load(R"(<texture type="bitmap" name="reflectance"><string name="filename" value="p.png"/></texture>)");
  auto scaled = Load(R"(<texture type="scale" name="reflectance"><float name="scale" value="0.5"/>
                          <texture type="bitmap"><string name="filename" value="p.png"/></texture></texture>)");
  Vec2 uv(0.3f, 0.7f);
  EXPECT_FLOAT_EQ(Reflectance(*scaled, uv).g, 0.5f * Reflectance(*plain, uv).g);
}

TEST_F(BitmapTest, TheCameraFootprintBlursDistantTexelsAndKeepsNearOnes) {
  // One-texel checks of 0 and 1 (raw) on two squares facing the camera, one
  // near (a texel is wider than a pixel) and one far (a pixel covers ~100
  // texels): trilinear lookups at first hits show the checks near and
  // their mean, 1/2, far away; bilinear ones alias far away too.
  std::vector<uint8_t> checks(256 * 256);
  for (int y = 0; y < 256; ++y)
    for (int x = 0; x < 256; ++x) checks[size_t(y * 256 + x)] = (x + y) % 2 ? 255 : 0;
  ASSERT_TRUE(stbi_write_png(F("checks.png").c_str(), 256, 256, 1, checks.data(), 256));
  for (std::string filter : {"trilinear", "bilinear"}) {
    std::string tex = "<texture type=\"bitmap\" name=\"reflectance\"><string name=\"filename\" value=\"checks.png\"/>"
                      "<boolean name=\"raw\" value=\"true\"/><string name=\"filter_type\" value=\"" + filter +
                      "\"/></texture>";
    std::ofstream(F("two.xml")) << R"(<scene version="3.0.0">
      <sensor type="perspective"><float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0,0,0" target="0,0,1" up="0,1,0"/></transform>
        <film type="hdrfilm"><integer name="width" value="64"/><integer name="height" value="64"/></film></sensor>
      <shape type="rectangle"><transform name="to_world"><rotate y="1" angle="180"/><translate x="-1.05" z="0.3"/></transform>
        <bsdf type="diffuse">)" + tex + R"(</bsdf></shape>
      <shape type="rectangle"><transform name="to_world"><scale value="20"/><rotate y="1" angle="180"/><translate x="20" z="100"/></transform>
        <bsdf type="diffuse">)" + tex + R"(</bsdf></shape>
      <emitter type="constant"/></scene>)";
    auto scene = LoadScene(F("two.xml"));
    scene->Finalize();
    int near_dark = 0, near_bright = 0, far = 0, far_blurred = 0;
    for (int py = 0; py < 64; ++py)
      for (int px = 0; px < 64; ++px) {
        Ray r = scene->camera().GenerateRay(Vec2(float(px) + 0.37f, float(py) + 0.61f), {});
        auto hit = scene->Intersect(r);
        if (!hit) continue;
        float v = hit->bsdf->Albedo(hit->frame.ToLocal(-r.d), {hit->uv, Transport::kRadiance, hit->uv_width}).r;
        if (hit->t < 1) {
          near_dark += v < 0.2f, near_bright += v > 0.8f;
        } else {
          ++far;
          far_blurred += std::abs(v - 0.5f) < 0.01f;
        }
      }
    ASSERT_GT(far, 200) << filter;
    EXPECT_GT(near_dark, 20) << filter << ": the checks, near";
    EXPECT_GT(near_bright, 20) << filter << ": the checks, near";
    if (filter == "trilinear")
      EXPECT_EQ(far_blurred, far) << "far away: the mean";
    else
      EXPECT_LT(far_blurred, far / 2) << "bilinear aliases far away";
  }
}

}  // namespace
}  // namespace bdlc
