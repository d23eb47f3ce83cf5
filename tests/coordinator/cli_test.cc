// The `bdlc` executable as a user runs it: exit codes, messages, outputs.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "renderer/image/image_io.h"
#include "renderer/image/metrics.h"
#include "tests/support/bdlc_process.h"

namespace bdlc {
namespace {
namespace fs = std::filesystem;

using test::Bdlc;
using test::CommandResult;

fs::path TempDir() { return test::TempDir("cli_test"); }

TEST(Cli, RendersTheBuiltinSceneWithMetadataPngAndStats) {
  fs::path d = TempDir();
  std::string exr = (d / "out.exr").string(), stats = (d / "stats.json").string();
  CommandResult r = Bdlc("render --method pt --res 32x32 --spp 4 --seed 5 -o " + exr + " --png --stats " + stats);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ImageMetadata md;
  Image img = ReadExr(exr, &md);
  EXPECT_EQ(img.width, 32);
  EXPECT_EQ(CountNonFinite(img), 0u);
  EXPECT_EQ(md["method"], "pt");
  EXPECT_EQ(md["seed"], "5");
  EXPECT_EQ(md["filter"], "box(radius=0.5)");
  EXPECT_NE(md["settings"].find("\"spp\":4"), std::string::npos) << md["settings"];
  EXPECT_TRUE(fs::exists(d / "out.png"));
  std::ifstream in(stats);
  nlohmann::json j = nlohmann::json::parse(in);
  for (const char* key : {"method", "width", "height", "seconds", "vpls", "eye_paths_per_pixel",
                          "vps_per_pixel", "cut_size", "pairs_evaluated", "rays", "shared_bytes",
                          "nonfinite_pixels", "threads", "workers", "tiles"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["nonfinite_pixels"], 0);
  EXPECT_EQ(j["tiles"]["total"], 1);
  EXPECT_GT(j["rays"].get<uint64_t>(), 32u * 32u * 4u);
  fs::remove_all(d);
}

TEST(Cli, RendersWithBidirectionalLightcutsByDefault) {
  fs::path d = TempDir();
  std::string exr = (d / "out.exr").string(), stats = (d / "stats.json").string();
  CommandResult r = Bdlc("render --res 16x16 --vpls 2000 --eye-paths 2 -o " + exr + " --stats " + stats);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ImageMetadata md;
  Image img = ReadExr(exr, &md);
  EXPECT_EQ(md["method"], "bdlc");
  EXPECT_NE(md["settings"].find("\"c_mu\":1"), std::string::npos) << md["settings"];
  nlohmann::json j = nlohmann::json::parse(std::ifstream(stats));
  EXPECT_EQ(j["method"], "bdlc");
  EXPECT_GT(j["vps_per_pixel"].get<double>(), 0);
  EXPECT_TRUE(j.contains("pruned_subpaths_per_pixel"));
  fs::remove_all(d);
}

TEST(Cli, APreviewHoldsTheTilesFinishedWhenItWasTaken) {
  // Four tiles, and a day between previews: the one preview is taken when
  // the first tile is done, the rest of it black, however slow the machine.
  fs::path d = TempDir();
  std::string exr = (d / "out.exr").string(), preview = (d / "preview.exr").string();
  CommandResult r = Bdlc("render --method pt --res 32x32 --spp 4 --set tile_size=16 --threads 1 -o " + exr +
                         " --preview " + preview + " --preview-seconds 86400");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  Image p = ReadExr(preview), full = ReadExr(exr);
  ASSERT_EQ(p.width, 32);
  int finished = 0, black = 0;
  for (int ty = 0; ty < 2; ++ty)
    for (int tx = 0; tx < 2; ++tx) {
      bool same = true, dark = true;
      for (int y = 16 * ty; y < 16 * ty + 16; ++y)
        for (int x = 16 * tx; x < 16 * tx + 16; ++x) {
          same = same && p.at(x, y) == full.at(x, y);
          dark = dark && p.at(x, y) == Color();
        }
      finished += same && !dark;
      black += dark;
    }
  EXPECT_EQ(finished, 1) << "the first tile, as rendered";
  EXPECT_EQ(black, 3) << "the tiles not yet rendered";
  fs::remove_all(d);
}

TEST(Cli, VplMethodWithThePaperConfigRendersAndReportsItsCuts) {
  fs::path d = TempDir();
  std::string exr = (d / "vpl.exr").string(), stats = (d / "vpl.json").string();
  std::string paper = std::string(BDLC_SOURCE_DIR) + "/configs/paper.yaml";
  CommandResult r = Bdlc("render -c " + paper +
                         " --set vpls=3000 --eye-paths 2 --res 16x16 -o " + exr + " --stats " + stats);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(stats);
  nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["method"], "vpl");
  EXPECT_GE(j["vpls"].get<int>(), 3000);
  EXPECT_GT(j["cut_size"]["mean"].get<double>(), 0);
  EXPECT_GT(j["pairs_evaluated"].get<uint64_t>(), 0u);
  EXPECT_EQ(j["settings"]["error"].get<double>(), 0.019999999552965164);
  EXPECT_EQ(j["settings"]["max_cut"], 20000);
  EXPECT_EQ(j["nonfinite_pixels"], 0);
  EXPECT_GT(j["shared_bytes"].get<uint64_t>(), 0u);
  EXPECT_EQ(j["settings"]["cut"], "pixel");
  // Two eye paths per pixel, nearly all of which hit the box: up to 2 VPSs.
  EXPECT_GT(j["vps_per_pixel"].get<double>(), 1.5);
  EXPECT_LE(j["vps_per_pixel"].get<double>(), 2.0);
  // The clamp as derived: C_clamp = L_a / (800 I_avg), both estimated here.
  const nlohmann::json& c = j["clamp"];
  EXPECT_EQ(c["adaptation_source"], "auto");
  EXPECT_EQ(c["c_clamp_source"], "auto");
  double la = c["adaptation_luminance"].get<double>(), i_avg = c["i_avg"].get<double>();
  EXPECT_GT(la, 0.01);  // the built-in box's walls: about 0.08
  EXPECT_NEAR(c["c_clamp"].get<double>(), la / (800 * i_avg), 1e-6 * la / i_avg);
  EXPECT_GE(j["light_vertices"].get<uint64_t>(), j["vpls"].get<uint64_t>());
  r = Bdlc("render -c " + paper + " --set vpls=300 --set adaptation=0.5 --set clamp=off " +
           "--eye-paths 1 --res 8x8 -o " + exr + " --stats " + stats);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream again(stats);
  nlohmann::json k = nlohmann::json::parse(again);
  EXPECT_EQ(k["clamp"]["adaptation_source"], "given");
  EXPECT_EQ(k["clamp"]["adaptation_luminance"].get<double>(), 0.5);
  EXPECT_EQ(k["clamp"]["c_clamp"], "off");
  EXPECT_EQ(k["clamp"]["c_clamp_source"], "off");
  fs::remove_all(d);
}

TEST(Cli, SameSeedSameImage) {
  fs::path d = TempDir();
  std::string a = (d / "a.exr").string(), b = (d / "b.exr").string();
  ASSERT_EQ(Bdlc("render --method pt --res 24x24 --spp 2 --threads 1 -o " + a).exit_code, 0);
  ASSERT_EQ(Bdlc("render --method pt --res 24x24 --spp 2 --threads 2 --set tile_size=5 -o " + b).exit_code, 0);
  Image ia = ReadExr(a), ib = ReadExr(b);
  for (size_t i = 0; i < ia.pixels.size(); ++i) ASSERT_EQ(ia.pixels[i], ib.pixels[i]);
  fs::remove_all(d);
}

TEST(Cli, MalformedSceneFailsWithFileAndLine) {
  fs::path scene = fs::path(BDLC_SOURCE_DIR) / "tests/renderer/scene/corpus/bad_float.xml";
  CommandResult r = Bdlc("render " + scene.string() + " -o /dev/null");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("bad_float.xml:4"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("malformed number"), std::string::npos) << r.output;
}

TEST(Cli, EveryMalformedSceneOfTheCorpusExitsNonZeroNamingItsLine) {
  fs::path corpus = fs::path(BDLC_SOURCE_DIR) / "tests/renderer/scene/corpus";
  int checked = 0;
  for (const auto& e : fs::directory_iterator(corpus)) {
    if (e.path().extension() != ".xml") continue;
    CommandResult r = Bdlc("render " + e.path().string() + " -o /dev/null");
    EXPECT_EQ(r.exit_code, 1) << e.path() << ": " << r.output;
    // "file.xml:LINE:" or, for errors inside a mesh file, "mesh-file: ..."
    std::regex located(R"([A-Za-z_0-9.]+\.(xml:[0-9]+|obj|ply): )");
    EXPECT_TRUE(std::regex_search(r.output, located)) << e.path() << ": " << r.output;
    EXPECT_NE(r.output.find("bdlc: error:"), std::string::npos) << r.output;
    ++checked;
  }
  EXPECT_GE(checked, 30);
}

TEST(Cli, BadSettingsAreRejectedByNameWithTheirExitCode) {
  // On the command line a bad setting is a usage error (2); in a config
  // file it is bad input (1) and names the file and line.
  CommandResult r = Bdlc("render --set sppp=4 -o /dev/null");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown setting 'sppp'"), std::string::npos) << r.output;
  r = Bdlc("render --res 12 -o /dev/null");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("WIDTHxHEIGHT"), std::string::npos) << r.output;
  fs::path d = TempDir();
  std::ofstream(d / "c.yaml") << "spp: 4\nmax_cuts: 20000\n";
  r = Bdlc("render -c " + (d / "c.yaml").string() + " -o /dev/null");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("c.yaml:2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("unknown setting 'max_cuts'"), std::string::npos) << r.output;
  std::ofstream(d / "m.yaml") << "method: nope\n";
  r = Bdlc("render -c " + (d / "m.yaml").string() + " -o /dev/null");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("m.yaml:1"), std::string::npos) << r.output;
  r = Bdlc("render --method vpl --error 1.5 -o /dev/null");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("setting 'error'"), std::string::npos) << r.output;
  r = Bdlc("render --method mlt -o /dev/null");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("'mlt' is not available (available: pt, bdpt, vpl, bdlc, bdlc-kk"),
            std::string::npos)
      << r.output;
  r = Bdlc("render --method bdlc --set c_mu=2 --res 8x8 -o /dev/null");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("c_mu = 2 exceeds c_d = 1"), std::string::npos) << r.output;
  fs::remove_all(d);
}

