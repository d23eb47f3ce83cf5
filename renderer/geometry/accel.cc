#include "renderer/geometry/accel.h"

#include <cmath>
#include <cstring>
#include <limits>

#include <embree3/rtcore.h>
#include <spdlog/spdlog.h>

#include "renderer/core/error.h"
#include "renderer/core/rng.h"

namespace bdlc {
namespace {

void EmbreeError(void*, RTCError code, const char* message) {
  spdlog::error("Embree error {}: {}", int(code), message ? message : "");
}

// Both roots of |o + t d - c|² = r², in double precision so that large
// spheres seen from far away (or from inside) stay accurate.
bool SphereRoots(const Sphere& s, const float o[3], const float d[3], double* t0, double* t1) {
  double oc[3] = {double(o[0]) - s.center.x, double(o[1]) - s.center.y, double(o[2]) - s.center.z};
  double a = double(d[0]) * d[0] + double(d[1]) * d[1] + double(d[2]) * d[2];
  double b = 2 * (oc[0] * d[0] + oc[1] * d[1] + oc[2] * d[2]);
  double c = oc[0] * oc[0] + oc[1] * oc[1] + oc[2] * oc[2] - double(s.radius) * s.radius;
  double disc = b * b - 4 * a * c;
  if (disc < 0 || a == 0) return false;
  double q = b < 0 ? -0.5 * (b - std::sqrt(disc)) : -0.5 * (b + std::sqrt(disc));
  *t0 = q / a;
  *t1 = q != 0 ? c / q : *t0;
  if (*t0 > *t1) std::swap(*t0, *t1);
  return true;
}

struct SphereUserData {
  const Sphere* sphere;
  unsigned geom_id;
};

void SphereBounds(const RTCBoundsFunctionArguments* args) {
  const auto* data = static_cast<const SphereUserData*>(args->geometryUserPtr);
  const Sphere& s = *data->sphere;
  RTCBounds* b = args->bounds_o;
  b->lower_x = s.center.x - s.radius;
  b->lower_y = s.center.y - s.radius;
  b->lower_z = s.center.z - s.radius;
  b->upper_x = s.center.x + s.radius;
  b->upper_y = s.center.y + s.radius;
  b->upper_z = s.center.z + s.radius;
}

void SphereIntersect(const RTCIntersectFunctionNArguments* args) {
  if (!args->valid[0]) return;
  const auto* data = static_cast<const SphereUserData*>(args->geometryUserPtr);
  RTCRayHit* rh = reinterpret_cast<RTCRayHit*>(args->rayhit);
  RTCRay& r = rh->ray;
  float o[3] = {r.org_x, r.org_y, r.org_z}, d[3] = {r.dir_x, r.dir_y, r.dir_z};
  double t0, t1;
  if (!SphereRoots(*data->sphere, o, d, &t0, &t1)) return;
  double t = t0 > r.tnear ? t0 : t1;
  if (!(t > r.tnear && t < r.tfar)) return;
  r.tfar = float(t);
  rh->hit.u = rh->hit.v = 0;
  rh->hit.geomID = data->geom_id;
  rh->hit.primID = args->primID;
  rh->hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  const Sphere& s = *data->sphere;
  rh->hit.Ng_x = float(o[0] + t * d[0] - s.center.x);
  rh->hit.Ng_y = float(o[1] + t * d[1] - s.center.y);
  rh->hit.Ng_z = float(o[2] + t * d[2] - s.center.z);
}

void SphereOccluded(const RTCOccludedFunctionNArguments* args) {
  if (!args->valid[0]) return;
  const auto* data = static_cast<const SphereUserData*>(args->geometryUserPtr);
  RTCRay* r = reinterpret_cast<RTCRay*>(args->ray);
  float o[3] = {r->org_x, r->org_y, r->org_z}, d[3] = {r->dir_x, r->dir_y, r->dir_z};
  double t0, t1;
  if (!SphereRoots(*data->sphere, o, d, &t0, &t1)) return;
  if ((t0 > r->tnear && t0 < r->tfar) || (t1 > r->tnear && t1 < r->tfar))
    r->tfar = -std::numeric_limits<float>::infinity();
}

// Embree's filter for masked triangles: drops the hits the mask lets through.
void MaskFilter(const RTCFilterFunctionNArguments* args) {
  const auto* shape = static_cast<const Shape*>(args->geometryUserPtr);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    Vec3 o(RTCRayN_org_x(args->ray, args->N, i), RTCRayN_org_y(args->ray, args->N, i),
           RTCRayN_org_z(args->ray, args->N, i));
    Vec3 d(RTCRayN_dir_x(args->ray, args->N, i), RTCRayN_dir_y(args->ray, args->N, i),
           RTCRayN_dir_z(args->ray, args->N, i));
    if (!Accel::MaskStops(*shape, o, d, RTCHitN_primID(args->hit, args->N, i), RTCHitN_u(args->hit, args->N, i),
                          RTCHitN_v(args->hit, args->N, i)))
      args->valid[i] = 0;
  }
}

uint64_t Bits(const Vec3& v) {
  uint32_t x, y, z;
  std::memcpy(&x, &v.x, 4), std::memcpy(&y, &v.y, 4), std::memcpy(&z, &v.z, 4);
  return HashCombine(HashCombine(x, y), z);
}

}  // namespace

