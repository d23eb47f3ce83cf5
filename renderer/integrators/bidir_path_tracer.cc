#include "renderer/integrators/bidir_path_tracer.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "renderer/integrators/bdpt_weights.h"
#include "renderer/integrators/camera_sample.h"
#include "renderer/materials/bsdf.h"
#include "renderer/scene/medium_transport.h"
#include "renderer/scene/random_line_exits.h"
#include "renderer/subsurface/subsurface_material.h"

namespace bdlc {
namespace {

struct PathVertex {
  enum class Kind : uint8_t { kCamera, kSurface, kMedium, kLight, kEscaped };
  Kind kind = Kind::kSurface;
  // kSurface: the hit. kLight: p, p_error and ng (the emitter's normal) of
  // the path's origin. kCamera and kMedium: p.
  SurfaceHit hit;
  // The medium the subpath's ray arrived in (kMedium: the vertex's own),
  // and a medium vertex's phase parameters.
  int medium = -1;
  PhaseContext phase_ctx;
  const Light* light = nullptr;  // kLight: its light; kSurface: the emitter hit, if any
  // Where a vertex at infinity lies, seen from the scene: an escaped eye
  // ray's direction, or the direction toward a light at infinity.
  Vec3 w;
  Vec3 wo;     // toward the previous vertex of its own subpath (world, unit)
  Color beta;  // the subpath's weight up to and including this vertex
  // Densities of sampling this vertex from its own subpath's side (fwd) and
  // from the other's (rev), as StrategyVertex holds them.
  double pdf_fwd = 0, pdf_rev = 0;
  bool delta = false;  // the subpath scattered here through a delta lobe
  // The material whose subsurface segment led here from the subpath's
  // previous vertex (this is its exit); null for an ordinary segment.
  const SubsurfaceMaterial* exit_of = nullptr;

