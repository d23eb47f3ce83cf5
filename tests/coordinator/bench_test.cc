// `bdlc bench` through the executable: the CI sweep (configs/bench/ci.yaml)
// gives a row per scene, method and budget with sane errors; an interrupted
// sweep resumes without rendering its finished runs again; a reference too
// noisy for the errors it would measure is refused; every preset is valid
// and a missing scene is skipped; bad configs are errors naming the file
// and line.
#include <filesystem>
#include <fstream>
#include <map>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/bdlc_process.h"

namespace bdlc {
namespace {
namespace fs = std::filesystem;

nlohmann::json Results(const fs::path& dir) {
  std::ifstream in(dir / "results.json");
  return nlohmann::json::parse(in);
}

TEST(Bench, TheCiSweepRecordsEveryMethodAndResumesWithoutRedoingRuns) {
  fs::path d = test::TempDir("bench_ci");
  std::string cmd = "bench " BDLC_SOURCE_DIR "/configs/bench/ci.yaml -o " + d.string() +
                    " --log-level warn --reference-cache " + (d / "cache").string();
  test::CommandResult r = test::Bdlc(cmd);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  nlohmann::json j = Results(d);
  EXPECT_GT(j["machine"]["cores"].get<int>(), 0);
  EXPECT_FALSE(j["machine"]["cpu"].get<std::string>().empty());
  ASSERT_EQ(j["references"].size(), 1u);
  double ref_noise = j["references"][0]["noise"].get<double>();
  EXPECT_GT(ref_noise, 0);
  // 5 methods × 2 budgets, 2 seeds each, every one finite and measured.
  ASSERT_EQ(j["rows"].size(), 10u);
  std::map<std::string, double> relmse;
  for (const nlohmann::json& row : j["rows"]) {
    std::string key = row["method"].get<std::string>() + "@" + row["budget_value"].get<std::string>();
    EXPECT_TRUE(row["refused"].is_null()) << key << ": " << row["refused"];
    EXPECT_EQ(row["runs"], 2) << key;
    EXPECT_EQ(row["nonfinite_pixels"], 0) << key;
    EXPECT_NEAR(row["energy_ratio"].get<double>(), 1, 0.1) << key;
    EXPECT_GT(row["seconds_total"].get<double>(), 0) << key;
    EXPECT_GE(row["bias2"].get<double>(), 0) << key;
    EXPECT_GT(row["noise"].get<double>(), 0) << key;
    EXPECT_GT(row["relmse"].get<double>(), 10 * ref_noise) << key;
    relmse[key] = row["relmse"].get<double>();
  }
  // Unbiased methods: 4× the samples, about a quarter of the error.
  EXPECT_GT(relmse["pt@16"] / relmse["pt@64"], 2.0);
  EXPECT_GT(relmse["bdpt@4"] / relmse["bdpt@16"], 2.0);
  EXPECT_GT(relmse["bdlc@4"], relmse["bdlc@16"]);
  std::ifstream csv(d / "results.csv");
  int lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, 11);
  // The report: one file, its images inline. (report_screenshot_test opens
  // it in a browser.)
  std::ifstream html_in(d / "report.html");
  std::string html((std::istreambuf_iterator<char>(html_in)), std::istreambuf_iterator<char>());
  auto count = [&](const std::string& what) {
    size_t n = 0;
    for (size_t at = html.find(what); at != std::string::npos; at = html.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("<section class=\"scene\""), 1u);
  EXPECT_EQ(count("<img src=\"data:image/png;base64,"), 1 + 2 * 5 + 3u) << "reference, 5 methods and their errors, 3 cut maps";
  EXPECT_EQ(count("src=\"http"), 0u) << "nothing from the network";
  EXPECT_NE(r.output.find("bench: builtin: at equal time"), std::string::npos) << r.output;
  for (const char* m : {"vpl", "bdlc", "bdlc-kk"})  // where the lightcut solver worked, per pixel
    EXPECT_TRUE(fs::exists(d / "runs" / (std::string("builtin-") + m + "-vpls=20000-eye_paths=16-s1.cuts.exr"))) << m;

  // Interrupted: one run's stats and the results are gone. The sweep renders
  // that run alone again, and its image is bit for bit the same.
  fs::path lost = d / "runs" / "builtin-bdlc-vpls=20000-eye_paths=16-s2.json";
  ASSERT_TRUE(fs::exists(lost));
  fs::path kept = d / "runs" / "builtin-pt-spp=16-s1.json";
  auto kept_time = fs::last_write_time(kept);
  fs::remove(lost);
  fs::remove(d / "results.json");
  r = test::Bdlc(cmd);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("21 kept from before"), std::string::npos) << r.output;
  EXPECT_EQ(fs::last_write_time(kept), kept_time);
  nlohmann::json again = Results(d);
  for (size_t i = 0; i < j["rows"].size(); ++i)
    EXPECT_EQ(again["rows"][i]["relmse"], j["rows"][i]["relmse"]) << i;
  fs::remove_all(d);
}

TEST(Bench, RunsOfOneMethodThatDifferInASettingAreTwoCurves) {
  // vpl with and without VPL importance: two curves, named by the setting
  // that tells them apart; pt, alone of its method, keeps its plain name.
  fs::path d = test::TempDir("bench_variants");
  std::ofstream(d / "sweep.yaml") << R"(scenes:
  - {name: builtin, scene: "", res: 16x16, reference: {method: pt, spp: 1024}}
runs:
  - {method: vpl, vpls: 5000, vpl_importance: "off", eye_paths: [2]}
  - {method: vpl, vpls: 5000, vpl_importance: "on", eye_paths: [2]}
  - {method: pt, spp: [16]}
seeds: 1
)";
  test::CommandResult r = test::Bdlc("bench " + (d / "sweep.yaml").string() + " -o " + (d / "out").string() +
                                     " --log-level warn --reference-cache \"\"");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream html_in(d / "out" / "report.html");
  std::string html((std::istreambuf_iterator<char>(html_in)), std::istreambuf_iterator<char>());
  EXPECT_NE(html.find("vpl vpl_importance=off"), std::string::npos);
  EXPECT_NE(html.find("vpl vpl_importance=on"), std::string::npos);
  EXPECT_EQ(html.find("pt spp="), std::string::npos) << "the budget is no part of a name";
  fs::remove_all(d);
}