bool Accel::MaskStops(const Shape& shape, const Vec3& o, const Vec3& d, uint32_t prim, float u, float v) {
  const TriangleMesh& m = *shape.mesh();
  Vec2 uv(u, v);
  if (!m.uvs.empty()) {
    const uint32_t* t = &m.indices[3 * size_t(prim)];
    uv = m.uvs[t[0]] * (1 - u - v) + m.uvs[t[1]] * u + m.uvs[t[2]] * v;
  }
  float opacity = shape.opacity(uv);
  // 24 bits of a hash of the ray and the triangle: uniform in [0, 1).
  uint64_t h = HashCombine(HashCombine(Bits(o), Bits(d)), prim);
  return float(h >> 40) * 0x1p-24f < opacity;
}

struct Accel::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<uint32_t> geom_to_shape;
  std::vector<std::unique_ptr<SphereUserData>> sphere_data;
};

Accel::Accel(const std::vector<Shape>& shapes) : impl_(std::make_unique<Impl>()) {
  impl_->device = rtcNewDevice("verbose=0");
  if (!impl_->device) throw std::runtime_error("Embree: cannot create device");
  rtcSetDeviceErrorFunction(impl_->device, EmbreeError, nullptr);
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);

  for (uint32_t i = 0; i < shapes.size(); ++i) {
    const Shape& shape = shapes[i];
    RTCGeometry geom;
    if (const TriangleMesh* m = shape.mesh()) {
      if (m->TriangleCount() == 0) continue;
      geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
      // Embree-owned buffers come with the tail padding its SIMD loads need.
      auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(
          geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, sizeof(float) * 3,
          m->positions.size()));
      for (size_t v = 0; v < m->positions.size(); ++v) {
        vb[3 * v] = m->positions[v].x;
        vb[3 * v + 1] = m->positions[v].y;
        vb[3 * v + 2] = m->positions[v].z;
      }
      auto* ib = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(
          geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, sizeof(uint32_t) * 3,
          m->TriangleCount()));
      std::copy(m->indices.begin(), m->indices.end(), ib);
      if (shape.opacity) {
        rtcSetGeometryUserData(geom, const_cast<Shape*>(&shape));
        rtcSetGeometryIntersectFilterFunction(geom, MaskFilter);
        rtcSetGeometryOccludedFilterFunction(geom, MaskFilter);
      }
    } else {
      geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_USER);
      rtcSetGeometryUserPrimitiveCount(geom, 1);
      auto data = std::make_unique<SphereUserData>(SphereUserData{shape.sphere(), 0});
      rtcSetGeometryUserData(geom, data.get());
      rtcSetGeometryBoundsFunction(geom, SphereBounds, nullptr);
      rtcSetGeometryIntersectFunction(geom, SphereIntersect);
      rtcSetGeometryOccludedFunction(geom, SphereOccluded);
      impl_->sphere_data.push_back(std::move(data));
    }
    rtcCommitGeometry(geom);
    unsigned id = rtcAttachGeometry(impl_->scene, geom);
    rtcReleaseGeometry(geom);
    if (shape.sphere()) impl_->sphere_data.back()->geom_id = id;
    if (impl_->geom_to_shape.size() <= id) impl_->geom_to_shape.resize(id + 1);
    impl_->geom_to_shape[id] = i;
  }
  rtcCommitScene(impl_->scene);
}

Accel::~Accel() {
  if (impl_->scene) rtcReleaseScene(impl_->scene);
  if (impl_->device) rtcReleaseDevice(impl_->device);
}

std::optional<RawHit> Accel::Intersect(const Ray& ray) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh;
  rh.ray.org_x = ray.o.x;
  rh.ray.org_y = ray.o.y;
  rh.ray.org_z = ray.o.z;
  rh.ray.dir_x = ray.d.x;
  rh.ray.dir_y = ray.d.y;
  rh.ray.dir_z = ray.d.z;
  rh.ray.tnear = ray.tmin;
  rh.ray.tfar = ray.tmax;
  rh.ray.time = 0;
  rh.ray.mask = ~0u;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &ctx, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  return RawHit{rh.ray.tfar, rh.hit.u, rh.hit.v, impl_->geom_to_shape[rh.hit.geomID],
                rh.hit.primID};
}

bool Accel::Occluded(const Ray& ray) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRay r;
  r.org_x = ray.o.x;
  r.org_y = ray.o.y;
  r.org_z = ray.o.z;
  r.dir_x = ray.d.x;
  r.dir_y = ray.d.y;
  r.dir_z = ray.d.z;
  r.tnear = ray.tmin;
  r.tfar = ray.tmax;
  r.time = 0;
  r.mask = ~0u;
  r.id = 0;
  r.flags = 0;
  rtcOccluded1(impl_->scene, &ctx, &r);
  return r.tfar < 0;
}

}  // namespace bdlc