  const Vec3& p() const { return hit.p; }
  // A vertex a connection or light sample may scatter at.
  bool Scatters() const {
    return kind == Kind::kMedium || (kind == Kind::kSurface && hit.bsdf->HasNonDelta());
  }
  bool AtInfinity() const {
    return kind == Kind::kEscaped || (kind == Kind::kLight && light->AtInfinity());
  }
  bool OnSurface() const {
    return kind == Kind::kSurface || (kind == Kind::kLight && light->kind() == Light::Kind::kArea);
  }
};

// A direction is usable at a surface only where shading and geometric
// normals agree on its side (as pt and the VPL pass require).
bool SameSide(const SurfaceHit& h, const Vec3& w_world, const Vec3& w_local) {
  return Dot(w_world, h.ng) * w_local.z > 0;
}

Vec3 DirectionTo(const PathVertex& from, const PathVertex& to) {
  return to.AtInfinity() ? to.w : Normalize(to.p() - from.p());
}

// A solid-angle density at `from` as a density of `next` over area.
double ToArea(double pdf, const Vec3& from, const PathVertex& next) {
  if (next.AtInfinity()) return pdf;
  Vec3 d = next.p() - from;
  double d2 = LengthSquared(d);
  if (!(d2 > 0)) return 0;
  double cos = next.OnSurface() ? AbsDot(next.hit.ng, d) / std::sqrt(d2) : 1;
  return pdf * cos / d2;
}

// Density of `v`, a surface or medium vertex, sampling `next` by its BSDF
// or phase function when reached from `toward_prev`. Distance sampling and
// transmittance are in no density (MEDIA.md §2: pbrt's rule): the weights
// still sum to one, so bdpt stays unbiased.
double PdfScatter(const Scene& scene, const PathVertex& v, const Vec3& toward_prev,
                  const PathVertex& next) {
  if (v.kind == PathVertex::Kind::kMedium)
    return ToArea(scene.medium(v.medium)->phase().Pdf(toward_prev, DirectionTo(v, next), v.phase_ctx),
                  v.p(), next);
  const Frame& f = v.hit.frame;
  BsdfContext ctx{v.hit.uv, Transport::kRadiance, v.hit.uv_width};
  float pdf = v.hit.bsdf->Pdf(f.ToLocal(toward_prev), f.ToLocal(DirectionTo(v, next)), ctx);
  return ToArea(pdf, v.p(), next);
}

// Density of sampling `entry` from `exit` across their subsurface segment
// of `m`, for a path arriving at `exit` along `toward` (world, unit): it
// enters with F_t, and a chord of its profile finds `entry` with the
// expected hit density — the estimator's own 'density' (every exit
// counts), which keeps the balance weights summing to one.
double PdfUnderSurface(const SubsurfaceMaterial& m, const PathVertex& exit, const Vec3& toward,
                       const PathVertex& entry) {
  float cos = exit.hit.frame.ToLocal(toward).z;
  return (1 - m.Reflectance(cos)) * m.profile().HitDensity(Length(entry.p() - exit.p()));
}

// Density of `light` starting a path at `v` (its point, or its direction
// for lights at infinity), light selection included.
double LightOriginPdf(const Scene& scene, const Light* light, const PathVertex& v) {
  double pmf = scene.LightPmf(light);
  if (light->IsDelta()) return pmf;
  if (light->AtInfinity()) return pmf * light->PdfBackground(v.w);
  return pmf * light->PdfLe(v.hit.ng, {}).pos;
}

// Density of `next` as the first vertex after `v`, the origin of a path of `light`.
double PdfFromLight(const Light* light, const PathVertex& v, const PathVertex& next) {
  if (light->AtInfinity()) {
    double cos = next.OnSurface() ? AbsDot(next.hit.ng, v.w) : 1;
    return light->PdfLe({}, -v.w).pos * cos;
  }
  Vec3 d = Normalize(next.p() - v.p());
  return ToArea(light->PdfLe(v.hit.ng, d).dir, v.p(), next);
}

// The weight of strategy (s, t): light vertices y[0 .. s−1] (for s = 1 the
// light sample), eye vertices eye[1 .. t−1] (eye[0] is the camera). For
// s = 0 eye[t−1] is on `emitter`. Each subpath's stored densities, then the
// four the join changes: both endpoints' and their predecessors' from the
// other side.
double StrategyWeight(const Scene& scene, const std::vector<PathVertex>& eye, int t,
                      const PathVertex* y, int s, const Light* emitter,
                      std::vector<StrategyVertex>* mis) {
  int k = s + t - 1;
  mis->resize(size_t(k));
  std::vector<StrategyVertex>& m = *mis;
  for (int i = 0; i < s; ++i)
    m[i] = {y[i].pdf_fwd, y[i].pdf_rev, i == 0 || !y[i].delta, y[i].exit_of != nullptr};
  for (int j = 1; j < t; ++j) m[s + t - 1 - j] = {eye[j].pdf_rev, eye[j].pdf_fwd, !eye[j].delta};
  // eye[j] an exit: the segment from eye[j − 1] (after it in light order) is subsurface.
  for (int j = 2; j < t; ++j) m[s + t - j].subsurface_before = eye[j].exit_of != nullptr;
  const PathVertex& z = eye[t - 1];
  m[s].connectable = true;
  if (s == 0) {
    m[0].pdf_light = LightOriginPdf(scene, emitter, z);
    if (t >= 3) m[1].pdf_light = PdfFromLight(emitter, z, eye[t - 2]);
    return BalanceWeight(m, 0, true);
  }
  const PathVertex& q = y[s - 1];
  m[s - 1].connectable = true;
  m[s].pdf_light = s == 1 ? PdfFromLight(q.light, q, z) : PdfScatter(scene, q, q.wo, z);
  m[s - 1].pdf_eye = PdfScatter(scene, z, z.wo, q);
  if (t >= 3)
    m[s + 1].pdf_light = z.exit_of ? PdfUnderSurface(*z.exit_of, z, DirectionTo(z, q), eye[t - 2])
                                   : PdfScatter(scene, z, DirectionTo(z, q), eye[t - 2]);
  if (s >= 2)
    m[s - 2].pdf_eye = q.exit_of ? PdfUnderSurface(*q.exit_of, q, DirectionTo(q, z), y[s - 2])
                                 : PdfScatter(scene, q, DirectionTo(q, z), y[s - 2]);
  return BalanceWeight(m, s, !y[0].light->IsDelta());
}

struct Subpaths {
  std::vector<PathVertex> eye, light;
  std::vector<StrategyVertex> mis;
  std::vector<SurfaceHit> exits;  // a subsurface chord's hits
};

}  // namespace

BidirPathTracer::BidirPathTracer(const Scene& scene, BdptSettings settings)
    : scene_(scene), s_(settings) {}

namespace {

class SampleTracer {
 public:
  SampleTracer(const Scene& scene, const BdptSettings& s, Sampler& sampler, Subpaths& paths,
               RenderCounters* counters)
      : scene_(scene), s_(s), sampler_(sampler), p_(paths), counters_(counters) {}