TEST(Bench, RefusesAReferenceTooNoisyForTheErrorItWouldMeasure) {
  fs::path d = test::TempDir("bench_refuse");
  std::ofstream(d / "sweep.yaml") << R"(scenes:
  - {name: tiny, scene: "", res: 16x16, reference: {method: pt, spp: 8}}
runs:
  - {method: pt, spp: 64}
seeds: 2
)";
  test::CommandResult r = test::Bdlc("bench " + (d / "sweep.yaml").string() + " -o " + (d / "out").string() +
                                     " --log-level warn --reference-cache ''");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  nlohmann::json row = Results(d / "out")["rows"][0];
  ASSERT_TRUE(row["refused"].is_string());
  EXPECT_NE(row["refused"].get<std::string>().find("scene 'tiny'"), std::string::npos) << row["refused"];
  EXPECT_TRUE(row["relmse"].is_null());
  EXPECT_TRUE(row["bias2"].is_null());
  fs::remove_all(d);
}

TEST(Bench, ReferencesAreCachedAcrossSweepsAndGivenHalvesAreUsedAsTheyAre) {
  fs::path d = test::TempDir("bench_cache");
  auto sweep = [&](const std::string& name, const std::string& reference) {
    std::ofstream(d / (name + ".yaml")) << "scenes:\n  - {name: tiny, scene: \"\", res: 16x16, reference: " << reference
                                        << "}\nruns:\n  - {method: pt, spp: 4}\nseeds: 2\n";
    test::CommandResult r = test::Bdlc("bench " + (d / (name + ".yaml")).string() + " -o " + (d / name).string() +
                                       " --log-level warn --reference-cache " + (d / "cache").string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return std::make_pair(r.output, Results(d / name));
  };
  auto entries = [&] {
    size_t n = 0;
    for (const auto& e : fs::directory_iterator(d / "cache")) n += fs::exists(e.path() / "key.txt");
    return n;
  };
  auto [out_a, a] = sweep("a", "{method: pt, spp: 256}");
  EXPECT_FALSE(a["references"][0]["from_cache"].get<bool>());
  ASSERT_EQ(entries(), 1u);
  // Another sweep of the same reference renders none of it.
  auto [out_b, b] = sweep("b", "{method: pt, spp: 256}");
  EXPECT_NE(out_b.find("the reference's halves came from"), std::string::npos) << out_b;
  EXPECT_TRUE(b["references"][0]["from_cache"].get<bool>());
  EXPECT_EQ(b["references"][0]["noise"], a["references"][0]["noise"]);
  EXPECT_EQ(b["rows"][0]["relmse"], a["rows"][0]["relmse"]);
  EXPECT_EQ(entries(), 1u);
  // Other samples: another reference.
  auto [out_c, c] = sweep("c", "{method: pt, spp: 512}");
  EXPECT_FALSE(c["references"][0]["from_cache"].get<bool>());
  EXPECT_EQ(entries(), 2u);
  // Given as two halves (the first sweep's): the same reference, nothing rendered for it.
  fs::path h = d / "a" / "references";
  auto [out_g, g] = sweep("g", "{images: [" + (h / "tiny-pt-256spp-half1.exr").string() + ", " +
                                   (h / "tiny-pt-256spp-half2.exr").string() + "]}");
  EXPECT_EQ(g["references"][0]["method"], "given");
  EXPECT_EQ(g["references"][0]["noise"], a["references"][0]["noise"]);
  EXPECT_EQ(g["rows"][0]["relmse"], a["rows"][0]["relmse"]);
  EXPECT_NE(out_g.find("2 runs rendered"), std::string::npos) << "the two seeds alone: " << out_g;
  fs::remove_all(d);
}

TEST(Bench, EveryPresetIsValidAndAMissingSceneIsSkipped) {
  for (const char* preset : {"ci", "paper", "boxes", "public"}) {
    test::CommandResult r = test::Bdlc(std::string("bench " BDLC_SOURCE_DIR "/configs/bench/") + preset +
                                       ".yaml -o /tmp/unused --dry-run");
    EXPECT_EQ(r.exit_code, 0) << preset << ": " << r.output;
    EXPECT_NE(r.output.find("renders with the references"), std::string::npos) << r.output;
  }
  // A scene path relative to the sweep's file that is not there: skipped,
  // listed, and the other scene still measured.
  fs::path d = test::TempDir("bench_missing");
  std::ofstream(d / "sweep.yaml") << R"(scenes:
  - {name: gone, scene: no/such/scene.xml, res: 8x8, reference: {method: pt, spp: 64}}
  - {name: here, scene: "", res: 8x8, reference: {method: pt, spp: 64}}
runs:
  - {method: pt, spp: 1}
)";
  test::CommandResult r = test::Bdlc("bench " + (d / "sweep.yaml").string() + " -o " + (d / "out").string() +
                                     " --log-level warn --reference-cache ''");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("skipping scene 'gone'"), std::string::npos) << r.output;
  nlohmann::json j = Results(d / "out");
  ASSERT_EQ(j["skipped"].size(), 1u);
  EXPECT_EQ(j["skipped"][0]["path"], (d / "no/such/scene.xml").string());
  ASSERT_EQ(j["rows"].size(), 1u);
  EXPECT_EQ(j["rows"][0]["scene"], "here");
  fs::remove_all(d);
}

