#include "renderer/scene/scene.h"

#include <cmath>

#include <spdlog/spdlog.h>

#include "renderer/core/math.h"
#include "renderer/lights/area_light.h"
#include "renderer/subsurface/subsurface_material.h"

namespace bdlc {

Scene::Scene(CameraParams camera, PixelFilter filter)
    : camera_(camera), filter_(std::move(filter)) {}

uint32_t Scene::AddShape(Shape shape) {
  null_boundaries_ |= !shape.bsdf;
  subsurface_ |= AsSubsurface(shape.bsdf.get()) != nullptr;
  shapes_.push_back(std::move(shape));
  return uint32_t(shapes_.size() - 1);
}

void Scene::AddAreaLight(uint32_t shape_index, Color radiance) {
  shapes_[shape_index].light = int(lights_.size());
  // Shapes are not moved after Finalize, but AddShape may reallocate the
  // vector before it: area lights resolve their shape pointer in Finalize.
  lights_.push_back(nullptr);
  pending_area_.push_back({shape_index, radiance});
}

void Scene::AddLight(std::unique_ptr<Light> light) { lights_.push_back(std::move(light)); }

int Scene::AddMedium(std::shared_ptr<const Medium> medium) {
  media_.push_back(std::move(medium));
  return int(media_.size() - 1);
}

void Scene::Finalize() {
  for (const PendingArea& a : pending_area_) {
    lights_[shapes_[a.shape].light] = std::make_unique<AreaLight>(&shapes_[a.shape], a.radiance);
    // An area light emits into its shape's exterior (Mitsuba 0.6).
    if (shapes_[a.shape].exterior >= 0)
      light_media_[lights_[shapes_[a.shape].light].get()] = shapes_[a.shape].exterior;
  }
  pending_area_.clear();
  for (const auto& m : media_) media_attenuate_weights_ |= m->AttenuatesWeights();
  for (const Shape& s : shapes_) medium_boundaries_ |= !s.bsdf || s.IsMediumTransition();

  for (const Shape& s : shapes_) bounds_.Extend(s.ComputeBounds());
  if (bounds_.Empty()) bounds_.Extend(Vec3(0));
  Vec3 center = bounds_.Center();
  float radius = std::max(Length(bounds_.Diagonal()) * 0.5f, 1e-6f);
  for (auto& l : lights_) {
    l->Prepare(center, radius);
    if (l->IsInfinite()) infinite_lights_.push_back(l.get());
  }
  std::vector<float> power(lights_.size());
  for (size_t i = 0; i < lights_.size(); ++i) power[i] = lights_[i]->Power().Luminance();
  light_distribution_ = Distribution1D(power);
  light_pmf_.resize(lights_.size());
  for (size_t i = 0; i < lights_.size(); ++i) {
    light_pmf_[i] = light_distribution_.Pmf(i);
    pmf_by_light_[lights_[i].get()] = light_pmf_[i];
  }
  accel_ = std::make_unique<Accel>(shapes_);
  spdlog::debug("scene: {} shapes, {} lights, bounds {} .. {}", shapes_.size(), lights_.size(),
                bounds_.lo, bounds_.hi);
}

const Light* Scene::SampleLight(float u, float* pmf) const {
  if (lights_.empty()) return nullptr;
  size_t i = light_distribution_.Sample(u);
  *pmf = light_pmf_[i];
  return lights_[i].get();
}

float Scene::LightPmf(const Light* light) const {
  auto it = pmf_by_light_.find(light);
  return it == pmf_by_light_.end() ? 0.f : it->second;
}

// pbrt-v4's approximation of a camera ray's footprint, used at every hit
// whichever path reached it: the width a pixel covers at p's distance from
// the camera, stretched by the obliquity of the surface to the camera (at
// most 20×), times uv units per unit length. A function of the point alone,
// so light and eye subpaths, and every method, see one texture value at a
// point.
float Scene::TextureFootprint(const Vec3& p, const Vec3& ng, float uv_per_length) const {
  Vec3 to_p = p - camera_.position();
  float d = Length(to_p);
  if (!(d > 0) || !std::isfinite(d)) return 0;
  float cos = std::max(std::abs(Dot(ng, to_p)) / d, 0.05f);
  float w = camera_.PixelWidthAt(d) / cos * uv_per_length;
  return std::isfinite(w) ? w : 0;
}

namespace {

// The shading frame a bump or normal map gives a hit, by a clamped-frame
// rule: the perturbed normal is turned back toward the geometric normal
// until it lies within kMaxBumpTilt of it. The frame stays a function of
// the point alone (every method and both path directions evaluate one BSDF
// there) and never flips or degenerates. Directions it and the geometric
// normal put on different sides carry no light (the integrators' rule for
// every shading normal), so nothing leaks through the surface; the clamp
// bounds that wedge, and so what bumps can darken at grazing angles.
constexpr float kCosMaxBumpTilt = 0.5f, kSinMaxBumpTilt = 0.8660254f;  // 60°

Frame PerturbedFrame(const Shape& shape, const SurfaceHit& h, const Frame& frame, const Vec3& dpdu,
                     const Vec3& dpdv) {
  Vec3 nb = shape.shading_normal(ShadingPoint{h.uv, h.uv_width, frame, dpdu, dpdv});
  float l2 = LengthSquared(nb);
  if (!(l2 > 0) || !std::isfinite(l2)) return frame;
  nb = nb / std::sqrt(l2);
  float c = Dot(nb, h.ng);
  if (c < kCosMaxBumpTilt) {
    Vec3 t = nb - h.ng * c;
    float tl = Length(t);
    nb = tl > 0 ? Normalize(h.ng * kCosMaxBumpTilt + t * (kSinMaxBumpTilt / tl)) : h.ng;
  }
  return Frame::FromNormalTangent(nb, frame.s);
}

}  // namespace

std::optional<SurfaceHit> Scene::Intersect(const Ray& ray) const {
  std::optional<RawHit> raw = accel_->Intersect(ray);
  if (!raw) return std::nullopt;
  const Shape& shape = shapes_[raw->shape];
  SurfaceHit h;
  h.t = raw->t;
  h.shape = raw->shape;
  h.prim = raw->prim;
  h.bsdf = shape.bsdf.get();
  h.light = shape.light >= 0 ? lights_[shape.light].get() : nullptr;
  if (const Sphere* s = shape.sphere()) {
    // Reproject onto the surface: far more accurate than o + t d.
    Vec3 p = ray.o + ray.d * raw->t;
    Vec3 n = Normalize(p - s->center);
    h.p = s->center + n * s->radius;
    h.p_error = SpherePointError(s->center, n * s->radius);
    if (s->flip_normals) n = -n;
    h.ng = n;
    h.frame = Frame::FromNormal(n);
    float phi = std::atan2(n.y, n.x);
    h.uv = Vec2(phi * kInv2Pi + (phi < 0 ? 1.f : 0.f), SafeAcos(n.z) * kInvPi);
    // The uv square covers the sphere's area 4πr² (on average).
    if (texture_footprints_) h.uv_width = TextureFootprint(h.p, h.ng, 1 / (2 * std::sqrt(kPi) * s->radius));
    if (shape.shading_normal) {
      // p = c + r (sin θ cos φ, sin θ sin φ, cos θ), u = φ / 2π, v = θ / π.
      Vec3 o = (h.p - s->center) / s->radius;
      float sin_theta = std::sqrt(std::max(o.x * o.x + o.y * o.y, 1e-12f));
      Vec3 dpdu = Vec3(-o.y, o.x, 0) * (2 * kPi * s->radius);
      Vec3 dpdv = Vec3(o.z * o.x / sin_theta, o.z * o.y / sin_theta, -sin_theta) * (kPi * s->radius);
      h.unperturbed = Frame::FromNormalTangent(h.frame.n, dpdu);
      h.frame = PerturbedFrame(shape, h, h.unperturbed, dpdu, dpdv);
      h.perturbed = true;
    }
    return h;
  }
  const TriangleMesh& m = *shape.mesh();
  uint32_t i0 = m.indices[3 * raw->prim], i1 = m.indices[3 * raw->prim + 1],
           i2 = m.indices[3 * raw->prim + 2];
  const Vec3 &p0 = m.positions[i0], &p1 = m.positions[i1], &p2 = m.positions[i2];
  float b1 = raw->u, b2 = raw->v, b0 = 1 - b1 - b2;
  // Barycentric reconstruction: more accurate than o + t d far from the origin.
  h.p = p0 * b0 + p1 * b1 + p2 * b2;
  h.p_error = TrianglePointError(p0, p1, p2, b0, b1, b2);
  Vec3 ng = Cross(p1 - p0, p2 - p0);
  float len = Length(ng);
  h.ng = len > 0 ? ng / len : Vec3(0, 0, 1);
  Vec3 ns = h.ng;
  if (!m.normals.empty()) {
    Vec3 interp = m.normals[i0] * b0 + m.normals[i1] * b1 + m.normals[i2] * b2;
    float l2 = LengthSquared(interp);
    if (l2 > 0 && std::isfinite(l2)) {
      ns = interp / std::sqrt(l2);
      // Keep the shading normal on the geometric normal's side.
      if (Dot(ns, h.ng) < 0) ns = -ns;
    }
  }
  if (!m.uvs.empty()) {
    h.uv = m.uvs[i0] * b0 + m.uvs[i1] * b1 + m.uvs[i2] * b2;
  } else {
    h.uv = Vec2(b1, b2);
  }
  // Tangent from the uv parameterisation when there is one (anisotropy).
  Vec3 dpdu = p1 - p0;
  Vec2 duv1(1, 0), duv2(0, 1);  // barycentrics when there are no uvs
  float det = 1;
  float uv_area2 = 1;  // twice the triangle's area in uv (barycentrics: 1)
  if (!m.uvs.empty()) {
    duv1 = m.uvs[i1] - m.uvs[i0];
    duv2 = m.uvs[i2] - m.uvs[i0];
    det = duv1.x * duv2.y - duv1.y * duv2.x;
    if (std::abs(det) > 1e-20f) dpdu = ((p1 - p0) * duv2.y - (p2 - p0) * duv1.y) / det;
    uv_area2 = std::abs(det);
  }
  if (texture_footprints_ && len > 0) h.uv_width = TextureFootprint(h.p, h.ng, std::sqrt(uv_area2 / len));
  h.frame = Frame::FromNormalTangent(ns, dpdu);
  if (shape.shading_normal) {
    Vec3 dpdv = std::abs(det) > 1e-20f ? ((p2 - p0) * duv1.x - (p1 - p0) * duv2.x) / det : p2 - p0;
    h.unperturbed = h.frame;
    h.frame = PerturbedFrame(shape, h, h.unperturbed, dpdu, dpdv);
    h.perturbed = true;
  }
  return h;
}

}  // namespace bdlc
