#include "coordinator/bench_report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <openssl/evp.h>

#include "coordinator/bench_tradeoff.h"
#include "coordinator/svg_plot.h"
#include "coordinator/xml_escape.h"
#include "renderer/core/error.h"
#include "renderer/image/false_color.h"
#include "renderer/image/image_io.h"
#include "renderer/image/metrics.h"

namespace bdlc {
namespace {
namespace fs = std::filesystem;
using json = nlohmann::json;

// A method's colour; a variant of it (a curve named with settings) the
// lighter shade of the same hue.
std::string MethodColor(const std::string& curve) {
  const std::string method = curve.substr(0, curve.find(' '));
  static const std::map<std::string, std::string> kColors = {
      {"pt", "#1f77b4"}, {"bdpt", "#17becf"}, {"vpl", "#ff7f0e"}, {"bdlc", "#d62728"}, {"bdlc-kk", "#9467bd"}};
  static const std::map<std::string, std::string> kVariants = {
      {"pt", "#aec7e8"}, {"bdpt", "#9edae5"}, {"vpl", "#ffbb78"}, {"bdlc", "#ff9896"}, {"bdlc-kk", "#c5b0d5"}};
  const auto& colors = method == curve ? kColors : kVariants;
  auto it = colors.find(method);
  return it == colors.end() ? "#555555" : it->second;
}

// A curve's name: its method, then the settings in which this method's
// rows differ, other than the budget (two runs of one method that differ in
// a setting are two curves, e.g. "vpl vpl_importance=off" beside "vpl").
std::string CurveName(const json& row, const std::vector<const json*>& rows) {
  std::string method = row["method"];
  std::string name = method, budget = row.value("budget_key", "");
  auto setting = [](const json& r, const std::string& k) {
    return r.contains("settings") && r["settings"].contains(k) && r["settings"][k].is_string()
               ? r["settings"][k].get<std::string>()
               : std::string();
  };
  if (!row.contains("settings") || !row["settings"].is_object()) return name;
  for (const auto& [k, v] : row["settings"].items()) {
    if (k == budget || !v.is_string()) continue;
    bool differs = false;
    for (const json* other : rows)
      if ((*other)["method"] == method && setting(*other, k) != v.get<std::string>()) differs = true;
    if (differs) name += " " + k + "=" + v.get<std::string>();
  }
  return name;
}
// The method a curve's name starts with.
std::string MethodOf(const std::string& curve) { return curve.substr(0, curve.find(' ')); }

// Unbiased methods' error is all variance: extrapolated as 1/time.
bool Unbiased(const std::string& curve) {
  std::string method = MethodOf(curve);
  return method == "pt" || method == "bdpt";
}

std::string Sci(double v) { return fmt::format("{:.3g}", v); }
std::string Sci(const json& v) { return v.is_number() ? Sci(v.get<double>()) : "—"; }
std::string Seconds(double v) { return fmt::format("{:.2f}", v); }
std::string Reading(const std::optional<TradeoffReading>& r, bool time) {
  if (!r) return "—";
  return std::string(r->extrapolated ? "≈" : r->at_most ? "≤" : r->at_least ? "≥" : "") +
         (time ? Seconds(r->value) : Sci(r->value));
}

std::string PngUri(const std::string& png) {
  std::string b64(4 * ((png.size() + 2) / 3) + 1, '\0');
  int n = EVP_EncodeBlock(reinterpret_cast<unsigned char*>(b64.data()),
                          reinterpret_cast<const unsigned char*>(png.data()), int(png.size()));
  b64.resize(size_t(n));
  return "data:image/png;base64," + b64;
}

// An <img> of RGB bytes, shown `scale`× with crisp pixels.
std::string Img(int w, int h, const std::vector<uint8_t>& rgb, double scale, const std::string& alt) {
  return fmt::format("<img src=\"{}\" width=\"{}\" height=\"{}\" alt=\"{}\">", PngUri(EncodePng(w, h, rgb)),
                     int(std::lround(w * scale)), int(std::lround(h * scale)), XmlEscape(alt));
}

Image Crop(const Image& image, const BenchCrop& c) {
  Image out(c.w, c.h);
  for (int y = 0; y < c.h; ++y)
    for (int x = 0; x < c.w; ++x) out.at(x, y) = image.at(c.x + x, c.y + y);
  return out;
}

// Per pixel, the error as relMSE weighs it (metrics.h): the root of the
// channels' mean (x − r)² / (r² + ε).
std::vector<double> RelativeError(const Image& image, const Image& ref) {
  std::vector<double> e(image.pixels.size());
  for (size_t i = 0; i < e.size(); ++i) {
    double sum = 0;
    for (int c = 0; c < 3; ++c) {
      double d = double(image.pixels[i][c]) - ref.pixels[i][c];
      sum += d * d / (double(ref.pixels[i][c]) * ref.pixels[i][c] + 0.01);
    }
    e[i] = std::isfinite(sum) ? std::sqrt(sum / 3) : 0;
  }
  return e;
}

// The square window (a quarter of the image's side, 8 to 64 pixels) where
// the methods' summed relative squared error is largest.
BenchCrop WorstWindow(const std::vector<const Image*>& images, const Image& ref) {
  int size = std::clamp(std::min(ref.width, ref.height) / 4, std::min({8, ref.width, ref.height}), 64);
  std::vector<double> score(ref.pixels.size());
  for (const Image* image : images) {
    std::vector<double> e = RelativeError(*image, ref);
    for (size_t i = 0; i < e.size(); ++i) score[i] += e[i] * e[i];
  }
  BenchCrop best{0, 0, size, size};
  double best_score = -1;
  int step = std::max(size / 2, 1);
  for (int y0 = 0; y0 + size <= ref.height; y0 += step)
    for (int x0 = 0; x0 + size <= ref.width; x0 += step) {
      double s = 0;
      for (int y = y0; y < y0 + size; ++y)
        for (int x = x0; x < x0 + size; ++x) s += score[size_t(y) * ref.width + x];
      if (s > best_score) best_score = s, best = {x0, y0, size, size};
    }
  return best;
}

// The exposure that puts the reference's mean luminance at 18 % grey,
// within ±6 stops; one exposure for every image of a scene.
float Exposure(const Image& ref) {
  double mean = MeanLuminance(ref);
  if (!(mean > 0)) return 0;
  return float(std::clamp(std::log2(0.18 / mean), -6.0, 6.0));
}

struct MethodCurve {
  std::string method;
  std::vector<const json*> rows;  // in config order
  std::vector<TradeoffPoint> points;  // measured, not refused
};

const json* LastMeasured(const MethodCurve& m) {
  for (auto it = m.rows.rbegin(); it != m.rows.rend(); ++it)
    if ((**it)["relmse"].is_number()) return *it;
  return nullptr;
}

std::string Budget(const json& row) {
  std::string key = row.value("budget_key", "");
  return key.empty() ? "—" : key + " " + row.value("budget_value", "");
}

class SceneReport {
 public:
  SceneReport(const fs::path& dir, const json& ref, std::vector<const json*> rows, const BenchScene* scene)
      : dir_(dir), ref_(ref), scene_(scene) {
    for (const json* r : rows) {
      std::string m = CurveName(*r, rows);
      auto it = std::find_if(curves_.begin(), curves_.end(), [&](const MethodCurve& c) { return c.method == m; });
      if (it == curves_.end()) it = curves_.insert(curves_.end(), MethodCurve{m, {}, {}});
      it->rows.push_back(r);
      if ((*r)["relmse"].is_number())
        it->points.push_back({(*r)["seconds_total"].get<double>(), (*r)["relmse"].get<double>()});
    }
    // The anchor of equal time and equal error: bdlc at its largest budget,
    // else the first method's.
    for (const char* m : {"bdlc"})
      for (const MethodCurve& c : curves_)
        if (c.method == m && LastMeasured(c)) anchor_ = LastMeasured(c), anchor_method_ = m;
    if (!anchor_)
      for (const MethodCurve& c : curves_)
        if (!anchor_ && LastMeasured(c)) anchor_ = LastMeasured(c), anchor_method_ = c.method;
  }