TEST(Cli, EveryUsageErrorExitsTwo) {
  // README: 2 = usage. CLI11's own codes (105-114) must not leak out.
  for (const char* args : {"render --method foo", "render --bogus-flag", "render --spp abc",
                           "render -D novalue", "render --set noequals", "frobnicate", "",
                           "compare only-one.exr", "render --log-level loud"}) {
    CommandResult r = Bdlc(std::string(args) + " -o /dev/null");
    EXPECT_EQ(r.exit_code, 2) << "bdlc " << args << ": " << r.output;
    EXPECT_FALSE(r.output.empty()) << "bdlc " << args;
  }
  EXPECT_EQ(Bdlc("render --help").exit_code, 0);
  EXPECT_EQ(Bdlc("--help").exit_code, 0);
  EXPECT_EQ(Bdlc("render /nonexistent/scene.xml -o /dev/null").exit_code, 1);
}

TEST(Cli, CompareReportsMetricsAndRefusesSizeMismatch) {
  fs::path d = TempDir();
  std::string a = (d / "a.exr").string(), b = (d / "b.exr").string();
  ASSERT_EQ(Bdlc("render --method pt --res 16x16 --spp 2 -o " + a).exit_code, 0);
  ASSERT_EQ(Bdlc("render --method pt --res 16x8 --spp 2 -o " + b).exit_code, 0);
  CommandResult self = Bdlc("compare --json " + a + " " + a);
  ASSERT_EQ(self.exit_code, 0) << self.output;
  nlohmann::json j = nlohmann::json::parse(self.output);
  EXPECT_EQ(j["relmse"], 0.0);
  EXPECT_EQ(j["energy_ratio"], 1.0);
  CommandResult text = Bdlc("compare " + a + " " + a);
  EXPECT_NE(text.output.find("relMSE"), std::string::npos);
  CommandResult mismatch = Bdlc("compare " + a + " " + b);
  EXPECT_EQ(mismatch.exit_code, 1);
  EXPECT_NE(mismatch.output.find("16x16"), std::string::npos) << mismatch.output;
  EXPECT_NE(mismatch.output.find("16x8"), std::string::npos) << mismatch.output;
  fs::remove_all(d);
}

