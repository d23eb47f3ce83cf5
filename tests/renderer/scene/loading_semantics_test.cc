// What a Mitsuba scene means, beyond parsing: transform order, one mesh
// through every file format, checkerboard textures.
#include <zlib.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "renderer/image/metrics.h"
#include "renderer/scene/loader/scene_loader.h"
#include "renderer/textures/texture.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_scenes.h"

namespace bdlc {
namespace {
namespace fs = std::filesystem;

Bounds3 BoundsWith(const std::string& transform) {
  auto scene = test::LoadXml(test::SceneXml(
      R"(<shape type="rectangle"><transform name="to_world">)" + transform +
          R"(</transform><bsdf type="diffuse"/></shape><emitter type="constant"/>)",
      4, 4, R"(<lookat origin="0,0,5" target="0,0,0" up="0,1,0"/>)", 30));
  return scene->bounds();
}

TEST(MitsubaSemantics, TransformsApplyInTheOrderWritten) {
  // Each element acts after those before it: scale-then-translate moves the
  // scaled square; translate-then-scale scales the moved one too.
  Bounds3 a = BoundsWith(R"(<scale x="2"/><translate x="1"/>)");
  EXPECT_NEAR(a.lo.x, -1, 1e-5);
  EXPECT_NEAR(a.hi.x, 3, 1e-5);
  Bounds3 b = BoundsWith(R"(<translate x="1"/><scale x="2"/>)");
  EXPECT_NEAR(b.lo.x, 0, 1e-5);
  EXPECT_NEAR(b.hi.x, 4, 1e-5);
  // A rotation by +90° about z takes +x to +y (right-handed), then the
  // translation moves it along x: the square [-1,1]² × {0} ends up at
  // x ∈ [2, 4] only if the translation came last.
  Bounds3 c = BoundsWith(R"(<scale x="1" y="0.5"/><rotate z="1" angle="90"/><translate x="3"/>)");
  EXPECT_NEAR(c.lo.x, 2.5, 1e-5);
  EXPECT_NEAR(c.hi.x, 3.5, 1e-5);
  EXPECT_NEAR(c.lo.y, -1, 1e-5);
  EXPECT_NEAR(c.hi.y, 1, 1e-5);
}

// An octahedron with smooth normals, written in each format.
const float kPositions[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
const uint32_t kFaces[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                               {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};

void WriteObj(const fs::path& p) {
  std::ofstream o(p);
  for (const auto& v : kPositions) o << "v " << v[0] << " " << v[1] << " " << v[2] << "\n";
  for (const auto& v : kPositions) o << "vn " << v[0] << " " << v[1] << " " << v[2] << "\n";
  for (const auto& f : kFaces)
    o << "f " << f[0] + 1 << "//" << f[0] + 1 << " " << f[1] + 1 << "//" << f[1] + 1 << " "
      << f[2] + 1 << "//" << f[2] + 1 << "\n";
}

void WritePly(const fs::path& p, bool binary) {
  std::ofstream o(p, std::ios::binary);
  o << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\n"
    << "element vertex 6\nproperty float x\nproperty float y\nproperty float z\n"
    << "property float nx\nproperty float ny\nproperty float nz\n"
    << "element face 8\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& v : kPositions) {
    if (binary) {
      for (int k = 0; k < 6; ++k) o.write(reinterpret_cast<const char*>(&v[k % 3]), 4);
    } else {
      o << v[0] << " " << v[1] << " " << v[2] << " " << v[0] << " " << v[1] << " " << v[2] << "\n";
    }
  }
  for (const auto& f : kFaces) {
    if (binary) {
      uint8_t n = 3;
      o.write(reinterpret_cast<const char*>(&n), 1);
      for (uint32_t i : f) {
        int32_t j = int32_t(i);
        o.write(reinterpret_cast<const char*>(&j), 4);
      }
    } else {
      o << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
    }
  }
}

// Mitsuba's serialized format, version 4: magic, version, then one zlib
// stream of flags (normals, single precision), name, counts, positions,
// normals and indices, all little-endian.
void WriteSerialized(const fs::path& p) {
  std::string raw;
  auto put = [&](const void* d, size_t n) { raw.append(static_cast<const char*>(d), n); };
  uint32_t flags = 0x0001 | 0x1000;
  put(&flags, 4);
  put("octahedron", 11);
  uint64_t nv = 6, nt = 8;
  put(&nv, 8);
  put(&nt, 8);
  for (int pass = 0; pass < 2; ++pass)
    for (const auto& v : kPositions) put(v, 12);
  for (const auto& f : kFaces) put(f, 12);
  uLongf size = compressBound(uLong(raw.size()));
  std::string z(size, '\0');
  ASSERT_EQ(compress(reinterpret_cast<Bytef*>(z.data()), &size,
                     reinterpret_cast<const Bytef*>(raw.data()), uLong(raw.size())),
            Z_OK);
  z.resize(size);
  std::ofstream o(p, std::ios::binary);
  uint16_t header[2] = {0x041C, 4};
  o.write(reinterpret_cast<const char*>(header), 4);
  o.write(z.data(), std::streamsize(z.size()));
}

Image RenderMesh(const fs::path& dir, const std::string& type, const std::string& file,
                 const std::string& extra = "") {
  std::ofstream(dir / "scene.xml") << test::SceneXml(
      R"(<emitter type="point"><point name="position" x="2" y="3" z="4"/><rgb name="intensity" value="20"/></emitter>
         <emitter type="constant"><rgb name="radiance" value="0.1"/></emitter>
         <shape type=")" + type + R"("><string name="filename" value=")" + file + R"("/>)" + extra + R"(
           <bsdf type="roughplastic"><float name="alpha" value="0.2"/></bsdf></shape>)",
      24, 24, R"(<lookat origin="1.5,2,4" target="0,0,0" up="0,1,0"/>)", 35);
  auto scene = LoadScene((dir / "scene.xml").string(), {});
  scene->Finalize();
  return test::RenderPt(*scene, {.spp = 8, .max_depth = -1, .rr_depth = 5, .seed = 3});
}

TEST(MitsubaSemantics, OneMeshRendersTheSameFromObjPlyAndSerialized) {
  // Smooth normals included: a reader that dropped or recomputed them, or
  // flipped a winding, changes the shading.
  fs::path dir = test::TempDir("mesh_formats");
  WriteObj(dir / "m.obj");
  WritePly(dir / "m.ply", false);
  WritePly(dir / "mb.ply", true);
  WriteSerialized(dir / "m.serialized");
  Image obj = RenderMesh(dir, "obj", "m.obj");
  ASSERT_GT(MeanLuminance(obj), 0.01);
  for (auto [type, file] : {std::pair{"ply", "m.ply"}, std::pair{"ply", "mb.ply"},
                            std::pair{"serialized", "m.serialized"}}) {
    Image other = RenderMesh(dir, type, file);
    ImageMetrics m = CompareImages(other, obj);
    EXPECT_LT(m.max_abs_error, 1e-4) << file;
  }
  // The same octahedron shaded flat is another image.
  Image flat = RenderMesh(dir, "obj", "m.obj", R"(<boolean name="face_normals" value="true"/>)");
  EXPECT_GT(CompareImages(flat, obj).max_abs_error, 0.01) << "the test cannot see normals";
  fs::remove_all(dir);
}

TEST(MitsubaSemantics, CheckerboardFollowsMitsubasPatternAndUvTransform) {
  // Mitsuba's checkerboard: color0 where the fractional parts of u and v
  // are both below or both above 1/2, color1 elsewhere; to_uv scales and
  // shifts (u, v) first.
  CheckerboardTexture plain(Color(1, 0, 0), Color(0, 0, 1), Vec2(1, 1), Vec2(0, 0));
  EXPECT_EQ(plain.Eval({Vec2(0.25f, 0.25f)}), Color(1, 0, 0));
  EXPECT_EQ(plain.Eval({Vec2(0.75f, 0.75f)}), Color(1, 0, 0));
  EXPECT_EQ(plain.Eval({Vec2(0.75f, 0.25f)}), Color(0, 0, 1));
  EXPECT_EQ(plain.Eval({Vec2(0.25f, 0.75f)}), Color(0, 0, 1));
  EXPECT_EQ(plain.Eval({Vec2(1.25f, -0.75f)}), Color(1, 0, 0));  // periodic, also below 0
  // Through the XML: a rectangle (uv over [0, 1]², two checks per unit)
  // with to_uv scaling u by 4, seen square on: 8 checks across, 2 down.
  auto scene = test::LoadXml(test::SceneXml(
      R"(<emitter type="constant"><rgb name="radiance" value="1"/></emitter>
         <shape type="rectangle"><bsdf type="diffuse"><texture type="checkerboard" name="reflectance">
           <rgb name="color0" value="1, 0, 0"/><rgb name="color1" value="0, 0, 1"/>
           <transform name="to_uv"><scale x="4" y="1"/></transform></texture></bsdf></shape>)",
      64, 64, R"(<lookat origin="0,0,2" target="0,0,0" up="0,1,0"/>)", 53.13f));
  Image img = test::RenderPt(*scene, {.spp = 16, .max_depth = 2, .rr_depth = 5, .seed = 1});
  // Count red-dominant columns in a row of the image where v < 1/2.
  auto colour_at = [&](int x, int y) { return img.at(x, y); };
  int changes = 0;
  bool red = colour_at(1, 48).r > colour_at(1, 48).b;
  for (int x = 2; x < 63; ++x) {
    bool r = colour_at(x, 48).r > colour_at(x, 48).b;
    changes += r != red;
    red = r;
  }
  EXPECT_EQ(changes, 7) << "8 checks across";
  // Along v there is one change, at v = 1/2 (the image's middle row).
  bool top = colour_at(8, 8).r > colour_at(8, 8).b, bottom = colour_at(8, 56).r > colour_at(8, 56).b;
  EXPECT_NE(top, bottom);
}

TEST(MitsubaSemantics, PhongExponentAndWardRoughnessMayBeTextures) {
  // Mitsuba 0.6 takes phong's exponent and ward's alphaU/alphaV (alpha_u
  // and alpha_v) as
  // textures. A checkerboard of 10 and 1000 (phong) or of 0.3 and 0.02
  // (ward's alphaU) makes the mirror-direction value differ between the
  // two squares by the lobe's peak, (n + 2)/2π or 1/(4π αu αv cos²).
  auto scene = test::LoadXml(test::SceneXml(
      R"(<emitter type="constant"><rgb name="radiance" value="1"/></emitter>
         <shape type="rectangle"><bsdf type="phong"><texture type="checkerboard" name="exponent">
           <float name="color0" value="10"/><float name="color1" value="1000"/></texture></bsdf></shape>
         <shape type="rectangle"><bsdf type="ward"><float name="alpha_v" value="0.02"/>
           <texture type="checkerboard" name="alpha_u">
           <float name="color0" value="0.3"/><float name="color1" value="0.02"/></texture></bsdf></shape>)",
      8, 8, R"(<lookat origin="0,0,2" target="0,0,0" up="0,1,0"/>)"));
  Vec3 wo = Normalize(Vec3(0.3f, 0.2f, 1.f)), mirror(-wo.x, -wo.y, wo.z);
  BsdfContext c0{Vec2(0.25f, 0.25f)}, c1{Vec2(0.75f, 0.25f)};
  const Bsdf& phong = *scene->shapes()[0].bsdf;
  float phong_ratio = (phong.Eval(wo, mirror, c1).g - 0.5f * kInvPi * mirror.z) /
                      (phong.Eval(wo, mirror, c0).g - 0.5f * kInvPi * mirror.z);
  EXPECT_NEAR(phong_ratio, 1002.f / 12.f, 1e-2f * 1002.f / 12.f);
  const Bsdf& ward = *scene->shapes()[1].bsdf;
  float ward_ratio = (ward.Eval(wo, mirror, c1).g - 0.5f * kInvPi * mirror.z) /
                     (ward.Eval(wo, mirror, c0).g - 0.5f * kInvPi * mirror.z);
  EXPECT_NEAR(ward_ratio, 0.3f / 0.02f, 1e-2f * 15.f);
  // The bounds follow the point's own lobe: the sharp square's peak bound
  // is at least its value.
  Cone at_mirror = Cone::FromSine(mirror, 1e-3f);
  EXPECT_GE(phong.MaxEvalOverCone(wo, at_mirror, c1), phong.Eval(wo, mirror, c1).Max());
  EXPECT_GE(ward.MaxEvalOverCone(wo, at_mirror, c1), ward.Eval(wo, mirror, c1).Max());
}

}  // namespace
}  // namespace bdlc