  std::string name() const { return ref_["scene"]; }

  std::string Headline() const {
    if (!anchor_) return name() + ": no comparison (every row was refused)";
    std::vector<MethodTradeoff> methods;
    for (const MethodCurve& c : curves_) methods.push_back({c.method, c.points, Unbiased(c.method)});
    return EqualTimeHeadline(name(), anchor_method_, (*anchor_)["seconds_total"], methods);
  }

  std::string Section() const {
    std::string s = fmt::format("<section class=\"scene\" id=\"scene-{0}\">\n<h2>{0}</h2>\n", XmlEscape(name()));
    s += fmt::format("<p class=\"headline\">{}</p>\n", XmlEscape(Headline()));
    std::string made = ref_["method"] == "given"
                           ? std::string("given as two independent halves")
                           : fmt::format("{} at {} samples per pixel, as two independent halves{}",
                                         XmlEscape(ref_["method"].get<std::string>()), ref_["spp"].get<int>(),
                                         ref_.value("from_cache", false) ? " (from the reference cache)" : "");
    s += fmt::format("<p class=\"ref\">Reference: {}; its own noise (relMSE against the truth, estimated from the "
                     "halves) is {}. A row whose relMSE is under 10× that is refused.</p>\n",
                     made, Sci(ref_["noise"]));
    s += Plots();
    s += TimingTable();
    s += RowsTable();
    s += Crops();
    s += CutMaps();
    return s + "</section>\n";
  }