  Color Li(const Ray& camera_ray) {
    TraceEyeSubpath(camera_ray);
    TraceLightSubpath();
    Color L(0.f);
    for (int t = 2; t <= int(p_.eye.size()); ++t) {
      L += EmitterReached(t);
      const PathVertex& z = p_.eye[t - 1];
      if (!z.Scatters()) continue;
      if (s_.max_depth < 0 || t <= s_.max_depth) L += LightSampled(t);
      for (int s = 2; s <= int(p_.light.size()); ++s) {
        if (s_.max_depth >= 0 && s + t - 1 > s_.max_depth) break;
        L += SubpathsJoined(t, s);
      }
    }
    return L;
  }

 private:
  // Whether a subpath may scatter at its vertex `depth` (segments so far).
  bool MayContinue(int depth) const { return s_.max_depth < 0 || depth < s_.max_depth; }

  // The next ray from a surface vertex: through media it starts on the
  // surface (medium_transport.h), otherwise from the offset origin.
  Ray Leave(const SurfaceHit& hit, const Vec3& d) const {
    return scene_.has_media() ? MediumRay(hit, d) : hit.SpawnRay(d);
  }

  // Where the ray goes next, crossing index-matched boundaries on the way:
  // a medium or surface vertex, filled into *v (with the throughput's
  // flight weight in *beta and the unit direction in *d), or the escape.
  // kEnd: no throughput left, or a boundary met from the wrong side.
  enum class Next { kVertex, kEscaped, kEnd };
  Next Advance(Ray* ray, Vec3* d, int* medium, Color* beta, PathVertex* v) {
    MediumStep step = AdvanceThroughMedia(scene_, ray, medium, beta, sampler_, counters_);
    *d = step.d;
    switch (step.kind) {
      case MediumStep::Kind::kMedium:
        v->kind = PathVertex::Kind::kMedium;
        v->phase_ctx = step.flight.phase_ctx;
        break;
      case MediumStep::Kind::kSurface:
        break;
      case MediumStep::Kind::kEscaped:
        return Next::kEscaped;
      case MediumStep::Kind::kEnd:
        return Next::kEnd;
    }
    v->hit = step.hit;
    v->light = step.hit.light;
    v->medium = *medium;
    return Next::kVertex;
  }

  // A direction sampled at `cur` by its phase function or BSDF, for a
  // subpath transporting `mode`: its weight (with the adjoint shading-normal
  // factor for importance, Veach 1997, eq. 5.19), its solid-angle density,
  // and that of sampling the way back. nullopt ends the subpath.
  struct Scattered {
    Vec3 wi;
    Color weight;
    float pdf, pdf_back;
    bool delta = false;
    float eta = 1;
  };
  std::optional<Scattered> ScatterAt(PathVertex& cur, Transport mode) {
    if (cur.kind == PathVertex::Kind::kMedium) {
      const PhaseFunction& phase = scene_.medium(cur.medium)->phase();
      std::optional<PhaseSample> ps = phase.Sample(cur.wo, sampler_.Next2D(), cur.phase_ctx);
      if (!ps) return std::nullopt;
      return Scattered{ps->wi, Color(ps->weight), ps->pdf, phase.Pdf(ps->wi, cur.wo, cur.phase_ctx)};
    }
    cur.hit.FaceFrameTo(cur.wo);
    const Frame& frame = cur.hit.frame;
    Vec3 wo = frame.ToLocal(cur.wo);
    if (!SameSide(cur.hit, cur.wo, wo)) return std::nullopt;
    BsdfContext ctx{cur.hit.uv, mode, cur.hit.uv_width};
    float u_lobe = sampler_.Next1D();
    Vec2 u = sampler_.Next2D();
    std::optional<BsdfSample> bs = cur.hit.bsdf->Sample(wo, u_lobe, u, ctx);
    if (!bs) return std::nullopt;
    Vec3 wi_world = frame.ToWorld(bs->wi);
    float cos_i_g = Dot(wi_world, cur.hit.ng);
    if (cos_i_g * bs->wi.z <= 0) return std::nullopt;
    Color weight = bs->weight;
    if (mode == Transport::kImportance)
      weight = weight * (std::abs(wo.z * cos_i_g) / std::abs(Dot(cur.wo, cur.hit.ng) * bs->wi.z));
    return Scattered{wi_world, weight, bs->pdf, bs->delta ? 1.f : cur.hit.bsdf->Pdf(bs->wi, wo, ctx),
                     bs->delta, bs->eta};
  }