TEST(Cli, CompareOfSeveralRendersSplitsBiasFromNoise) {
  // Two runs 1 ± 0.1 around a reference of 1, plus a bias of 0.2: their
  // mean is 1.2 (bias² 0.04 / 1.01), their variance 0.02 (noise 0.02 / 1.01).
  fs::path d = TempDir();
  Image a(1, 1), b(1, 1), ref(1, 1);
  ref.at(0, 0) = Color(1.f);
  a.at(0, 0) = Color(1.3f);
  b.at(0, 0) = Color(1.1f);
  WriteExr((d / "a.exr").string(), a);
  WriteExr((d / "b.exr").string(), b);
  WriteExr((d / "ref.exr").string(), ref);
  CommandResult r = Bdlc("compare --json " + (d / "a.exr").string() + " " + (d / "b.exr").string() +
                         " " + (d / "ref.exr").string() + " --mean " + (d / "mean.exr").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  nlohmann::json j = nlohmann::json::parse(r.output);
  EXPECT_NEAR(j["energy_ratio"].get<double>(), 1.2, 1e-5);
  EXPECT_EQ(j["bias_noise"]["runs"], 2);
  EXPECT_NEAR(j["bias_noise"]["noise"].get<double>(), 0.02 / 1.01, 1e-5);
  EXPECT_NEAR(j["bias_noise"]["bias2"].get<double>(), (0.04 - 0.01) / 1.01, 1e-5);
  EXPECT_NEAR(j["bias_noise"]["mean_relmse"].get<double>(), (0.09 + 0.01) / 2 / 1.01, 1e-5);
  EXPECT_NEAR(ReadExr((d / "mean.exr").string()).at(0, 0).g, 1.2f, 1e-6f);
  fs::remove_all(d);
}

TEST(Cli, CompareOfTwoDifferentImagesPrintsTheirKnownMetrics) {
  // Grey pixels: the image is 1.1 and 0.1 where the reference is 1 and 0,
  // and one image pixel is NaN (left out of the errors, counted).
  fs::path d = TempDir();
  Image img(3, 1), ref(3, 1);
  ref.at(0, 0) = Color(1.f);
  img.at(0, 0) = Color(1.1f);
  img.at(1, 0) = Color(0.1f);
  img.at(2, 0) = Color(NAN, 0.f, 0.f);
  WriteExr((d / "img.exr").string(), img);
  WriteExr((d / "ref.exr").string(), ref);
  CommandResult r = Bdlc("compare --json " + (d / "img.exr").string() + " " + (d / "ref.exr").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  nlohmann::json j = nlohmann::json::parse(r.output);
  // relMSE = mean of (x − r)² / (r² + 0.01): (0.01/1.01 + 0.01/0.01) / 2.
  EXPECT_NEAR(j["relmse"].get<double>(), (0.01 / 1.01 + 1.0) / 2, 1e-6);
  EXPECT_NEAR(j["rmse"].get<double>(), 0.1, 1e-6);
  EXPECT_NEAR(j["max_abs_error"].get<double>(), 0.1, 1e-6);
  EXPECT_NEAR(j["energy_ratio"].get<double>(), 1.2, 1e-5);  // means 1.2/2 and 1/2
  EXPECT_EQ(j["nonfinite_pixels"].get<int>(), 1);
  EXPECT_EQ(j["reference_nonfinite_pixels"].get<int>(), 0);
  fs::remove_all(d);
}

TEST(Cli, CompareWithAMaskCoversOnlyItsBrightPixels) {
  // Two regions: the image is 0.5 of the reference where the mask is
  // bright (one pixel at 1, one at 0.6), exact elsewhere (0.4 and 0: out).
  fs::path d = TempDir();
  Image img(4, 1), ref(4, 1), mask(4, 1);
  for (int x = 0; x < 4; ++x) ref.at(x, 0) = Color(2.f);
  img.at(0, 0) = Color(1.f), img.at(1, 0) = Color(1.f), img.at(2, 0) = Color(2.f), img.at(3, 0) = Color(2.f);
  mask.at(0, 0) = Color(1.f), mask.at(1, 0) = Color(0.6f), mask.at(2, 0) = Color(0.4f);
  for (const char* name : {"img", "ref", "mask"})
    WriteExr((d / (std::string(name) + ".exr")).string(), name[0] == 'i' ? img : name[0] == 'r' ? ref : mask);
  CommandResult r = Bdlc("compare --json " + (d / "img.exr").string() + " " + (d / "ref.exr").string() + " --mask " +
                         (d / "mask.exr").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  nlohmann::json j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["mask"]["pixels"].get<int>(), 2);
  EXPECT_NEAR(j["energy_ratio"].get<double>(), 0.5, 1e-6);
  EXPECT_NEAR(j["rmse"].get<double>(), 1.0, 1e-6);
  // An empty region, or a mask of another size, is bad input.
  Image dark(4, 1), small(2, 1);
  WriteExr((d / "dark.exr").string(), dark);
  WriteExr((d / "small.exr").string(), small);
  for (const char* bad : {"dark.exr", "small.exr"}) {
    CommandResult e = Bdlc("compare " + (d / "img.exr").string() + " " + (d / "ref.exr").string() + " --mask " +
                           (d / bad).string());
    EXPECT_EQ(e.exit_code, 1) << bad << ": " << e.output;
    EXPECT_NE(e.output.find(bad), std::string::npos) << e.output;
  }
  fs::remove_all(d);
}

}  // namespace
}  // namespace bdlc