 private:
  std::string Plots() const {
    LogLogPlot plot;
    plot.x_label = "seconds (total, mean over seeds)";
    plot.y_label = "relMSE against the reference";
    std::vector<BiasNoiseBar> bars;
    for (const MethodCurve& c : curves_) {
      PlotSeries series{c.method, MethodColor(c.method), {}};
      for (const TradeoffPoint& p : c.points) series.points.push_back({p.seconds, p.relmse});
      plot.series.push_back(series);
      for (const json* r : c.rows)
        if ((*r)["bias2"].is_number())
          bars.push_back({c.method + " " + Budget(*r), MethodColor(c.method), (*r)["bias2"], (*r)["noise"]});
    }
    std::string legend;
    if (anchor_) {
      double t = (*anchor_)["seconds_total"], e = (*anchor_)["relmse"];
      plot.x_guide = t;
      plot.y_guide = e;
      for (const MethodCurve& c : curves_) {
        if (auto r = RelMseAtTime(c.points, t, Unbiased(c.method)))
          plot.marks.push_back(
              {t, r->value, MethodColor(c.method), r->extrapolated || r->at_most || r->at_least, false});
        if (auto r = TimeAtRelMse(c.points, e, Unbiased(c.method)))
          plot.marks.push_back({r->value, e, MethodColor(c.method), r->extrapolated || r->at_most, true});
      }
      legend = fmt::format(
          "Dashed: {}'s time ({:.2f} s) and error ({:.3g}) at its largest budget. Circles: each method's relMSE "
          "at that time; squares: its time to that error; hollow: outside its budgets, extrapolated as relMSE ∝ "
          "1/time (pt, bdpt) or a bound (biased methods: at most, with more time, or at least, with less, "
          "the nearest budget's value).",
          anchor_method_, t, e);
    }
    std::string s = "<div class=\"figures\">\n<figure class=\"tradeoff\">" + LogLogSvg(plot, 620, 380) +
                    "<figcaption>Speed against error. " + XmlEscape(legend) + "</figcaption></figure>\n";
    if (!bars.empty())
      s += "<figure class=\"biasnoise\">" + BiasNoiseSvg(bars, 520) +
           "<figcaption>One render's relMSE split over the seeds into bias² (the mean image's error less its "
           "share of the noise) and noise (the per-pixel variance across seeds).</figcaption></figure>\n";
    return s + "</div>\n";
  }

  const json* Row(const std::string& method, const json& like) const {
    for (const MethodCurve& c : curves_)
      if (c.method == method)
        for (const json* r : c.rows)
          if ((*r)["budget_key"] == like["budget_key"] && (*r)["budget_value"] == like["budget_value"]) return r;
    return nullptr;
  }
  const MethodCurve* Curve(const std::string& method) const {
    for (const MethodCurve& c : curves_)
      if (c.method == method) return &c;
    return nullptr;
  }

