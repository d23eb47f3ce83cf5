// The CI sweep's report.html opened in real headless Chromium (Debian's
// `chromium`, installed by deploy/install-deps.sh): every image decodes,
// every plot has its parts, each is non-blank where the page lays it out in
// a screenshot, and the browser logs no console message.
//
// A probe page loads the report in a same-size frame and reads the laid-out
// page (image states, SVG boxes) into its DOM, which --dump-dom prints;
// the screenshot is of the report itself. The screenshot is kept as
// tests/report-screenshot.png in the build tree, for people to look at.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <stb_image.h>

#include "tests/support/bdlc_process.h"

namespace bdlc {
namespace {
namespace fs = std::filesystem;
using json = nlohmann::json;

constexpr int kWidth = 1300;

// Reads, inside the frame, what the test checks; written as JSON into #out.
constexpr const char* kProbe = R"(<!DOCTYPE html><html><body style="margin:0">
<iframe id="f" src="report.html" style="width:1300px;height:200px;border:0"></iframe>
<pre id="out">no result</pre>
<script>
window.addEventListener("load", () => {
  const d = document.getElementById("f").contentDocument;
  if (!d) { document.getElementById("out").textContent = "no access to the report"; return; }
  const box = e => { const b = e.getBoundingClientRect(); return {x: b.x, y: b.y, w: b.width, h: b.height}; };
  const r = {height: d.documentElement.scrollHeight, images: [], svgs: [],
             headlines: d.querySelectorAll(".headline").length, timing_rows: d.querySelectorAll("table.timing tr").length};
  for (const img of d.images)
    r.images.push(Object.assign(box(img), {ok: img.complete && img.naturalWidth > 0, alt: img.alt}));
  for (const s of d.querySelectorAll("svg"))
    r.svgs.push(Object.assign(box(s), {cls: s.getAttribute("class") || "", parts: s.querySelectorAll("*").length,
        series: s.querySelectorAll("polyline.series").length, bars: s.querySelectorAll("rect.bias").length,
        inline_images: s.querySelectorAll("image").length}));
  document.getElementById("out").textContent = JSON.stringify(r);
});
</script></body></html>
)";

std::string Chromium(const fs::path& profile) {
  return "chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --allow-file-access-from-files "
         "--enable-logging=stderr --v=0 --virtual-time-budget=10000 --user-data-dir=" + profile.string();
}

// Lines of Chromium's log that carry a page's console message.
std::vector<std::string> ConsoleLines(const std::string& log) {
  std::vector<std::string> lines;
  size_t at = 0;
  while ((at = log.find(":CONSOLE", at)) != std::string::npos) {
    size_t start = log.rfind('\n', at), end = log.find('\n', at);
    lines.push_back(log.substr(start == std::string::npos ? 0 : start + 1, end - start));
    at = end;
  }
  return lines;
}

struct Screenshot {
  int w = 0, h = 0;
  std::vector<unsigned char> rgb;
  // Distinct colours and the share of pixels that are not the page's white.
  std::pair<size_t, double> Contents(const json& box) const {
    int x0 = std::max(0, int(box["x"].get<double>())), y0 = std::max(0, int(box["y"].get<double>()));
    int x1 = std::min(w, int(box["x"].get<double>() + box["w"].get<double>()));
    int y1 = std::min(h, int(box["y"].get<double>() + box["h"].get<double>()));
    std::set<int> colours;
    size_t ink = 0, n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x, ++n) {
        const unsigned char* p = &rgb[3 * (size_t(y) * w + x)];
        colours.insert(p[0] << 16 | p[1] << 8 | p[2]);
        ink += p[0] < 245 || p[1] < 245 || p[2] < 245;
      }
    return {colours.size(), n ? double(ink) / double(n) : 0};
  }
};

