// Scene loading: every malformed file of the corpus fails with a message
// naming file and line; valid constructs load; the public scenes load.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include "renderer/core/error.h"
#include "renderer/lights/area_light.h"
#include "renderer/scene/loader/mitsuba_xml.h"
#include "renderer/scene/loader/scene_loader.h"
#include "renderer/scene/spectrum.h"
#include "tests/support/test_scenes.h"

namespace bdlc {
namespace {
namespace fs = std::filesystem;

fs::path CorpusDir() { return fs::path(BDLC_SOURCE_DIR) / "tests/renderer/scene/corpus"; }

std::vector<fs::path> CorpusFiles() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(CorpusDir()))
    if (e.path().extension() == ".xml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

class MalformedScene : public ::testing::TestWithParam<fs::path> {};

TEST_P(MalformedScene, FailsWithFileLineAndReason) {
  const fs::path& file = GetParam();
  std::ifstream in(file);
  std::string first;
  std::getline(in, first);
  // First line: <!-- expect: LINE: message --> or <!-- expect: FILE: message -->
  std::smatch m;
  ASSERT_TRUE(std::regex_search(first, m, std::regex(R"(expect: ([^:]+): (.*) -->)")))
      << file << " lacks an expect comment";
  std::string where = m[1], message = m[2];
  std::string expected_where = std::all_of(where.begin(), where.end(), ::isdigit)
                                   ? file.filename().string() + ":" + where
                                   : where;
  try {
    auto scene = LoadScene(file.string());
    FAIL() << file << " loaded without error";
  } catch (const InputError& e) {
    std::string what = e.what();
    EXPECT_NE(what.find(expected_where), std::string::npos)
        << "message does not name " << expected_where << ": " << what;
    EXPECT_NE(what.find(message), std::string::npos) << "message lacks '" << message << "': " << what;
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, MalformedScene, ::testing::ValuesIn(CorpusFiles()),
                         [](const auto& info) {
                           std::string n = info.param.stem().string();
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

TEST(SceneLoader, CamelCaseNamesOfVersion06AreUpgraded) {
  EXPECT_EQ(CamelToSnake("toWorld"), "to_world");
  EXPECT_EQ(CamelToSnake("intIOR"), "int_ior");
  EXPECT_EQ(CamelToSnake("specularReflectance"), "specular_reflectance");
  EXPECT_EQ(CamelToSnake("alphaU"), "alpha_u");
  EXPECT_EQ(CamelToSnake("fov"), "fov");
  auto scene = LoadSceneFromString(R"(<scene version="0.5.0">
    <sensor type="perspective">
      <string name="fovAxis" value="y"/>
      <float name="nearClip" value="0.5"/>
      <transform name="toWorld"><lookAt origin="0,0,5" target="0,0,0" up="0,1,0"/></transform>
      <film type="hdrfilm"><integer name="width" value="20"/><integer name="height" value="10"/></film>
    </sensor>
    <shape type="sphere"><bsdf type="roughplastic"><float name="intIOR" value="1.6"/>
      <rgb name="diffuseReflectance" value="0.3"/></bsdf></shape>
    <emitter type="constant"/>
  </scene>)",
                                   "v06.xml", ".");
  EXPECT_EQ(scene->camera().params().fov_axis, CameraParams::FovAxis::kY);
  EXPECT_FLOAT_EQ(scene->camera().params().near_clip, 0.5f);
  EXPECT_EQ(scene->camera().width(), 20);
}

TEST(SceneLoader, DefaultsAndDefinesSubstitute) {
  std::string xml = R"(<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="24"/>
    <sensor type="perspective">
      <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
      <film type="hdrfilm"><integer name="width" value="$res"/><integer name="height" value="$res"/></film>
    </sensor>
    <emitter type="constant"/>
  </scene>)";
  auto a = LoadSceneFromString(xml, "d.xml", ".");
  EXPECT_EQ(a->hints().spp, 16);
  EXPECT_EQ(a->camera().width(), 24);
  auto b = LoadSceneFromString(xml, "d.xml", ".", {{{"spp", "4"}}, false});
  EXPECT_EQ(b->hints().spp, 4);
}

TEST(SceneLoader, LenientSkipsWhatIsUnsupportedWarningOncePerKind) {
  std::string xml = R"(<scene version="3.0.0">
    <sensor type="perspective"><float name="exposure_bias" value="1"/></sensor>
    <shape type="sphere">
      <bsdf type="coating"><bsdf type="diffuse"/></bsdf>
    </shape>
    <shape type="sphere">
      <bsdf type="coating"><bsdf type="diffuse"/></bsdf>
    </shape>
    <shape type="sphere">
      <bsdf type="coating"><bsdf type="diffuse"/></bsdf>
    </shape>
    <shape type="instance"/>
    <emitter type="constant"/>
  </scene>)";
  EXPECT_THROW(LoadSceneFromString(xml, "l.xml", "."), InputError);
  std::ostringstream log;
  auto previous = spdlog::default_logger();
  spdlog::set_default_logger(std::make_shared<spdlog::logger>("test", std::make_shared<spdlog::sinks::ostream_sink_st>(log)));
  auto scene = LoadSceneFromString(xml, "l.xml", ".", {{}, true});
  spdlog::set_default_logger(previous);
  EXPECT_EQ(scene->shapes().size(), 3u);
  std::string out = log.str();
  // One line per kind: three coatings, one instance, one sensor parameter.
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 3) << out;
  EXPECT_NE(out.find("l.xml:4: <bsdf>: BSDF type 'coating' is not supported yet; using its nested BSDF (3 times, the first here"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("shape type 'instance' is not supported yet (1 time"), std::string::npos) << out;
  EXPECT_NE(out.find("ignoring parameter 'exposure_bias'"), std::string::npos) << out;
}

TEST(SceneLoader, ASceneWithoutAnyLightIsAnError) {
  // It would render black: refused, lenient or not, naming the file.
  std::string xml = R"(<scene version="3.0.0"><sensor type="perspective"/><shape type="sphere"/></scene>)";
  for (bool lenient : {false, true}) {
    try {
      LoadSceneFromString(xml, "dark.xml", ".", {{}, lenient});
      ADD_FAILURE() << "loaded a scene without light";
    } catch (const InputError& e) {
      std::string m = e.what();
      EXPECT_NE(m.find("dark.xml:1"), std::string::npos) << m;
      EXPECT_NE(m.find("the scene has no light"), std::string::npos) << m;
    }
  }
}

TEST(SceneLoader, NoLightLeftAfterSkippingIsAnErrorNamingWhatWasSkipped) {
  // Lenient or not, a render without light is refused rather than black.
  std::string xml = R"(<scene version="0.6.0">
    <sensor type="perspective"/>
    <shape type="rectangle"/>
    <emitter type="collimated"><spectrum name="power" value="3"/></emitter>
  </scene>)";
  for (bool lenient : {false, true}) {
    try {
      LoadSceneFromString(xml, "s.xml", ".", {{}, lenient});
      ADD_FAILURE() << "loaded a scene without light";
    } catch (const InputError& e) {
      std::string m = e.what();
      EXPECT_NE(m.find("collimated"), std::string::npos) << m;
      if (lenient) {
        EXPECT_NE(m.find("no light is left after skipping"), std::string::npos) << m;
      }
    }
  }
}

TEST(SceneLoader, ReferencesMayPrecedeDefinitions) {
  auto scene = LoadSceneFromString(R"(<scene version="3.0.0">
    <sensor type="perspective"/>
    <shape type="sphere"><ref id="m"/><ref id="glow"/></shape>
    <bsdf type="diffuse" id="m"/>
    <emitter type="area" id="glow"><rgb name="radiance" value="2"/></emitter>
  </scene>)",
                                   "r.xml", ".");
  ASSERT_EQ(scene->shapes().size(), 1u);
  EXPECT_EQ(scene->shapes()[0].light, 0);
}