  // As the paper's Table 1: per bdlc budget with a vpl row of the same budget.
  std::string TimingTable() const {
    const MethodCurve* bdlc = Curve("bdlc");
    if (!bdlc) return "";
    std::string rows;
    for (const json* b : bdlc->rows) {
      const json* v = Row("vpl", *b);
      if (!v) continue;
      double t = (*b)["seconds_total"];
      std::string cells = fmt::format(
          "<td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{:.2f}×</td><td>{}</td><td>{}</td>",
          XmlEscape(Budget(*b)), Seconds((*b)["seconds_vpl_pass"]), Seconds((*b)["seconds_tree"]),
          Seconds((*v)["seconds_pixel_pass"]), Seconds((*b)["seconds_pixel_pass"]),
          (*b)["seconds_pixel_pass"].get<double>() / std::max((*v)["seconds_pixel_pass"].get<double>(), 1e-9),
          Seconds(t), Sci((*b)["relmse"]));
      for (const char* m : {"bdpt", "pt"}) {
        const MethodCurve* c = Curve(m);
        std::optional<TradeoffReading> at_time, at_error;
        if (c) at_time = RelMseAtTime(c->points, t, true);
        if (c && (*b)["relmse"].is_number()) at_error = TimeAtRelMse(c->points, (*b)["relmse"], true);
        cells += "<td>" + Reading(at_time, false) + "</td><td>" + Reading(at_error, true) + "</td>";
      }
      rows += "<tr>" + cells + "</tr>\n";
    }
    if (rows.empty()) return "";
    return "<table class=\"timing\">\n<caption>Timing as the paper's Table 1 (seconds, mean over seeds; ≈: "
           "extrapolated as relMSE ∝ 1/time)</caption>\n"
           "<tr><th rowspan=\"2\">budget</th><th rowspan=\"2\">VPL pass</th><th rowspan=\"2\">tree</th>"
           "<th rowspan=\"2\">vpl pass 2</th><th rowspan=\"2\">bdlc pass 2</th><th rowspan=\"2\">ratio</th>"
           "<th rowspan=\"2\">bdlc total</th><th rowspan=\"2\">bdlc relMSE</th>"
           "<th colspan=\"2\">bdpt</th><th colspan=\"2\">pt</th></tr>\n"
           "<tr><th>relMSE at equal time</th><th>time at equal quality</th>"
           "<th>relMSE at equal time</th><th>time at equal quality</th></tr>\n" +
           rows + "</table>\n";
  }

  std::string RowsTable() const {
    std::string s =
        "<table class=\"rows\">\n<caption>Every row (means over seeds)</caption>\n<tr><th>method</th><th>budget"
        "</th><th>total s</th><th>VPL pass s</th><th>tree s</th><th>pixel pass s</th><th>rays</th><th>pairs</th>"
        "<th>mean cut</th><th>max cut</th><th>relMSE</th><th>bias²</th><th>noise</th><th>energy</th>"
        "<th>non-finite</th></tr>\n";
    for (const MethodCurve& c : curves_)
      for (const json* r : c.rows) {
        s += fmt::format(
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}"
            "</td><td>{}</td>",
            XmlEscape(c.method), XmlEscape(Budget(*r)), Seconds((*r)["seconds_total"]),
            Seconds((*r)["seconds_vpl_pass"]), Seconds((*r)["seconds_tree"]), Seconds((*r)["seconds_pixel_pass"]),
            Sci((*r)["rays"]), Sci((*r)["pairs"]), fmt::format("{:.0f}", (*r)["mean_cut"].get<double>()),
            (*r)["max_cut"].dump());
        if ((*r)["refused"].is_string())
          s += "<td colspan=\"3\" class=\"refused\">refused: " + XmlEscape((*r)["refused"].get<std::string>()) +
               "</td>";
        else
          s += "<td>" + Sci((*r)["relmse"]) + "</td><td>" + Sci((*r)["bias2"]) + "</td><td>" + Sci((*r)["noise"]) +
               "</td>";
        s += fmt::format("<td>{:.4f}</td><td>{}</td></tr>\n", (*r)["energy_ratio"].get<double>(),
                         (*r)["nonfinite_pixels"].dump());
      }
    return s + "</table>\n";
  }

  // Each method's image at its largest budget, seed 1.
  std::vector<std::pair<std::string, Image>> MethodImages(const char* field) const {
    std::vector<std::pair<std::string, Image>> out;
    for (const MethodCurve& c : curves_) {
      const json& r = *c.rows.back();
      if (!r[field].is_string()) continue;
      fs::path p = dir_ / r[field].get<std::string>();
      if (fs::exists(p)) out.push_back({c.method + " " + Budget(r), ReadExr(p.string())});
    }
    return out;
  }