  // At a subsurface material, the last vertex of `path`: the boundary's
  // specular reflection (kReflected, its direction in *sc), or a
  // subsurface segment to an exit, appended to `path` as its next vertex
  // with the weight in *beta (kExited); kEnd: the subpath ends here.
  enum class Under { kReflected, kExited, kEnd };
  Under EnterSurface(std::vector<PathVertex>& path, const SubsurfaceMaterial& m, Color* beta,
                     std::optional<Scattered>* sc) {
    PathVertex& cur = path.back();
    cur.hit.FaceFrameTo(cur.wo);
    const Frame& frame = cur.hit.frame;
    Vec3 wo = frame.ToLocal(cur.wo);
    if (!SameSide(cur.hit, cur.wo, wo)) return Under::kEnd;
    float fr = m.Reflectance(wo.z);
    if (sampler_.Next1D() < fr) {
      Vec3 wi(-wo.x, -wo.y, wo.z), wi_world = frame.ToWorld(wi);
      if (!SameSide(cur.hit, wi_world, wi)) return Under::kEnd;
      *sc = Scattered{wi_world, Color(1.f), 1, 1, true};
      return Under::kReflected;
    }
    std::optional<SubsurfaceExitSample> exit = SampleSubsurfaceExit(scene_, cur.hit, cur.wo, m, sampler_, &p_.exits);
    if (!exit) return Under::kEnd;
    cur.delta = false;
    // The other side reaches the previous vertex from here as from an exit.
    PathVertex& prev = path[path.size() - 2];
    if (prev.kind != PathVertex::Kind::kCamera) prev.pdf_rev = ToArea(std::abs(wo.z) * kInvPi, cur.p(), prev);
    *beta *= m.EntryWeight({cur.hit.uv, Transport::kRadiance, cur.hit.uv_width}) * exit->weight;
    PathVertex out;
    out.kind = PathVertex::Kind::kSurface;
    out.hit = exit->hit;
    out.medium = cur.medium;
    out.wo = exit->hit.frame.n;  // the exit's BSDF needs no direction of arrival
    out.beta = *beta;
    out.pdf_fwd = (1 - fr) * m.profile().HitDensity(Length(out.p() - cur.p()));
    out.exit_of = &m;
    path.push_back(out);
    return Under::kExited;
  }

  // The density with which `cur` sampling toward its successor would, from
  // the other side, have sampled `prev`.
  double PdfBack(const PathVertex& cur, const PathVertex& prev, const Scattered& sc) const {
    if (cur.exit_of) return PdfUnderSurface(*cur.exit_of, cur, sc.wi, prev);
    return ToArea(sc.pdf_back, cur.p(), prev);
  }

  // The ray leaving `cur` along `wi`, and the medium it is in.
  Ray RayFrom(const PathVertex& cur, const Vec3& wi, int* medium) const {
    if (cur.kind == PathVertex::Kind::kMedium) return Ray{cur.p(), wi};
    *medium = MediumAfter(scene_, cur.hit, wi, *medium);
    return Leave(cur.hit, wi);
  }