TEST(ReportScreenshot, EveryPlotAndImageOfTheCiSweepRendersInChromium) {
  ASSERT_EQ(test::Run("command -v chromium").exit_code, 0)
      << "chromium is not installed: deploy/install-deps.sh installs it (Debian's chromium package)";
  fs::path d = test::TempDir("report_screenshot");
  test::CommandResult bench =
      test::Bdlc("bench " BDLC_SOURCE_DIR "/configs/bench/ci.yaml -o " + d.string() +
                 " --log-level warn --reference-cache ''");
  ASSERT_EQ(bench.exit_code, 0) << bench.output;
  std::ifstream in(d / "results.json");
  json results = json::parse(in);
  std::set<std::string> methods, lightcut;
  for (const json& row : results["rows"]) {
    methods.insert(row["method"].get<std::string>());
    if (row["cuts"].is_string()) lightcut.insert(row["method"].get<std::string>());
  }

  std::ofstream(d / "probe.html") << kProbe;
  test::CommandResult probe =
      test::Run(Chromium(d / "profile") + " --dump-dom file://" + (d / "probe.html").string() + " 2>" +
                (d / "probe.log").string());
  ASSERT_EQ(probe.exit_code, 0) << probe.output;
  size_t open = probe.output.find("<pre id=\"out\">"), close = probe.output.find("</pre>", open);
  ASSERT_NE(open, std::string::npos) << probe.output;
  std::string text = probe.output.substr(open + 14, close - open - 14);
  for (auto [from, to] : {std::pair<std::string, std::string>{"&quot;", "\""}, {"&lt;", "<"}, {"&gt;", ">"},
                          {"&amp;", "&"}})
    for (size_t at; (at = text.find(from)) != std::string::npos;) text.replace(at, from.size(), to);
  json page = json::parse(text, nullptr, false);
  ASSERT_FALSE(page.is_discarded()) << text;

  // One close-up of the reference, each method's image and error image,
  // and each lightcut method's cut-size map: all decoded.
  EXPECT_EQ(page["images"].size(), 1 + 2 * methods.size() + lightcut.size()) << page["images"].dump();
  for (const json& img : page["images"]) EXPECT_TRUE(img["ok"].get<bool>()) << "broken image: " << img.dump();
  EXPECT_EQ(page["headlines"], results["references"].size());
  EXPECT_EQ(page["timing_rows"], 2 + 2) << "two header rows, a row per shared vpl and bdlc budget";
  std::map<std::string, int> kinds;
  for (const json& s : page["svgs"]) {
    ++kinds[s["cls"].get<std::string>()];
    if (s["cls"] == "plot") {
      EXPECT_EQ(s["series"], methods.size()) << "a line per method";
    } else if (s["cls"] == "bars") {
      EXPECT_EQ(s["bars"], results["rows"].size()) << "a bar per row";
    } else if (s["cls"] == "overview") {
      EXPECT_EQ(s["inline_images"], 1) << "the whole reference, the regions outlined on it";
    }
  }
  EXPECT_EQ(kinds["plot"], 1);
  EXPECT_EQ(kinds["bars"], 1);
  EXPECT_EQ(kinds["scale"], 2) << "the error and the cut-size colour scales";
  EXPECT_EQ(kinds["overview"], 1);

  fs::path shot = fs::path(BDLC_TEST_OUTPUT_DIR) / "report-screenshot.png";
  int height = std::clamp(page["height"].get<int>(), 200, 16000);
  test::CommandResult capture = test::Run(
      Chromium(d / "profile") + " --window-size=" + std::to_string(kWidth) + "," + std::to_string(height) +
      " --screenshot=" + shot.string() + " file://" + (d / "report.html").string() + " 2>" +
      (d / "shot.log").string());
  ASSERT_EQ(capture.exit_code, 0) << capture.output;
  Screenshot s;
  int n = 0;
  unsigned char* px = stbi_load(shot.string().c_str(), &s.w, &s.h, &n, 3);
  ASSERT_NE(px, nullptr) << shot;
  s.rgb.assign(px, px + size_t(s.w) * s.h * 3);
  stbi_image_free(px);
  EXPECT_EQ(s.w, kWidth);
  for (const json& img : page["images"]) {
    auto [colours, ink] = s.Contents(img);
    EXPECT_GE(colours, 4u) << "a blank image in the screenshot: " << img.dump();
  }
  for (const json& svg : page["svgs"]) {
    if (svg["cls"] != "overview") {
      EXPECT_GT(svg["parts"].get<int>(), 10) << svg.dump();
    }
    auto [colours, ink] = s.Contents(svg);
    EXPECT_GE(colours, 4u) << "a blank plot in the screenshot: " << svg.dump();
    EXPECT_GT(ink, 0.02) << "a plot with next to nothing drawn: " << svg.dump();
  }

  for (const char* log : {"probe.log", "shot.log"}) {
    std::ifstream l(d / log);
    std::string text((std::istreambuf_iterator<char>(l)), std::istreambuf_iterator<char>());
    EXPECT_EQ(ConsoleLines(text), std::vector<std::string>()) << "console messages in " << log;
  }
  std::cout << "screenshot: " << shot.string() << "\n";
  fs::remove_all(d);
}

}  // namespace
}  // namespace bdlc