TEST(Spectrum, MatchesMitsuba3RgbOfTheCornellBoxReflectances) {
  // mitsuba-data's cbox: fragments/bsdfs-rgb.xml holds Mitsuba 3's RGB of
  // the spectra in bsdfs-spectral.xml.
  std::vector<SpectrumSample> red = {
      {400, 0.04f},  {404, 0.046f}, {408, 0.048f}, {412, 0.053f}, {416, 0.049f}, {420, 0.05f},
      {424, 0.053f}, {428, 0.055f}, {432, 0.057f}, {436, 0.056f}, {440, 0.059f}, {444, 0.057f},
      {448, 0.061f}, {452, 0.061f}, {456, 0.06f},  {460, 0.062f}, {464, 0.062f}, {468, 0.062f},
      {472, 0.061f}, {476, 0.062f}, {480, 0.06f},  {484, 0.059f}, {488, 0.057f}, {492, 0.058f},
      {496, 0.058f}, {500, 0.058f}, {504, 0.056f}, {508, 0.055f}, {512, 0.056f}, {516, 0.059f},
      {520, 0.057f}, {524, 0.055f}, {528, 0.059f}, {532, 0.059f}, {536, 0.058f}, {540, 0.059f},
      {544, 0.061f}, {548, 0.061f}, {552, 0.063f}, {556, 0.063f}, {560, 0.067f}, {564, 0.068f},
      {568, 0.072f}, {572, 0.08f},  {576, 0.09f},  {580, 0.099f}, {584, 0.124f}, {588, 0.154f},
      {592, 0.192f}, {596, 0.255f}, {600, 0.287f}, {604, 0.349f}, {608, 0.402f}, {612, 0.443f},
      {616, 0.487f}, {620, 0.513f}, {624, 0.558f}, {628, 0.584f}, {632, 0.62f},  {636, 0.606f},
      {640, 0.609f}, {644, 0.651f}, {648, 0.612f}, {652, 0.61f},  {656, 0.65f},  {660, 0.638f},
      {664, 0.627f}, {668, 0.62f},  {672, 0.63f},  {676, 0.628f}, {680, 0.642f}, {684, 0.639f},
      {688, 0.657f}, {692, 0.639f}, {696, 0.635f}, {700, 0.642f}};
  Color c = SpectrumToRgb(red);
  EXPECT_NEAR(c.r, 0.570068f, 0.01f * 0.570068f);
  EXPECT_NEAR(c.g, 0.0430135f, 0.005f);
  EXPECT_NEAR(c.b, 0.0443706f, 0.005f);
  // A constant spectrum has Y equal to its value (equal-energy normalisation).
  std::vector<SpectrumSample> flat = {{360, 0.5f}, {830, 0.5f}};
  EXPECT_NEAR(SpectrumToXyz(flat).y, 0.5f, 1e-3f);
}