  void TraceEyeSubpath(Ray ray) {
    std::vector<PathVertex>& eye = p_.eye;
    eye.clear();
    PathVertex cam;
    cam.kind = PathVertex::Kind::kCamera;
    cam.hit.p = ray.o;
    cam.beta = Color(1.f);
    cam.medium = scene_.camera_medium();
    eye.push_back(cam);
    Color beta(1.f);
    double pdf_dir = 0;  // solid angle; 1 after a delta bounce
    bool after_delta = false;
    float eta_scale = 1;
    int medium = scene_.camera_medium();
    for (int depth = 1;; ++depth) {
      PathVertex v;
      Vec3 d;
      Next next = Advance(&ray, &d, &medium, &beta, &v);
      if (next == Next::kEnd) break;
      v.wo = -d;
      v.beta = beta;
      if (next == Next::kEscaped) {
        if (scene_.infinite_lights().empty()) break;
        v.kind = PathVertex::Kind::kEscaped;
        v.w = d;
        v.pdf_fwd = pdf_dir;
        eye.push_back(v);
        break;
      }
      v.pdf_fwd = after_delta || depth == 1 ? pdf_dir : ToArea(pdf_dir, eye.back().p(), v);
      eye.push_back(v);
      if (!MayContinue(depth)) break;
      std::optional<Scattered> sc;
      if (const SubsurfaceMaterial* m = AsSubsurface(eye.back().hit.bsdf)) {
        Under under = EnterSurface(eye, *m, &beta, &sc);
        if (under == Under::kEnd) break;
        if (under == Under::kExited && (++depth, !MayContinue(depth))) break;
      }
      PathVertex& cur = eye.back();
      PathVertex& prev = eye[eye.size() - 2];
      if (!sc) sc = ScatterAt(cur, Transport::kRadiance);
      if (!sc) break;
      cur.delta = sc->delta;
      if (prev.kind != PathVertex::Kind::kCamera) prev.pdf_rev = sc->delta ? 1 : PdfBack(cur, prev, *sc);
      pdf_dir = sc->delta ? 1 : sc->pdf;
      after_delta = sc->delta;
      beta *= sc->weight;
      eta_scale *= sc->eta * sc->eta;
      if (beta.IsBlack()) break;
      if (depth >= s_.rr_depth) {
        float q = std::min(beta.Max() * eta_scale, 0.95f);
        if (sampler_.Next1D() >= q) break;
        beta *= 1 / q;
      }
      ray = RayFrom(cur, sc->wi, &medium);
    }
  }

  void TraceLightSubpath() {
    std::vector<PathVertex>& light = p_.light;
    light.clear();
    float u_light = sampler_.Next1D();
    Vec2 u_pos = sampler_.Next2D(), u_dir = sampler_.Next2D();
    // Light vertex j joins eye subpaths of ≥ 2 vertices: j ≤ max_depth − 2.
    if (s_.max_depth >= 0 && s_.max_depth < 2) return;
    float pmf;
    const Light* emitter = scene_.SampleLight(u_light, &pmf);
    if (!emitter || !(pmf > 0)) return;
    EmissionSample e = emitter->SampleLe(u_pos, u_dir);
    if (!e.valid || e.weight.IsBlack()) return;
    PathVertex y0;
    y0.kind = PathVertex::Kind::kLight;
    y0.light = emitter;
    y0.hit.p = e.p;
    y0.hit.p_error = e.p_error;
    y0.hit.ng = e.n;
    y0.w = e.n;  // toward the light, for lights at infinity
    y0.pdf_fwd = LightOriginPdf(scene_, emitter, y0);
    light.push_back(y0);

    Color start = e.weight / pmf, beta = start;
    Vec3 origin = emitter->kind() == Light::Kind::kArea ? OffsetRayOrigin(e.p, e.p_error, e.n, e.d) : e.p;
    Ray ray{origin, e.d};
    int medium = scene_.LightMedium(emitter);  // a point, spot or directional light's, an area light's exterior
    for (int depth = 1; s_.max_depth < 0 || depth <= s_.max_depth - 2; ++depth) {
      PathVertex v;
      Vec3 d;
      if (Advance(&ray, &d, &medium, &beta, &v) != Next::kVertex) break;
      v.wo = -d;
      v.beta = beta;
      const PathVertex& before = light.back();
      v.pdf_fwd = depth == 1 ? PdfFromLight(emitter, before, v)
                  : before.delta ? 1
                                 : ToArea(pdf_dir_, before.p(), v);
      light.push_back(v);
      if (s_.max_depth >= 0 && depth == s_.max_depth - 2) break;
      std::optional<Scattered> sc;
      if (const SubsurfaceMaterial* m = AsSubsurface(light.back().hit.bsdf)) {
        Under under = EnterSurface(light, *m, &beta, &sc);
        if (under == Under::kEnd) break;
        if (under == Under::kExited && (++depth, s_.max_depth >= 0 && depth == s_.max_depth - 2)) break;
      }
      PathVertex& cur = light.back();
      PathVertex& prev = light[light.size() - 2];
      if (!sc) sc = ScatterAt(cur, Transport::kImportance);
      if (!sc) break;
      cur.delta = sc->delta;
      prev.pdf_rev = sc->delta ? 1 : PdfBack(cur, prev, *sc);
      pdf_dir_ = sc->pdf;
      beta *= sc->weight;
      if (beta.IsBlack() || !beta.IsFinite()) break;
      if (depth >= s_.rr_depth) {
        // By the throughput since the light, as the eye subpath's.
        float q = std::min(beta.Max() / start.Max(), 0.95f);
        if (sampler_.Next1D() >= q) break;
        beta *= 1 / q;
      }
      ray = RayFrom(cur, sc->wi, &medium);
    }
  }

