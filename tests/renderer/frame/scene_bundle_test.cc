// The scene bundle: a scene and every file it names, rebuilt from bytes
// alone into the same image.
#include "renderer/frame/scene_bundle.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "renderer/core/error.h"
#include "renderer/image/image_io.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_scenes.h"

namespace bdlc {
namespace {
namespace fs = std::filesystem;

Image Render(Scene& scene) {
  CameraParams cp = scene.camera().params();
  cp.width = cp.height = 16;
  scene.SetCamera(cp);
  scene.Finalize();
  return test::RenderPt(scene, {.spp = 4, .max_depth = -1, .rr_depth = 5, .seed = 9});
}

// A scene that names files every way: an include in a subfolder (whose own
// file names resolve against the main scene's folder, as the loader
// does), a mesh and an environment map.
fs::path WriteScene(const fs::path& dir) {
  fs::create_directories(dir / "parts");
  std::ofstream(dir / "parts" / "lights.xml") << R"(<scene version="3.0.0">
      <emitter type="envmap"><string name="filename" value="sky.exr"/></emitter>
    </scene>)";
  Image sky(8, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 8; ++x) sky.at(x, y) = Color(0.5f + x * 0.1f, 0.6f, 1.f - y * 0.2f);
  WriteExr((dir / "sky.exr").string(), sky);
  std::ofstream(dir / "box.obj") << "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nf 1 2 3 4\n";
  std::ofstream(dir / "main.xml") << test::SceneXml(
      R"(<include filename="parts/lights.xml"/>
         <shape type="obj"><string name="filename" value="box.obj"/><bsdf type="diffuse"/></shape>
         <shape type="sphere"><point name="center" x="0" y="0" z="0.5"/><float name="radius" value="0.4"/></shape>)",
      16, 16, R"(<lookat origin="0,-2,3" target="0,0,0" up="0,0,1"/>)", 40);
  return dir / "main.xml";
}

TEST(SceneBundle, HoldsEveryFileTheSceneNamesAndRebuildsTheSameImageWithoutThem) {
  fs::path dir = test::TempDir("bundle_src"), cache = test::TempDir("bundle_cache");
  std::string xml = WriteScene(dir / "scene").string();
  SceneBundle b = BundleScene(xml);
  ASSERT_EQ(b.files.size(), 4u);  // main.xml, parts/lights.xml, sky.exr, box.obj
  for (const BundleFile& f : b.files) EXPECT_EQ(f.sha256, Sha256Hex(f.bytes)) << f.path;
  EXPECT_EQ(b.Digest(), BundleScene(xml).Digest()) << "same scene, same identity";
  Image direct = Render(*LoadScene(xml));

  // The worker's side: bytes only, the source folder gone.
  SceneBundle wire = DeserializeSceneBundle(SerializeSceneBundle(b));
  EXPECT_EQ(wire.Digest(), b.Digest());
  fs::remove_all(dir);
  Image rebuilt = Render(*LoadBundledScene(wire, cache.string()));
  ASSERT_EQ(rebuilt.pixels.size(), direct.pixels.size());
  for (size_t i = 0; i < direct.pixels.size(); ++i) ASSERT_EQ(rebuilt.pixels[i], direct.pixels[i]) << i;
  // A second load reuses the cache.
  Image again = Render(*LoadBundledScene(wire, cache.string()));
  EXPECT_EQ(again.pixels, direct.pixels);
  fs::remove_all(cache);
}

TEST(SceneBundle, ChangedContentChangesTheDigestAndCorruptionIsRefused) {
  fs::path dir = test::TempDir("bundle_digest");
  std::string xml = WriteScene(dir / "scene").string();
  SceneBundle a = BundleScene(xml);
  std::ofstream(dir / "scene" / "box.obj") << "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1.5 0\nf 1 2 3 4\n";
  EXPECT_NE(BundleScene(xml).Digest(), a.Digest());
  SceneLoadOptions defined;
  defined.defines["spp"] = "3";
  EXPECT_NE(BundleScene(xml, defined).Digest(), a.Digest());

  std::string bytes = SerializeSceneBundle(a);
  std::string flipped = bytes;
  flipped[bytes.size() - 10] ^= 0x20;  // inside the last file
  EXPECT_THROW(DeserializeSceneBundle(flipped), InputError);
  EXPECT_THROW(DeserializeSceneBundle(bytes.substr(0, bytes.size() / 2)), InputError);
  EXPECT_THROW(DeserializeSceneBundle(bytes + "x"), InputError);
  EXPECT_THROW(DeserializeSceneBundle("garbage"), InputError);
  fs::remove_all(dir);
}

TEST(SceneBundle, TheShippedHardLightingScenesBundle) {
  std::string xml = std::string(BDLC_SOURCE_DIR) + "/scenes/hard-lighting/sun-window.xml";
  SceneBundle b = BundleScene(xml);
  EXPECT_EQ(b.files.size(), 7u);  // the XML and six meshes
  EXPECT_GT(b.bytes(), 1000u);
}

TEST(SceneBundle, PublicScenesWithIncludesRebuildTheSameImage) {
  std::string dir = test::SharedScenes();
  if (dir.empty()) GTEST_SKIP() << "../shared/scenes is absent: public scenes not bundled";
  fs::path cache = test::TempDir("bundle_public");
  std::string xml = dir + "/cbox-mitsuba3/cbox-rgb.xml";  // fragments by <include>, OBJ meshes
  SceneBundle b = BundleScene(xml);
  EXPECT_GT(b.files.size(), 3u);
  Image direct = Render(*LoadScene(xml));
  Image rebuilt = Render(*LoadBundledScene(DeserializeSceneBundle(SerializeSceneBundle(b)), cache.string()));
  EXPECT_EQ(rebuilt.pixels, direct.pixels);
  fs::remove_all(cache);
}

}  // namespace
}  // namespace bdlc
