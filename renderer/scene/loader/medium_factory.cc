#include "renderer/scene/loader/medium_factory.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "renderer/core/error.h"
#include "renderer/media/const_volume.h"
#include "renderer/media/fiber_phase.h"
#include "renderer/media/grid_volume.h"
#include "renderer/media/henyey_greenstein.h"
#include "renderer/media/heterogeneous_medium.h"
#include "renderer/media/homogeneous_medium.h"
#include "renderer/media/isotropic_phase.h"
#include "renderer/media/sggx_phase.h"
#include "renderer/scene/loader/medium_presets.h"

namespace bdlc {
namespace {

bool NonNegativeFinite(const Color& c) { return c.IsFinite() && c.Min() >= 0; }

// Mitsuba's variance-only knobs: read, and said to do nothing here.
void IgnoreSamplingKnobs(const SceneObject& o, std::initializer_list<const char*> names) {
  for (const char* n : names)
    if (const Property* p = o.Find(n)) {
      p->used = true;
      spdlog::info("{}: {} '{}' only changes Mitsuba's sampling; bdlc ignores it", p->loc.str(),
                   o.Describe(), n);
    }
}

}  // namespace

int MediumFactory::Get(const std::shared_ptr<SceneObject>& obj) {
  if (obj->tag != "medium") obj->Fail("expected a <medium> here, not <" + obj->tag + ">");
  auto it = built_.find(obj.get());
  if (it != built_.end()) return it->second;
  int index = scene_.AddMedium(Build(*obj));
  built_[obj.get()] = index;
  return index;
}

int MediumFactory::Named(const SceneObject& owner, const std::string& name) {
  const Property* p = owner.Find(name);
  if (!p) return -1;
  if (p->kind != Property::Kind::kObject || p->object->tag != "medium")
    owner.Fail(*p, "'" + name + "' must be a <medium> or a <ref> to one");
  p->used = true;
  return Get(p->object);
}

int MediumFactory::Child(const SceneObject& owner) {
  std::vector<std::shared_ptr<SceneObject>> media = owner.TakeChildren("medium");
  if (media.size() > 1) owner.Fail("has more than one medium");
  return media.empty() ? -1 : Get(media[0]);
}

std::unique_ptr<Medium> MediumFactory::Build(const SceneObject& o) {
  std::unique_ptr<Medium> m;
  if (o.type == "homogeneous") m = BuildHomogeneous(o);
  else if (o.type == "heterogeneous") m = BuildHeterogeneous(o);
  else o.Fail("unsupported medium type '" + o.type + "' (homogeneous, heterogeneous)");
  ctx_.CheckUnused(o);
  return m;
}

std::unique_ptr<PhaseFunction> MediumFactory::BuildPhase(const SceneObject& medium,
                                                         std::shared_ptr<const GridVolume>* sggx) {
  std::vector<std::shared_ptr<SceneObject>> phases = medium.TakeChildren("phase");
  for (const Property& p : medium.props)
    if (p.kind == Property::Kind::kObject && p.object->tag == "phase") {
      p.used = true;
      phases.push_back(p.object);
    }
  if (phases.size() > 1) medium.Fail("has more than one phase function");
  if (phases.empty()) return std::make_unique<IsotropicPhase>();
  const SceneObject& ph = *phases[0];
  std::unique_ptr<PhaseFunction> out;
  if (ph.type == "isotropic") {
    out = std::make_unique<IsotropicPhase>();
  } else if (ph.type == "hg") {
    float g = ph.GetFloat("g", 0.8f);
    if (!(std::abs(g) < 1)) ph.Fail(*ph.Find("g"), fmt::format("g = {} must lie in (-1, 1)", g));
    out = std::make_unique<HenyeyGreenstein>(g);
  } else if (ph.type == "microflake") {
    const Property* sd = ph.Find("stddev");
    if (!sd) ph.Fail("a microflake phase function needs its stddev");
    float g = ph.GetFloat("stddev", 0);
    if (!(g >= FiberPhase::kMinStddev && g <= 4))
      ph.Fail(*sd, fmt::format("stddev = {} must lie in [{}, 4] (bdlc tabulates the fiber's projected area down to {})",
                               g, FiberPhase::kMinStddev, FiberPhase::kMinStddev));
    out = std::make_unique<FiberPhase>(g);
  } else if (ph.type == "sggx") {
    if (!sggx) ph.Fail("an sggx phase function needs its matrices per point: use a heterogeneous medium");
    auto s = std::dynamic_pointer_cast<const GridVolume>(BuildVolume(ph, "S", true));
    if (!s || s->channels() != 6)
      ph.Fail(*ph.Find("S"), "S must be a gridvolume of 6 channels (S_xx, S_yy, S_zz, S_xy, S_xz, S_yz)");
    const VoxelGrid& g = s->grid();
    for (size_t v = 0; v < g.voxels(); ++v) {
      const float* m = &g.data[6 * v];
      if (m[0] < 0 || m[1] < 0 || m[2] < 0)
        ph.Fail(*ph.Find("S"), fmt::format("S has a negative diagonal at voxel {}: it must be positive semi-definite", v));
    }
    *sggx = s;
    out = std::make_unique<SggxPhase>();
  } else {
    ph.Fail("unsupported phase function '" + ph.type + "' (isotropic, hg)");
  }
  ctx_.CheckUnused(ph);
  return out;
}

Mitsuba06Coefficients ReadMitsuba06Coefficients(const SceneObject& o, float scale) {
  // Mitsuba 0.6 (src/medium/materials.h, src/librender/medium.cpp): a
  // preset (Skin1 unless sigmas are given), overridden by σ_s and σ_a or
  // by σ_t and albedo; the preset's g, or `g`, reduces σ_s by (1 − g).
  bool as = o.Has("sigma_s") || o.Has("sigma_a"), ta = o.Has("sigma_t") || o.Has("albedo");
  if (as && ta) o.Fail("give sigmaS and sigmaA, or sigmaT and albedo, not a mix of both");
  if ((as || ta) && o.Has("material"))
    o.Fail(*o.Find("material"), "give a preset material or scattering coefficients, not both");
  std::string name = o.GetString("material", "Skin1");
  std::optional<MediumPreset> preset = FindMediumPreset(name);
  if (!preset)
    o.Fail(*o.Find("material"), "unknown material preset '" + name + "' (" + MediumPresetNames() + ")");
  Color sigma_s = preset->sigma_s * 100;
  Color sigma_a = preset->sigma_a * 100;
  Color g = preset->g;
  if (as) {
    sigma_s = o.GetColor("sigma_s", sigma_s);
    sigma_a = o.GetColor("sigma_a", sigma_a);
  } else if (ta) {
    Color t = o.GetColor("sigma_t", sigma_s + sigma_a);
    Color a = o.GetColor("albedo", sigma_s / (sigma_s + sigma_a));
    sigma_s = a * t;
    sigma_a = t - sigma_s;
  }
  if (const Property* gp = o.Find("g")) {
    g = o.GetColor("g", Color(0));
    if (!(g.Max() < 1 && g.Min() > -1)) o.Fail(*gp, "g must lie in (-1, 1)");
  }
  if (!NonNegativeFinite(sigma_s) || !NonNegativeFinite(sigma_a))
    o.Fail("sigmaS and sigmaA must be finite and >= 0 (albedo in [0, 1])");
  sigma_s *= Color(1) - g;
  return {sigma_s * scale, sigma_a * scale, preset->eta};
}

std::unique_ptr<Medium> MediumFactory::BuildHomogeneous(const SceneObject& o) {
  Color sigma_s, sigma_a, sigma_t, albedo;
  float scale = o.GetFloat("scale", 1.f);
  if (!(scale >= 0) || !std::isfinite(scale)) o.Fail(*o.Find("scale"), "scale must be finite and >= 0");
  if (ctx_.version_major() >= 2) {
    // Mitsuba 3: albedo (0.75) and sigma_t (1); scale multiplies σ_t.
    albedo = o.GetColor("albedo", Color(0.75f));
    sigma_t = o.GetColor("sigma_t", Color(1.f)) * scale;
    IgnoreSamplingKnobs(o, {"sample_emitters", "has_spectral_extinction"});
  } else {
    Mitsuba06Coefficients c = ReadMitsuba06Coefficients(o, scale);
    sigma_s = c.sigma_s_reduced;
    sigma_a = c.sigma_a;
    sigma_t = sigma_s + sigma_a;
    albedo = Color(sigma_t.r > 0 ? sigma_s.r / sigma_t.r : 0, sigma_t.g > 0 ? sigma_s.g / sigma_t.g : 0,
                   sigma_t.b > 0 ? sigma_s.b / sigma_t.b : 0);
    IgnoreSamplingKnobs(o, {"strategy", "medium_sampling_weight", "channel", "monochromatic",
                            "sampling_density"});
  }
  if (!NonNegativeFinite(sigma_t)) o.Fail("the extinction must be finite and >= 0");
  if (!NonNegativeFinite(albedo) || albedo.Max() > 1 + 1e-6f)
    o.Fail("albedo must lie in [0, 1] in every channel");
  std::unique_ptr<PhaseFunction> phase = BuildPhase(o);
  if (dynamic_cast<const FiberPhase*>(phase.get()))
    o.Fail("a microflake phase function needs fiber orientations: use a heterogeneous medium with an orientation volume");
  return std::make_unique<HomogeneousMedium>(sigma_t, albedo, std::move(phase));
}

std::shared_ptr<const GridVolume> MediumFactory::BuildGrid(const SceneObject& v) {
  const Property* file_prop = v.Find("filename");
  if (!file_prop) v.Fail("a " + v.type + " needs a filename");
  std::string path = ctx_.ResolvePath(v, v.GetString("filename", ""), file_prop);
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  if (!in) v.Fail(*file_prop, "cannot read '" + path + "'");
  std::shared_ptr<VoxelGrid> grid;
  try {
    grid = std::make_shared<VoxelGrid>(DecodeVolFile(bytes.str(), path));
  } catch (const InputError& e) {
    v.Fail(*file_prop, e.what());
  }
  GridPlacement place;
  place.to_world = v.GetTransform("to_world");
  if (place.to_world.IsSingular()) v.Fail(*v.Find("to_world"), "to_world is singular");
  place.box = grid->bounds;
  if (v.type == "bdlc_tiled") {
    // Ours (grid_volume.h, GridTiling): in either Mitsuba's documents.
    place.convention = GridConvention::kCellCentred;
    if (!v.Has("min") || !v.Has("max")) v.Fail("a bdlc_tiled volume needs the box it fills: min and max");
    if (!v.Has("tile")) v.Fail("a bdlc_tiled volume needs its tile's size along x and y: tile");
    place.box.lo = v.GetVector("min", Vec3(0));
    place.box.hi = v.GetVector("max", Vec3(1));
    for (int a = 0; a < 3; ++a)
      if (!(place.box.lo[a] < place.box.hi[a]) || !std::isfinite(place.box.hi[a] - place.box.lo[a]))
        v.Fail(*v.Find("min"), "the box from min to max is empty or not finite");
    Vec3 tile = v.GetVector("tile", Vec3(0));
    if (!(tile.x > 0 && tile.y > 0) || !std::isfinite(tile.x) || !std::isfinite(tile.y))
      v.Fail(*v.Find("tile"), "the tile's x and y must be positive and finite");
    place.tiling.tile = Vec2(tile.x, tile.y);
    place.tiling.warp = v.GetFloat("warp", 0);
    Vec3 wavelength = v.GetVector("warp_wavelength", Vec3(1, 1, 1));
    place.tiling.wavelength = Vec2(wavelength.x, wavelength.y);
    if (!(place.tiling.warp >= 0) || !std::isfinite(place.tiling.warp))
      v.Fail(*v.Find("warp"), "warp must be a finite length ≥ 0");
    if (!(wavelength.x > 0 && wavelength.y > 0) || !std::isfinite(wavelength.x) || !std::isfinite(wavelength.y))
      v.Fail(*v.Find("warp_wavelength"), "the warp's wavelengths must be positive and finite");
    // |∂q_x/∂v_y|, |∂q_y/∂v_x| < 1 keeps the warp one-to-one (det J > 0).
    float shear = 2 * kPi * place.tiling.warp / std::min(wavelength.x, wavelength.y);
    if (!(shear < 0.9f))
      v.Fail(*v.Find("warp"), fmt::format("warp {} folds space (2π · warp / wavelength = {:.3g} must stay below 0.9)",
                                          place.tiling.warp, shear));
  } else if (ctx_.version_major() >= 2) {
    // Mitsuba 3: cell-centred; the data spans the unit cube under to_world
    // unless use_grid_bbox.
    place.convention = GridConvention::kCellCentred;
    if (!v.GetBool("use_grid_bbox", false)) {
      place.box.lo = Vec3(0, 0, 0);
      place.box.hi = Vec3(1, 1, 1);
    }
    std::string filter = v.GetString("filter_type", "trilinear");
    if (filter == "trilinear") place.filter = GridFilter::kTrilinear;
    else if (filter == "nearest") place.filter = GridFilter::kNearest;
    else v.Fail(*v.Find("filter_type"), "unknown filter_type '" + filter + "' (trilinear, nearest)");
    std::string wrap = v.GetString("wrap_mode", "clamp");
    if (wrap == "clamp") place.wrap = GridWrap::kClamp;
    else if (wrap == "repeat") place.wrap = GridWrap::kRepeat;
    else if (wrap == "mirror") place.wrap = GridWrap::kMirror;
    else v.Fail(*v.Find("wrap_mode"), "unknown wrap_mode '" + wrap + "' (clamp, repeat, mirror)");
    if (const Property* r = v.Find("raw")) r->used = true;
  } else {
    place.convention = GridConvention::kVertexCentred;
    if (v.Has("min") || v.Has("max")) {
      if (!v.Has("min") || !v.Has("max")) v.Fail("give both min and max, or neither");
      place.box.lo = v.GetVector("min", Vec3(0));
      place.box.hi = v.GetVector("max", Vec3(1));
      for (int a = 0; a < 3; ++a)
        if (!(place.box.lo[a] < place.box.hi[a]) || !std::isfinite(place.box.hi[a] - place.box.lo[a]))
          v.Fail(*v.Find("min"), "the box from min to max is empty or not finite");
    }
    if (const Property* p = v.Find("send_data")) p->used = true;
  }
  ctx_.CheckUnused(v);
  return std::make_shared<GridVolume>(grid, place);
}

std::shared_ptr<const Volume> MediumFactory::BuildVolume(const SceneObject& medium,
                                                         const std::string& name, bool required) {
  const Property* p = medium.Find(name);
  if (!p) {
    if (required) medium.Fail("needs a '" + name + "' volume");
    return nullptr;
  }
  if (p->kind == Property::Kind::kFloat || p->kind == Property::Kind::kInteger ||
      p->kind == Property::Kind::kColor)
    return std::make_shared<ConstVolume>(medium.GetColor(name, Color(0)));
  if (p->kind != Property::Kind::kObject || p->object->tag != "volume")
    medium.Fail(*p, "'" + name + "' must be a <volume>, a float or a colour");
  p->used = true;
  const SceneObject& v = *p->object;
  if (v.type == "gridvolume" || v.type == "bdlc_tiled") return BuildGrid(v);
  if (v.type == "constvolume") {
    std::shared_ptr<const Volume> c;
    if (const Property* val = v.Find("value"); val && val->kind == Property::Kind::kVector)
      c = std::make_shared<ConstVolume>(Color(1), v.GetVector("value", Vec3(0)));
    else
      c = std::make_shared<ConstVolume>(v.GetColor("value", Color(1)));
    ctx_.CheckUnused(v);
    return c;
  }
  v.Fail("unsupported volume type '" + v.type + "' (gridvolume, constvolume, bdlc_tiled)");
}

std::unique_ptr<Medium> MediumFactory::BuildHeterogeneous(const SceneObject& o) {
  bool v3 = ctx_.version_major() >= 2;
  const std::string density_name = v3 ? "sigma_t" : "density";
  std::shared_ptr<const Volume> density = BuildVolume(o, density_name, true);
  auto grid = std::dynamic_pointer_cast<const GridVolume>(density);
  if (!grid)
    o.Fail(*o.Find(density_name), "'" + density_name + "' must be a gridvolume (a constant one is the homogeneous medium)");
  if (grid->channels() != 1)
    o.Fail(*o.Find(density_name), fmt::format("'{}' has {} channels: an RGB extinction grid needs spectral tracking, which bdlc does not have yet; use one channel", density_name, grid->channels()));
  for (float v : grid->grid().data)
    if (v < 0) o.Fail(*o.Find(density_name), "'" + density_name + "' holds a negative value");
  std::shared_ptr<const Volume> albedo = BuildVolume(o, "albedo", !v3);
  if (!albedo) albedo = std::make_shared<ConstVolume>(Color(0.75f));
  if (albedo->Max() > 1 + 1e-6f) o.Fail(*o.Find("albedo"), "albedo exceeds 1");
  if (auto g = std::dynamic_pointer_cast<const GridVolume>(albedo))
    for (float v : g->grid().data)
      if (v < 0) o.Fail(*o.Find("albedo"), "albedo holds a negative value");
  float scale = o.GetFloat("scale", 1.f);
  if (!(scale >= 0) || !std::isfinite(scale)) o.Fail(*o.Find("scale"), "scale must be finite and >= 0");
  if (!v3) {
    std::string method = o.GetString("method", "woodcock");
    if (method != "woodcock" && method != "simpson")
      o.Fail(*o.Find("method"), "unknown method '" + method + "' (woodcock, simpson)");
    IgnoreSamplingKnobs(o, {"method", "step_size"});
  }
  std::shared_ptr<const GridVolume> sggx;
  std::unique_ptr<PhaseFunction> phase = BuildPhase(o, &sggx);
  bool fiber = dynamic_cast<const FiberPhase*>(phase.get()) != nullptr;
  std::shared_ptr<const Volume> orientation;
  if (fiber) {
    orientation = BuildVolume(o, "orientation", true);
    if (auto g = std::dynamic_pointer_cast<const GridVolume>(orientation); g && g->channels() != 3)
      o.Fail(*o.Find("orientation"), fmt::format("the orientation volume has {} channels, not 3", g->channels()));
  } else if (o.Has("orientation")) {
    o.Fail(*o.Find("orientation"), "an orientation volume belongs with a microflake phase function");
  }
  return std::make_unique<HeterogeneousMedium>(grid, albedo, scale, std::move(phase), 1.f, orientation, sggx);
}

}  // namespace bdlc