  // s = 0: eye[t − 1] is on an emitter, or escaped to the lights at infinity.
  Color EmitterReached(int t) {
    const PathVertex& z = p_.eye[t - 1];
    Color L(0.f);
    if (z.kind == PathVertex::Kind::kEscaped) {
      for (const Light* light : scene_.infinite_lights()) {
        Color Le = light->Background(z.w);
        if (Le.IsBlack()) continue;
        L += z.beta * Le * float(StrategyWeight(scene_, p_.eye, t, nullptr, 0, light, &p_.mis));
      }
    } else if (z.kind == PathVertex::Kind::kSurface && z.light) {
      Color Le = z.light->Emitted(z.hit, z.wo);
      if (!Le.IsBlack())
        L = z.beta * Le * float(StrategyWeight(scene_, p_.eye, t, nullptr, 0, z.light, &p_.mis));
    }
    return L;
  }

  // f at a scattering vertex toward `w` (world), with the cosine at
  // surfaces; false where the direction is not usable there. Textures are
  // filtered over the vertex's footprint for light samples and read at
  // their finest for joins, as before media.
  bool ScatterToward(const PathVertex& v, const Vec3& w, Transport mode, bool footprint, Color* f) const {
    if (v.kind == PathVertex::Kind::kMedium) {
      *f = Color(scene_.medium(v.medium)->phase().Eval(v.wo, w, v.phase_ctx));
      return true;
    }
    const Frame& frame = v.hit.frame;
    Vec3 wl = frame.ToLocal(w);
    if (!SameSide(v.hit, w, wl)) return false;
    *f = v.hit.bsdf->Eval(frame.ToLocal(v.wo), wl, {v.hit.uv, mode, footprint ? v.hit.uv_width : 0.f});
    return true;
  }

  // The shadow ray from v toward w and the medium it starts in.
  Ray ShadowFrom(const PathVertex& v, const Vec3& w, int* medium) const {
    if (v.kind == PathVertex::Kind::kMedium) {
      *medium = v.medium;
      return Ray{v.p(), w};
    }
    *medium = MediumAfter(scene_, v.hit, w, v.medium);
    return MediumRay(v.hit, w);
  }

  // s = 1: a light sampled from eye[t − 1] (next-event estimation).
  Color LightSampled(int t) {
    const PathVertex& z = p_.eye[t - 1];
    float u_light = sampler_.Next1D();
    Vec2 u_point = sampler_.Next2D();
    float pmf;
    const Light* light = scene_.SampleLight(u_light, &pmf);
    if (!light || !(pmf > 0)) return {};
    LightSample ls = light->SampleLi(z.p(), u_point);
    if (!(ls.pdf > 0) || ls.radiance.IsBlack()) return {};
    Color f;
    if (!ScatterToward(z, ls.wi, Transport::kRadiance, true, &f) || f.IsBlack()) return {};
    Color tr(1);
    if (scene_.has_media()) {
      int medium;
      Ray shadow = ShadowFrom(z, ls.wi, &medium);
      tr = TransmittanceAlong(scene_, shadow, ls.p, medium, light->AtInfinity(), sampler_, counters_);
      if (tr.IsBlack()) return {};
    } else {
      ++counters_->shadow_rays;
      if (scene_.Occluded(z.hit.SpawnRayTo(ls.p))) return {};
    }
    PathVertex y0;
    y0.kind = PathVertex::Kind::kLight;
    y0.light = light;
    y0.hit.p = ls.p;
    y0.hit.ng = ls.n;
    y0.w = ls.wi;
    y0.pdf_fwd = LightOriginPdf(scene_, light, y0);
    float w = float(StrategyWeight(scene_, p_.eye, t, &y0, 1, nullptr, &p_.mis));
    return z.beta * f * tr * ls.radiance * (w / (pmf * ls.pdf));
  }