  std::string Crops() const {
    fs::path ref_path = dir_ / ref_["image"].get<std::string>();
    if (!fs::exists(ref_path)) return "";
    Image ref = ReadExr(ref_path.string());
    auto images = MethodImages("image");
    std::vector<const Image*> same_size;
    for (const auto& [name, image] : images)
      if (image.width == ref.width && image.height == ref.height) same_size.push_back(&image);
    std::vector<BenchCrop> crops;
    std::string note;
    if (scene_)
      for (const BenchCrop& c : scene_->crops) {
        if (c.x + c.w <= ref.width && c.y + c.h <= ref.height) crops.push_back(c);
        else note += fmt::format(" The crop [{}, {}, {}, {}] is outside the {}×{} image and was left out.", c.x, c.y,
                                 c.w, c.h, ref.width, ref.height);
      }
    bool worst = crops.empty();
    if (worst) crops.push_back(WorstWindow(same_size, ref));
    float exposure = Exposure(ref);

    // The whole reference with the regions outlined.
    double full_scale = std::max(1.0, 320.0 / ref.width);
    std::string rects;
    for (const BenchCrop& c : crops)
      rects += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#ff0\" "
                           "stroke-width=\"{:.2f}\"/>",
                           c.x, c.y, c.w, c.h, 1.5 / full_scale);
    std::string s = fmt::format(
        "<h3>Close-ups</h3>\n<p class=\"note\">Tone-mapped at {:+.1f} stops (the reference's mean at 18 % grey), "
        "each method at its largest budget, seed 1. Under each: its relative error per pixel as relMSE weighs it, "
        "√(mean over channels of (x − r)² / (r² + 0.01)).{}{}</p>\n<div class=\"crops\">\n"
        "<figure><svg class=\"overview\" xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" "
        "viewBox=\"0 0 {} {}\"><image width=\"{}\" height=\"{}\" image-rendering=\"pixelated\" href=\"{}\"/>{}</svg>"
        "<figcaption>reference</figcaption></figure>\n",
        exposure, worst ? " The region is the one where the methods' summed error is largest." : "", note,
        int(ref.width * full_scale), int(ref.height * full_scale), ref.width, ref.height, ref.width, ref.height,
        PngUri(EncodePng(ref.width, ref.height, ToneMap(ref, exposure))), rects);
    for (const BenchCrop& c : crops) {
      double scale = std::max(1.0, std::floor(160.0 / std::max(c.w, c.h)));
      Image rc = Crop(ref, c);
      s += fmt::format("<div class=\"crop-row\"><div class=\"crop-title\">region [{}, {}, {}×{}]</div>\n", c.x, c.y,
                       c.w, c.h);
      s += "<figure>" + Img(c.w, c.h, ToneMap(rc, exposure), scale, "reference") +
           "<figcaption>reference</figcaption></figure>\n";
      for (const auto& [name, image] : images) {
        if (image.width != ref.width || image.height != ref.height) continue;
        Image mc = Crop(image, c);
        s += "<figure>" + Img(c.w, c.h, ToneMap(mc, exposure), scale, name) + "<br>" +
             Img(c.w, c.h, FalseColor(RelativeError(mc, rc), 1e-3, 1, true), scale, name + " error") +
             "<figcaption>" + XmlEscape(name) + "</figcaption></figure>\n";
      }
      s += "<figure class=\"legend\">" + ColorScaleSvg(1e-3, 1, true, "relative error", 200) + "</figure></div>\n";
    }
    return s + "</div>\n";
  }

  std::string CutMaps() const {
    auto maps = MethodImages("cuts");
    if (maps.empty()) return "";
    double hi = 1;
    for (const auto& [name, image] : maps)
      for (const bdlc::Color& p : image.pixels) hi = std::max(hi, double(p.r));
    std::string s = "<h3>Cut size per pixel</h3>\n<p class=\"note\">The pairs each pixel's cuts evaluated, summed "
                    "over its eye paths and sensor points (largest budget, seed 1): where the solver spends its "
                    "work. One log scale for all.</p>\n<div class=\"cutmaps\">\n";
    for (const auto& [name, image] : maps) {
      std::vector<double> v(image.pixels.size());
      double total = 0;
      for (size_t i = 0; i < v.size(); ++i) v[i] = image.pixels[i].r, total += v[i];
      double scale = std::max(1.0, 256.0 / image.width);
      s += "<figure>" + Img(image.width, image.height, FalseColor(v, 1, hi, true), scale, name + " cut size") +
           fmt::format("<figcaption>{}: mean {:.0f}, max {:.0f} pairs per pixel</figcaption></figure>\n",
                       XmlEscape(name), total / double(std::max<size_t>(v.size(), 1)),
                       *std::max_element(v.begin(), v.end()));
    }
    s += "<figure class=\"legend\">" + ColorScaleSvg(1, hi, true, "pairs per pixel", 240) + "</figure>\n";
    return s + "</div>\n";
  }

