// Render settings: one struct, defaults in one place.
//
//   key         type     default            meaning
//   method      string   bdlc               rendering method: pt (path tracing), bdpt
//                                           (bidirectional path tracing), vpl (standard
//                                           VPL: eye paths end at their first non-delta
//                                           vertex), bdlc (bidirectional lightcuts: VPSs
//                                           along eye paths, ALGORITHM.md §4), bdlc-kk
//                                           (bdlc with Kollig–Keller weights: no w^μ)
//   spp         int      scene's, else 64   camera samples per pixel (pt, bdpt)
//   max_depth   int      scene's, else -1   max path vertices, -1 unbounded (Mitsuba semantics)
//   rr_depth    int      scene's, else 5    depth from which Russian roulette applies
//   seed        uint64   scene's, else 0    frame seed; every random number derives from it
//   threads     int      0                  render threads, 0 = all hardware threads
//   tile_size   int      32                 tile edge in pixels
//   width       int      scene's            image width (overrides the film)
//   height      int      scene's            image height
//   vpls        int      1000000            vpl: VPL count to reach in pass 1
//   eye_paths   int      64                 vpl: eye paths (VPSs) per pixel
//   error       float    0.02               vpl: lightcut error threshold (relative)
//   max_cut     int      20000              vpl: maximum lightcut size
//   clamp       float    auto               vpl: C_clamp; auto = L_a / (800 I_avg), off = none
//   adaptation  float    auto               vpl: L_a, the adaptation luminance. auto: from a
//                                           path-traced pre-pass (64×64 pixels, 16 spp) of
//                                           the light surfaces reflect (emitters seen directly
//                                           left out), 3×3-median filtered (no hot pixels),
//                                           then the log-average weighted by luminance,
//                                           exp(Σ L ln L / Σ L): the brightness where the
//                                           image's light is, so unlit pixels do not drag it
//                                           down (renderer/image/adaptation.h says why)
//   c_d         float    1                  vpl: diffuse-VPL constant C_D (off = none)
//   c_mu        float    1                  bdlc: C_μ, the Γ of an eye subpath whose
//                                           spread Θ is too wide to trust (≤ C_D, so
//                                           w^μ implies w^D; off = ∞: μ ≡ 1, as bdlc-kk)
//   c_m         float    100                bdlc: C_M, the M of gloss sharp enough to
//                                           go on tracing the eye path through: Γ = ∞
//                                           while Θ < sqrt(1 / (π C_M))
//   vpl_importance string auto             vpl, bdlc: keep each candidate VPL with probability
//                                           by its estimated contribution to points the camera
//                                           sees, weighting kept ones by the inverse (Georgiev &
//                                           Slusallek 2010; renderer/vpl/vpl_acceptance.h). auto:
//                                           with clamp off, on where half of a pilot batch's
//                                           candidates light none of the points tested (light
//                                           ends out of view); under a clamp, off (it measured
//                                           no gain there: renderer/frame/vpl_frame.cc)
//   infinite_leaf float  off                vpl, bdlc: clusters of VPLs at infinity (sky, sun) whose
//                                           directions all lie within this many degrees of each
//                                           other are not refined: each VPS's pair with one is
//                                           estimated from its representative (a VPL drawn ∝
//                                           intensity, another per eye path), unbiased, with no
//                                           error bound. Our extension beyond the paper: where
//                                           walls hide most of the sky its bounds cannot shrink,
//                                           and cuts refine to single sky VPLs (the kitchen:
//                                           configs/kitchen.yaml, docs/kitchen)
//   subsurface_exits int 4                bdlc: exits an eye path samples where it goes under a
//                                           subsurface surface, each a VPS with its share of the
//                                           segment's weight; the path goes on from one
//   cut         string   pixel              vpl: pixel = one multidimensional cut per pixel
//                                           over (gather tree × light tree); vps = one
//                                           lightcut per VPS (more accurate, ~10× the pairs)
//
// Sources, later ones winning: the scene file, each -c CONFIG.yaml in order,
// each --set key=value, then dedicated flags (--spp, --seed, ...). Unknown
// keys are rejected with the file and line (or flag) that named them.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace bdlc {

struct RenderSettings {
  std::string method = "bdlc";
  std::optional<int> spp;
  std::optional<int> max_depth;
  std::optional<int> rr_depth;
  std::optional<uint64_t> seed;
  int threads = 0;
  int tile_size = 32;
  std::optional<int> width, height;
  uint64_t vpls = 1000000;
  int eye_paths = 64;
  float error = 0.02f;
  int max_cut = 20000;
  std::optional<float> clamp;       // unset: automatic; infinity: off
  std::optional<float> adaptation;  // unset: automatic
  float c_d = 1;
  float c_mu = 1;
  float c_m = 100;
  std::string cut = "pixel";
  std::string vpl_importance = "auto";
  float infinite_leaf = 0;  // degrees; 0: off
  static constexpr int kDefaultSubsurfaceExits = 4;
  int subsurface_exits = kDefaultSubsurfaceExits;

  // Every method, and whether one renders from VPLs (needs the VPL pass).
  static const std::vector<std::string>& Methods();
  static bool UsesVpls(const std::string& method) { return method != "pt" && method != "bdpt"; }

  // Sets `key` from its text form; throws InputError naming `where`.
  void Set(const std::string& key, const std::string& value, const std::string& where);
  // Applies every key of a YAML mapping file.
  void LoadYaml(const std::string& path);
  // The keys Set() accepts.
  static std::vector<std::string> Keys();
  // Every key that is set, as text Set() reads back to the same value
  // (floats to 9 significant digits: exact).
  std::vector<std::pair<std::string, std::string>> Pairs() const;
};

// The chord² of `infinite_leaf` degrees (NarrowAtInfinity), 0 when off.
float InfiniteLeafChord2(float degrees);

}  // namespace bdlc
