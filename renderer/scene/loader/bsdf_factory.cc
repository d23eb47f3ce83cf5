// BSDF factories: one registry entry per Mitsuba plugin name; the context's
// path and error helpers.
#include <filesystem>
#include <functional>
#include <map>

#include <spdlog/spdlog.h>

#include "renderer/core/error.h"
#include "renderer/materials/conductor.h"
#include "renderer/materials/dielectric.h"
#include "renderer/materials/diffuse.h"
#include "renderer/materials/phong.h"
#include "renderer/materials/plastic.h"
#include "renderer/materials/twosided.h"
#include "renderer/materials/ward.h"
#include "renderer/scene/loader/build_context.h"
#include "renderer/scene/loader/ior_tables.h"
#include "renderer/scene/loader/medium_factory.h"
#include "renderer/subsurface/dipole_fit.h"
#include "renderer/subsurface/subsurface_material.h"

namespace bdlc {
namespace fs = std::filesystem;

std::string BuildContext::ResolvePath(const SceneObject& obj, const std::string& name,
                                      const Property* field) const {
  auto fail = [&](const std::string& why) {
    if (field) obj.Fail(*field, why);
    obj.Fail(why);
  };
  if (!allow_files_) fail("file access is disabled (file '" + name + "')");
  fs::path p(name);
  std::vector<std::string> dirs = {directory_};
  dirs.insert(dirs.end(), search_paths_.begin(), search_paths_.end());
  if (p.is_absolute()) dirs = {""};
  for (const std::string& d : dirs) {
    std::string located = locate_((d.empty() ? p : fs::path(d) / p).string());
    if (!located.empty()) return located;
  }
  fail("file '" + name + "' not found (looked in " + dirs.front() + ")");
  return {};  // not reached: fail throws
}

void BuildContext::Unsupported(const SceneObject& obj, const std::string& what) const {
  if (!lenient_) obj.Fail(what + " (pass --lenient to skip it with a warning)");
  Skip("<" + obj.tag + ">: " + what, obj.loc);
}

void BuildContext::CheckUnused(const SceneObject& obj) const {
  for (const std::string& u : obj.Unused()) {
    if (!lenient_) obj.Fail(u + " is not supported by bdlc (pass --lenient to ignore it)");
    Skip("<" + obj.tag + " type='" + obj.type + "'>: ignoring " + u, obj.loc);
  }
}

void BuildContext::Skip(const std::string& what, const SourceLocation& where) const {
  auto [it, fresh] = skipped_.try_emplace(what, Skipped{0, where});
  ++it->second.count;
}

std::string BuildContext::ReportSkipped() const {
  std::string summary;
  for (const auto& [what, s] : skipped_) {
    spdlog::warn("{}: {} ({} {}; skipped: --lenient)", s.first.str(), what, s.count,
                 s.count == 1 ? "time" : "times, the first here");
    summary += (summary.empty() ? "" : "; ") + what + " (" + std::to_string(s.count) + "x)";
  }
  return summary;
}

namespace {

using BsdfFactory = std::function<std::shared_ptr<const Bsdf>(const SceneObject&, BuildContext&)>;

float GetIor(const SceneObject& o, const std::string& name, float def) {
  const Property* p = o.Find(name);
  if (!p) return def;
  if (p->kind == Property::Kind::kString) {
    p->used = true;
    std::optional<float> v = LookupIor(p->s);
    if (!v) o.Fail(*p, "unknown material '" + p->s + "' for an index of refraction");
    return *v;
  }
  float v = o.GetFloat(name, def);
  if (!(v > 0)) o.Fail(*p, "index of refraction must be positive");
  return v;
}

float RelativeEta(const SceneObject& o, float int_def, float ext_def) {
  float eta = GetIor(o, "int_ior", int_def) / GetIor(o, "ext_ior", ext_def);
  if (eta == 1) o.Fail("int_ior equals ext_ior: the interface is invisible");
  return eta;
}

// A parameter given as a nested or referenced texture rather than a value.
bool Textured(const SceneObject& o, const char* name) {
  const Property* p = o.Find(name);
  return p && p->kind == Property::Kind::kObject;
}

// The distribution and its roughness: `alpha` (or `alpha_u`/`alpha_v`), a
// value or a texture (its channels' mean at each point).
Roughness GetRoughness(const SceneObject& o, BuildContext& ctx, bool anisotropic_ok) {
  std::string name = o.GetString("distribution", "beckmann");
  MicrofacetType type;
  if (name == "beckmann") type = MicrofacetType::kBeckmann;
  else if (name == "ggx") type = MicrofacetType::kGGX;
  else o.Fail(*o.Find("distribution"), "unsupported distribution '" + name + "' (beckmann, ggx)");
  bool anisotropic = o.Has("alpha_u") || o.Has("alpha_v");
  if (anisotropic && !anisotropic_ok) o.Fail("anisotropic roughness is not available for this material");
  if (Textured(o, "alpha") || Textured(o, "alpha_u") || Textured(o, "alpha_v")) {
    TextureRef au = ctx.GetTexture(o, anisotropic ? "alpha_u" : "alpha", Color(0.1f));
    TextureRef av = anisotropic ? ctx.GetTexture(o, "alpha_v", Color(0.1f)) : au;
    if (!(au->Average().Average() > 0) || !(av->Average().Average() > 0))
      o.Fail("a roughness texture must not be zero everywhere");
    return Roughness(type, au, av);
  }
  float au, av;
  if (anisotropic) {
    au = o.GetFloat("alpha_u", 0.1f);
    av = o.GetFloat("alpha_v", 0.1f);
  } else {
    au = av = o.GetFloat("alpha", 0.1f);
  }
  if (!(au > 0) || !(av > 0) || !std::isfinite(au) || !std::isfinite(av))
    o.Fail("roughness must be positive and finite");
  return Roughness(Microfacet(type, au, av));
}

// Explicit complex index of refraction, relative to the exterior medium.
ConductorIor ExplicitConductor(const SceneObject& o) {
  if (o.Has("material")) o.Fail("give either 'material' or 'eta'/'k', not both");
  ConductorIor ior{o.GetColor("eta", Color(0.f)), o.GetColor("k", Color(1.f)), false};
  float ext = o.GetFloat("ext_eta", 1.f);
  if (!(ext > 0)) o.Fail("ext_eta must be positive");
  ior.eta = ior.eta / ext;
  ior.k = ior.k / ext;
  return ior;
}

std::shared_ptr<const Bsdf> MakeDiffuse(const SceneObject& o, BuildContext& ctx) {
  return std::make_shared<Diffuse>(ctx.GetTexture(o, "reflectance", Color(0.5f)));
}

std::shared_ptr<const Bsdf> MakePhong(const SceneObject& o, BuildContext& ctx) {
  TextureRef kd = ctx.GetTexture(o, "diffuse_reflectance", Color(0.5f));
  TextureRef ks = ctx.GetTexture(o, "specular_reflectance", Color(0.2f));
  if (Textured(o, "exponent")) return std::make_shared<Phong>(kd, ks, ctx.GetTexture(o, "exponent", Color(30)));
  float n = o.GetFloat("exponent", 30);
  if (!(n >= 0) || !std::isfinite(n)) o.Fail("exponent must be non-negative");
  return std::make_shared<Phong>(kd, ks, n);
}

std::shared_ptr<const Bsdf> MakeWard(const SceneObject& o, BuildContext& ctx) {
  std::string v = o.GetString("variant", "balanced");
  WardVariant variant;
  if (v == "ward") variant = WardVariant::kWard;
  else if (v == "ward-duer") variant = WardVariant::kWardDuer;
  else if (v == "balanced") variant = WardVariant::kBalanced;
  else o.Fail(*o.Find("variant"), "unknown Ward variant '" + v + "' (ward, ward-duer, balanced)");
  TextureRef kd = ctx.GetTexture(o, "diffuse_reflectance", Color(0.5f));
  TextureRef ks = ctx.GetTexture(o, "specular_reflectance", Color(0.2f));
  bool isotropic = o.Has("alpha");
  if (Textured(o, "alpha") || Textured(o, "alpha_u") || Textured(o, "alpha_v")) {
    TextureRef au = ctx.GetTexture(o, isotropic ? "alpha" : "alpha_u", Color(0.1f));
    TextureRef av = isotropic ? au : ctx.GetTexture(o, "alpha_v", Color(0.1f));
    if (!(au->Average().Average() > 0) || !(av->Average().Average() > 0))
      o.Fail("a roughness texture must not be zero everywhere");
    return std::make_shared<Ward>(kd, ks, au, av, variant);
  }
  float au = o.GetFloat("alpha_u", 0.1f), av = o.GetFloat("alpha_v", 0.1f);
  if (isotropic) au = av = o.GetFloat("alpha", 0.1f);
  if (!(au > 0) || !(av > 0)) o.Fail("roughness must be positive");
  return std::make_shared<Ward>(kd, ks, au, av, variant);
}

ConductorIor ConductorFromMaterial(const SceneObject& o, BuildContext& ctx) {
  if (o.Has("eta") || o.Has("k")) return ExplicitConductor(o);
  // Mitsuba 0.6 defaults to copper, Mitsuba 3 to a perfect mirror.
  std::string def = ctx.version_major() < 2 ? "Cu" : "none";
  std::string name = o.GetString("material", def);
  std::optional<ConductorIor> ior = LookupConductor(name);
  if (!ior) {
    const Property* p = o.Find("material");
    if (p) o.Fail(*p, "unknown conductor '" + name + "' (known: " + ConductorNames() + ")");
    o.Fail("unknown conductor '" + name + "'");
  }
  float ext = o.GetFloat("ext_eta", 1.f);
  if (!(ext > 0)) o.Fail("ext_eta must be positive");
  ior->eta = ior->eta / ext;
  ior->k = ior->k / ext;
  return *ior;
}

std::shared_ptr<const Bsdf> MakeConductor(const SceneObject& o, BuildContext& ctx) {
  ConductorIor ior = ConductorFromMaterial(o, ctx);
  return std::make_shared<Conductor>(ior, ctx.GetTexture(o, "specular_reflectance", Color(1.f)));
}

std::shared_ptr<const Bsdf> MakeRoughConductor(const SceneObject& o, BuildContext& ctx) {
  ConductorIor ior = ConductorFromMaterial(o, ctx);
  return std::make_shared<RoughConductor>(GetRoughness(o, ctx, true), ior,
                                          ctx.GetTexture(o, "specular_reflectance", Color(1.f)));
}

PlasticParams GetPlastic(const SceneObject& o, BuildContext& ctx) {
  PlasticParams p;
  p.eta = RelativeEta(o, 1.49f, 1.000277f);
  p.diffuse = ctx.GetTexture(o, "diffuse_reflectance", Color(0.5f));
  p.specular = ctx.GetTexture(o, "specular_reflectance", Color(1.f));
  p.nonlinear = o.GetBool("nonlinear", false);
  return p;
}

std::shared_ptr<const Bsdf> MakePlastic(const SceneObject& o, BuildContext& ctx) {
  return std::make_shared<Plastic>(GetPlastic(o, ctx), std::nullopt);
}

std::shared_ptr<const Bsdf> MakeRoughPlastic(const SceneObject& o, BuildContext& ctx) {
  PlasticParams p = GetPlastic(o, ctx);
  return std::make_shared<Plastic>(std::move(p), GetRoughness(o, ctx, false));
}

DielectricParams GetDielectric(const SceneObject& o, BuildContext& ctx) {
  DielectricParams p;
  p.eta = RelativeEta(o, 1.5046f, 1.000277f);
  p.specular_reflectance = ctx.GetTexture(o, "specular_reflectance", Color(1.f));
  p.specular_transmittance = ctx.GetTexture(o, "specular_transmittance", Color(1.f));
  return p;
}

std::shared_ptr<const Bsdf> MakeDielectric(const SceneObject& o, BuildContext& ctx) {
  return std::make_shared<Dielectric>(GetDielectric(o, ctx));
}

std::shared_ptr<const Bsdf> MakeThinDielectric(const SceneObject& o, BuildContext& ctx) {
  return std::make_shared<ThinDielectric>(GetDielectric(o, ctx));
}

std::shared_ptr<const Bsdf> MakeRoughDielectric(const SceneObject& o, BuildContext& ctx) {
  DielectricParams p = GetDielectric(o, ctx);
  return std::make_shared<RoughDielectric>(std::move(p), GetRoughness(o, ctx, true));
}

std::shared_ptr<const Bsdf> MakeTwoSided(const SceneObject& o, BuildContext& ctx) {
  auto nested = o.TakeChildren("bsdf");
  if (nested.empty() || nested.size() > 2) o.Fail("needs one or two nested BSDFs");
  auto front = ctx.GetBsdf(nested[0]);
  auto back = nested.size() == 2 ? ctx.GetBsdf(nested[1]) : front;
  for (const auto& b : {front, back}) {
    if (b->lobes() & (kGlossyTransmission | kDeltaTransmission))
      o.Fail("a two-sided BSDF cannot wrap a transmissive one");
    if (b->lobes() & kSubsurface)
      o.Fail("a two-sided BSDF cannot wrap a subsurface one (light enters and leaves it on the side it arrives from)");
  }
  return std::make_shared<TwoSided>(front, back);
}

// Ours (ALGORITHM.md §6b): `profile` burley (default) or exponential,
// `albedo` (rgb or texture, in [0, 1]), `radius` (rgb, scene units: d or
// ℓ per channel) times `scale`, and `eta` (default 1: no boundary).
std::shared_ptr<const Bsdf> MakeSubsurface(const SceneObject& o, BuildContext& ctx) {
  std::string name = o.GetString("profile", "burley");
  ProfileShape shape = ProfileShape::kBurley;
  if (name == "exponential") shape = ProfileShape::kExponential;
  else if (name != "burley") o.Fail(*o.Find("profile"), "unknown profile '" + name + "' (burley, exponential)");
  if (!o.Has("radius")) o.Fail("needs a 'radius' (rgb, in scene units: how far light travels under the surface)");
  Color radius = o.GetColor("radius", Color(1.f));
  float scale = o.GetFloat("scale", 1.f);
  if (const Property* p = o.Find("scale"); p && !(scale > 0 && std::isfinite(scale)))
    o.Fail(*p, "scale must be positive and finite");
  radius = radius * scale;
  for (int c = 0; c < 3; ++c)
    if (!(radius[c] > 0) || !std::isfinite(radius[c]))
      o.Fail(*o.Find("radius"), "radius times scale must be positive and finite in every channel");
  TextureRef albedo = ctx.GetTexture(o, "albedo", Color(0.8f));
  float max_albedo = 1;
  if (!Textured(o, "albedo")) {
    Color a = albedo->Average();
    max_albedo = a.Max();
    if (!(a.Min() >= 0) || !(max_albedo <= 1))
      o.Fail(*o.Find("albedo"), "albedo must lie in [0, 1] in every channel");
  } else if (Color a = albedo->Average(); !(a.Min() >= 0) || !(a.Max() <= 1)) {
    o.Fail(*o.Find("albedo"), "an albedo texture must lie in [0, 1] (its mean does not)");
  }
  float eta = o.GetFloat("eta", 1.f);
  if (const Property* p = o.Find("eta"); p && !(eta > 0 && std::isfinite(eta)))
    o.Fail(*p, "eta must be positive and finite");
  return std::make_shared<SubsurfaceMaterial>(DiffusionProfile(shape, radius), albedo, eta, max_albedo);
}

const std::map<std::string, BsdfFactory>& Registry() {
  static const std::map<std::string, BsdfFactory> kRegistry = {
      {"diffuse", MakeDiffuse},
      {"phong", MakePhong},
      {"ward", MakeWard},
      {"conductor", MakeConductor},
      {"roughconductor", MakeRoughConductor},
      {"plastic", MakePlastic},
      {"roughplastic", MakeRoughPlastic},
      {"dielectric", MakeDielectric},
      {"thindielectric", MakeThinDielectric},
      {"roughdielectric", MakeRoughDielectric},
      {"twosided", MakeTwoSided},
      {"subsurface", MakeSubsurface},
  };
  return kRegistry;
}

}  // namespace

std::shared_ptr<const Bsdf> BuildContext::GetBsdf(const std::shared_ptr<SceneObject>& obj) {
  auto it = bsdfs_.find(obj.get());
  if (it != bsdfs_.end()) return it->second;
  std::shared_ptr<const Bsdf> b = BuildBsdf(*obj);
  bsdfs_[obj.get()] = b;
  return b;
}

namespace {

bool IsSurfaceWrapper(const std::string& type) {
  return type == "mask" || type == "bumpmap" || type == "normalmap";
}

// Mitsuba 0.6's and 3's bumpmap: a height field h = scale · texture (its
// channels' mean) displaces the surface along the shading normal; the
// normal of the displaced surface, ∂p/∂u + n ∂h/∂u × ∂p/∂v + n ∂h/∂v, by
// central differences one texel (or the footprint, if wider) apart.
Vec3 BumpNormal(const Texture& height, float scale, const ShadingPoint& sp) {
  float step = std::max({sp.uv_width, height.DetailWidth(), 1e-4f});
  auto at = [&](float du, float dv) {
    return height.Eval({sp.uv + Vec2(du, dv), sp.uv_width}).Average() * scale;
  };
  float dhdu = (at(step, 0) - at(-step, 0)) / (2 * step);
  float dhdv = (at(0, step) - at(0, -step)) / (2 * step);
  const Vec3& n = sp.frame.n;
  Vec3 nb = Cross(sp.dpdu + n * dhdu, sp.dpdv + n * dhdv);
  return Dot(nb, n) < 0 ? -nb : nb;
}

// Mitsuba 3's normalmap: the texture's RGB in [0, 1] is a unit normal,
// 2 rgb − 1, in the shading frame (s along ∂p/∂u).
Vec3 MappedNormal(const Texture& normals, const ShadingPoint& sp) {
  Color c = normals.Eval({sp.uv, sp.uv_width});
  return sp.frame.ToWorld(Vec3(2 * c.r - 1, 2 * c.g - 1, 2 * c.b - 1));
}

}  // namespace

BuildContext::Surface BuildContext::GetSurface(const std::shared_ptr<SceneObject>& obj) {
  Surface s;
  std::shared_ptr<SceneObject> o = obj;
  // Wrappers, outermost first, each at most once: mask (opacity, a colour
  // or texture, default 0.5), bumpmap or normalmap, around one BSDF.
  while (IsSurfaceWrapper(o->type)) {
    std::vector<std::shared_ptr<SceneObject>> nested = o->TakeChildren("bsdf");
    if (auto named = o->GetObject("bsdf")) nested.push_back(named);
    if (nested.size() != 1) o->Fail("a " + o->type + " needs one nested BSDF");
    if (o->type == "mask") {
      if (s.opacity) o->Fail("a mask inside a mask: give one opacity");
      s.opacity = GetTexture(*o, "opacity", Color(0.5f));
    } else {
      if (s.shading_normal) o->Fail("a " + o->type + " inside a bump or normal map: give one");
      // The texture: a nested <texture>, or a named one (Mitsuba 3's
      // `normalmap`, or any name).
      std::vector<std::shared_ptr<SceneObject>> textures = o->TakeChildren("texture");
      for (const Property& p : o->props)
        if (p.kind == Property::Kind::kObject && p.object->tag == "texture") {
          p.used = true;
          textures.push_back(p.object);
        }
      if (textures.size() != 1) o->Fail("a " + o->type + " needs one texture");
      TextureRef t = GetTextureObject(textures[0]);
      if (o->type == "bumpmap") {
        float scale = o->GetFloat("scale", 1.f);
        if (!std::isfinite(scale)) o->Fail(*o->Find("scale"), "scale must be finite");
        s.shading_normal = [t, scale](const ShadingPoint& sp) { return BumpNormal(*t, scale, sp); };
      } else {
        s.shading_normal = [t](const ShadingPoint& sp) { return MappedNormal(*t, sp); };
      }
    }
    CheckUnused(*o);
    o = nested[0];
  }
  s.bsdf = GetBsdf(o);
  return s;
}

std::shared_ptr<const Bsdf> BuildContext::GetDipole(const SceneObject& o, const SceneObject* boundary) {
  if (o.type != "dipole") o.Fail("unsupported subsurface model '" + o.type + "' (dipole)");
  float scale = o.GetFloat("scale", 1.f);
  if (const Property* p = o.Find("scale"); p && !(scale > 0 && std::isfinite(scale)))
    o.Fail(*p, "scale must be positive and finite");
  Mitsuba06Coefficients c = ReadMitsuba06Coefficients(o, scale);
  float eta = GetIor(o, "int_ior", c.preset_eta) / GetIor(o, "ext_ior", 1.f);
  std::string why;
  std::optional<DipoleFit> fit = FitBurleyToDipole(c.sigma_s_reduced, c.sigma_a, eta, &why);
  if (!fit) o.Fail("the dipole gives no valid profile: " + why);
  // Mitsuba's irradiance-cache knobs: its integration, not the material.
  for (const char* knob : {"irr_samples", "irr_trees", "quality", "sample_multiplier", "max_depth"})
    if (const Property* p = o.Find(knob)) p->used = true;
  CheckUnused(o);
  if (boundary && boundary->type != "dielectric" && boundary->type != "null")
    spdlog::warn("{}: the shape's <bsdf type='{}'> is replaced by the dipole's smooth boundary (eta {:.4g})",
                 boundary->loc.str(), boundary->type, eta);
  return std::make_shared<SubsurfaceMaterial>(DiffusionProfile(ProfileShape::kBurley, fit->radius),
                                              MakeConstant(fit->albedo), eta, fit->albedo.Max());
}

std::shared_ptr<const Bsdf> BuildContext::BuildBsdf(const SceneObject& o) {
  if (o.tag != "bsdf") o.Fail("expected a <bsdf>");
  if (o.type == "mask")
    o.Fail("a mask must be a shape's own BSDF (its opacity belongs to the surface), not inside another BSDF");
  if (o.type == "bumpmap" || o.type == "normalmap")
    o.Fail("a " + o.type + " must be a shape's own BSDF (it perturbs the surface's shading frame), not inside "
           "another BSDF");
  const auto& registry = Registry();
  auto it = registry.find(o.type);
  if (it == registry.end()) {
    // Wrappers (bump maps, masks, ...) keep their nested BSDF under --lenient.
    auto nested = o.TakeChildren("bsdf");
    Unsupported(o, "BSDF type '" + o.type + "' is not supported yet" +
                       (nested.size() == 1 ? "; using its nested BSDF" : "; using diffuse 0.5"));
    if (nested.size() == 1) return GetBsdf(nested[0]);
    return std::make_shared<Diffuse>(MakeConstant(Color(0.5f)));
  }
  std::shared_ptr<const Bsdf> b = it->second(o, *this);
  CheckUnused(o);
  return b;
}

}  // namespace bdlc