TEST(Bench, BadConfigsNameTheFileAndLine) {
  fs::path d = test::TempDir("bench_bad");
  const std::pair<const char*, const char*> cases[] = {
      {"scenes:\n  - {name: a, reference: {method: pt, spp: 8}}\nruns:\n  - {method: pt}\nsped: 2\n",
       "sweep.yaml:5: unknown key 'sped'"},
      {"scenes:\n  - {name: a, reference: {method: pt, spp: 8}}\nruns:\n  - {method: pt, spp: [1, 2], seed: [1, 2]}\n",
       "one budget axis per run"},
      {"scenes:\n  - {name: a, reference: {method: vpl, spp: 8}}\nruns:\n  - {method: pt}\n",
       "a reference must be unbiased"},
      {"scenes:\n  - {name: a, reference: {method: pt, spp: 8}}\nruns:\n  - {method: pt, spp: many}\n",
       "sweep.yaml:4"},
      {"scenes:\n  - {name: a, reference: {method: pt, spp: 8}}\nruns:\n  - {method: mlt}\n",
       "'mlt' is not available"},
      {"scenes:\n  - {name: a, reference: {images: [x.exr]}}\nruns:\n  - {method: pt}\n",
       "must list two independent halves"},
      {"scenes:\n  - {name: a, reference: {images: [x.exr, y.exr]}}\nruns:\n  - {method: pt}\n",
       "sweep.yaml:2: reference image"},
      {"scenes:\n  - {name: a, crops: [[1, 2, 0, 4]], reference: {method: pt, spp: 8}}\nruns:\n  - {method: pt}\n",
       "a crop must be [x, y, w, h]"},
  };
  for (const auto& [yaml, expected] : cases) {
    std::ofstream(d / "sweep.yaml") << yaml;
    test::CommandResult r = test::Bdlc("bench " + (d / "sweep.yaml").string() + " -o " + (d / "out").string());
    EXPECT_EQ(r.exit_code, 1) << yaml;
    EXPECT_NE(r.output.find(expected), std::string::npos) << yaml << "\n" << r.output;
  }
  fs::remove_all(d);
}

}  // namespace
}  // namespace bdlc