  fs::path dir_;
  const json& ref_;
  const BenchScene* scene_;
  std::vector<MethodCurve> curves_;
  const json* anchor_ = nullptr;
  std::string anchor_method_;
};

constexpr const char* kStyle = R"(
body { font-family: sans-serif; margin: 24px; color: #222; max-width: 1400px; }
h1 { font-size: 22px; } h2 { font-size: 19px; border-top: 2px solid #ccc; padding-top: 12px; } h3 { font-size: 15px; }
.meta, .note, .ref, figcaption, caption { color: #555; font-size: 12px; }
.headline { font-size: 15px; font-weight: bold; }
.figures, .crops, .cutmaps { display: flex; flex-wrap: wrap; gap: 16px; align-items: flex-start; }
figure { margin: 0; } figcaption { max-width: 620px; }
.crop-row { display: flex; flex-wrap: wrap; gap: 8px; align-items: flex-start; width: 100%; }
.crop-title { width: 100%; font-size: 12px; }
img { image-rendering: pixelated; display: inline-block; }
table { border-collapse: collapse; margin: 12px 0; font-size: 12px; }
td, th { border: 1px solid #ccc; padding: 3px 6px; text-align: right; }
caption { text-align: left; padding-bottom: 4px; }
td.refused { color: #a00; text-align: left; max-width: 420px; }
)";

}  // namespace

std::vector<std::string> WriteBenchReport(const std::string& dir_name, const BenchConfig& config) {
  fs::path dir = dir_name;
  json results;
  {
    std::ifstream in(dir / "results.json");
    if (!in) ThrowInputError((dir / "results.json").string(), "cannot read the sweep's results");
    results = json::parse(in);
  }
  std::string body;
  std::vector<std::string> headlines;
  for (const json& ref : results["references"]) {
    std::vector<const json*> rows;
    for (const json& r : results["rows"])
      if (r["scene"] == ref["scene"]) rows.push_back(&r);
    const BenchScene* scene = nullptr;
    for (const BenchScene& s : config.scenes)
      if (s.name == ref["scene"]) scene = &s;
    SceneReport report(dir, ref, rows, scene);
    headlines.push_back(report.Headline());
    body += report.Section();
  }
  std::string skipped;
  for (const json& s : results["skipped"])
    skipped += "<li>" + XmlEscape(s["scene"].get<std::string>()) + ": " + XmlEscape(s["path"].get<std::string>()) + " — " +
               XmlEscape(s["reason"].get<std::string>()) + "</li>";
  std::string html = fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>bdlc bench: {0}</title>\n"
      "<style>{1}</style></head>\n<body>\n<h1>bdlc bench: {0}</h1>\n"
      "<p class=\"meta\">Machine: {2} cores, {3}. Build: bdlc {4} ({5}). {6} seeds per budget. Every number here was "
      "measured in this sweep, on this machine.</p>\n<ul class=\"headlines\">{7}</ul>\n{8}{9}"
      "<footer class=\"note\"><p>Written by <code>bdlc bench</code>: plots are inline SVG made by bdlc's own code "
      "(svg_plot.cc); images are PNG encoded by stb_image_write (Debian's libstb) and inlined as base64 (OpenSSL), "
      "so this one file needs nothing else.</p></footer>\n</body></html>\n",
      XmlEscape(fs::path(results.value("config", "")).filename().string()), kStyle,
      results["machine"]["cores"].dump(), XmlEscape(results["machine"]["cpu"].get<std::string>()),
      XmlEscape(results["build"]["version"].get<std::string>()), XmlEscape(results["build"]["type"].get<std::string>()),
      results["seeds"].dump(),
      [&] {
        std::string li;
        for (const std::string& h : headlines) li += "<li>" + XmlEscape(h) + "</li>";
        return li;
      }(),
      skipped.empty() ? "" : "<p>Skipped:</p><ul class=\"skipped\">" + skipped + "</ul>\n", body);
  fs::path tmp = dir / "report.html.part";
  std::ofstream(tmp) << html;
  fs::rename(tmp, dir / "report.html");
  return headlines;
}

}  // namespace bdlc
