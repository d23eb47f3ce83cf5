// A loaded scene, ready to render: camera, film, shapes, materials, lights
// and the acceleration structure. Immutable after Finalize(); shared by all
// render threads.
#pragma once

#include <memory>
#include <optional>
#include <unordered_map>
#include <string>
#include <vector>

#include "renderer/camera/camera.h"
#include "renderer/camera/pixel_filter.h"
#include "renderer/geometry/accel.h"
#include "renderer/lights/light.h"
#include "renderer/materials/bsdf.h"
#include "renderer/media/medium.h"
#include "renderer/sampling/distribution.h"
#include "renderer/geometry/shape.h"

namespace bdlc {

// What the scene file says about how it wants to be rendered; render
// settings given by the user override these.
struct SceneHints {
  int max_depth = -1;  // Mitsuba semantics: 1 = emitters only, -1 = unbounded
  int rr_depth = 5;
  int spp = 0;         // 0: not given
  std::optional<uint64_t> seed;
};

class Scene {
 public:
  Scene(CameraParams camera, PixelFilter filter);
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  // Building (before Finalize).
  void SetCamera(const CameraParams& params) { camera_ = Camera(params); }
  // Hits then carry the footprint textures filter over (SurfaceHit::uv_width);
  // without a filtered texture in the scene they need not pay for it.
  void EnableTextureFootprints() { texture_footprints_ = true; }
  uint32_t AddShape(Shape shape);
  // Attaches a diffuse area emitter to shape `index`.
  void AddAreaLight(uint32_t shape_index, Color radiance);
  void AddLight(std::unique_ptr<Light> light);
  // Participating media, referred to by index (Shape::interior/exterior,
  // the camera's and the lights' media).
  int AddMedium(std::shared_ptr<const Medium> medium);
  void SetCameraMedium(int medium) { camera_medium_ = medium; }
  // The medium a point, spot or directional light sits in (−1: vacuum).
  void SetLightMedium(const Light* light, int medium) { light_media_[light] = medium; }
  SceneHints& hints() { return hints_; }
  // Builds the acceleration structure and the light-selection distribution.
  void Finalize();

  // Rendering.
  const Camera& camera() const { return camera_; }
  const PixelFilter& filter() const { return filter_; }
  const SceneHints& hints() const { return hints_; }
  const std::vector<Shape>& shapes() const { return shapes_; }
  const std::vector<std::unique_ptr<Light>>& lights() const { return lights_; }
  const std::vector<const Light*>& infinite_lights() const { return infinite_lights_; }
  const Bounds3& bounds() const { return bounds_; }
  // Media, or index-matched boundaries (shapes without a BSDF): only
  // methods that track media render such a scene. One without pays for
  // none of it.
  bool has_media() const { return !media_.empty() || null_boundaries_; }
  const std::vector<std::shared_ptr<const Medium>>& media() const { return media_; }
  // Some medium's τ_w of the weights can be below 1 (Medium::AttenuatesWeights).
  bool media_attenuate_weights() const { return media_attenuate_weights_; }
  // Some shape is a medium transition or index-matched: a ray may change
  // medium on its way. Without, every segment stays in the medium it
  // starts in (fog filling a room).
  bool medium_boundaries() const { return medium_boundaries_; }
  // Some shape's material scatters under its surface (SubsurfaceMaterial):
  // only then do methods sample subsurface segments.
  bool has_subsurface() const { return subsurface_; }
  const Medium* medium(int index) const { return index >= 0 ? media_[index].get() : nullptr; }
  int camera_medium() const { return camera_medium_; }
  int LightMedium(const Light* light) const {
    auto it = light_media_.find(light);
    return it == light_media_.end() ? -1 : it->second;
  }

  std::optional<SurfaceHit> Intersect(const Ray& ray) const;
  bool Occluded(const Ray& ray) const { return accel_->Occluded(ray); }

  // Picks a light in proportion to its power; nullptr when there is none.
  const Light* SampleLight(float u, float* pmf) const;
  float LightPmf(const Light* light) const;

 private:
  float TextureFootprint(const Vec3& p, const Vec3& ng, float uv_per_length) const;
  Camera camera_;
  bool texture_footprints_ = false;
  PixelFilter filter_;
  SceneHints hints_;
  std::vector<Shape> shapes_;
  std::vector<std::unique_ptr<Light>> lights_;
  std::vector<const Light*> infinite_lights_;
  std::vector<float> light_pmf_;
  std::unordered_map<const Light*, float> pmf_by_light_;
  Distribution1D light_distribution_;
  Bounds3 bounds_;
  std::vector<std::shared_ptr<const Medium>> media_;
  int camera_medium_ = -1;
  bool null_boundaries_ = false;
  bool subsurface_ = false;
  bool media_attenuate_weights_ = false;
  bool medium_boundaries_ = false;
  std::unordered_map<const Light*, int> light_media_;
  std::unique_ptr<Accel> accel_;
  struct PendingArea {
    uint32_t shape;
    Color radiance;
  };
  std::vector<PendingArea> pending_area_;
};

}  // namespace bdlc