TEST(SharedScenes, LoadWithEveryShapeAndLight) {
  std::string dir = test::SharedScenes();
  if (dir.empty()) GTEST_SKIP() << "../shared/scenes is absent: public scenes not tested";
  struct Expect {
    const char* file;
    size_t min_shapes, lights;
  } cases[] = {{"cbox-mitsuba06/cbox.xml", 8, 1},      {"cbox-mitsuba3/cbox.xml", 8, 1},
               {"cbox-mitsuba3/cbox-rgb.xml", 8, 1},   {"cbox-mitsuba3/cbox-spectral.xml", 8, 1},
               {"spaceship/spaceship.xml", 80, 5},     {"matpreview/matpreview.xml", 3, 1}};
  for (const Expect& e : cases) {
    SCOPED_TRACE(e.file);
    auto scene = LoadScene(dir + "/" + e.file);
    EXPECT_GE(scene->shapes().size(), e.min_shapes);
    EXPECT_EQ(scene->lights().size(), e.lights);
    scene->Finalize();
    EXPECT_FALSE(scene->bounds().Empty());
  }
}

TEST(SharedScenes, Mitsuba06CornellBoxLightIsUpsideDown) {
  std::string dir = test::SharedScenes();
  if (dir.empty()) GTEST_SKIP() << "../shared/scenes is absent";
  auto scene = LoadScene(dir + "/cbox-mitsuba06/cbox.xml");
  scene->Finalize();
  // rotate 180° about x, then translate (0, 1020, 550): y = 1020 - 548.8.
  const Shape* light = nullptr;
  for (const Shape& s : scene->shapes())
    if (s.light >= 0) light = &s;
  ASSERT_NE(light, nullptr);
  for (const Vec3& p : light->mesh()->positions) EXPECT_NEAR(p.y, 471.2f, 1e-3f);
  const TriangleMesh& m = *light->mesh();
  Vec3 n = Cross(m.positions[m.indices[1]] - m.positions[m.indices[0]],
                 m.positions[m.indices[2]] - m.positions[m.indices[0]]);
  EXPECT_GT(n.y, 0) << "the luminaire faces the ceiling";
  EXPECT_EQ(scene->hints().max_depth, 10);
}

}  // namespace
}  // namespace bdlc