  // s ≥ 2: the segment from eye[t − 1] to light[s − 1].
  Color SubpathsJoined(int t, int s) {
    const PathVertex& z = p_.eye[t - 1];
    const PathVertex& y = p_.light[s - 1];
    if (!y.Scatters()) return {};
    Vec3 d = y.p() - z.p();
    float d2 = LengthSquared(d);
    if (!(d2 > 0)) return {};
    Vec3 dir = d / std::sqrt(d2);
    Color f_z, f_y;
    if (!ScatterToward(z, dir, Transport::kRadiance, false, &f_z) ||
        !ScatterToward(y, -dir, Transport::kImportance, false, &f_y))
      return {};
    Color f = z.beta * f_z * f_y * y.beta;
    if (f.IsBlack()) return {};
    // The weight first, then 1/d² in double: as d → 0 the weight falls as
    // d² (the neighbouring strategies' densities grow as 1/d²), so their
    // product stays finite where 1/d² alone would overflow a float.
    double w = StrategyWeight(scene_, p_.eye, t, p_.light.data(), s, nullptr, &p_.mis);
    if (!(w > 0)) return {};
    bool y_surface = y.kind == PathVertex::Kind::kSurface;
    Vec3 target = y_surface ? OffsetRayOrigin(y.p(), y.hit.p_error, y.hit.ng, -dir) : y.p();
    Color tr(1);
    if (scene_.has_media()) {
      int medium;
      Ray shadow = ShadowFrom(z, dir, &medium);
      tr = TransmittanceAlong(scene_, shadow, target, medium, false, sampler_, counters_);
      if (tr.IsBlack()) return {};
    } else {
      ++counters_->shadow_rays;
      if (scene_.Occluded(z.hit.SpawnRayTo(target))) return {};
    }
    // Adjoint BSDF with shading normals at a surface y (Veach 1997, eq. 5.19).
    double correction = 1;
    if (y_surface) {
      Vec3 wy = y.hit.frame.ToLocal(-dir), wo_y = y.hit.frame.ToLocal(y.wo);
      correction = std::abs(double(wo_y.z) * Dot(-dir, y.hit.ng)) / std::abs(double(Dot(y.wo, y.hit.ng)) * wy.z);
    }
    return f * tr * float(w * correction / d2);
  }

  const Scene& scene_;
  const BdptSettings& s_;
  Sampler& sampler_;
  Subpaths& p_;
  RenderCounters* counters_;
  float pdf_dir_ = 0;  // the light subpath's last BSDF sample's density
};

}  // namespace

Color BidirPathTracer::RenderPixel(int x, int y, RenderCounters* counters) const {
  const Camera& cam = scene_.camera();
  uint64_t pixel = uint64_t(y) * cam.width() + x;
  Subpaths paths;
  double sum[3] = {0, 0, 0};
  for (int i = 0; i < s_.spp; ++i) {
    Sampler sampler(s_.seed, kCameraDomain, pixel, uint64_t(i));
    Ray ray = CameraRay(scene_, x, y, sampler);
    Color L = SampleTracer(scene_, s_, sampler, paths, counters).Li(ray);
    ++counters->camera_samples;
    // Never masked: a non-finite sample is a bug to fix at its source.
    if (!L.IsFinite()) ++counters->nonfinite_samples;
    for (int c = 0; c < 3; ++c) sum[c] += L[c];
  }
  float inv = 1.f / float(s_.spp);
  return Color(float(sum[0]) * inv, float(sum[1]) * inv, float(sum[2]) * inv);
}

}  // namespace bdlc
