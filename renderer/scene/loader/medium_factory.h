// Builds participating media from Mitsuba 0.6 and 3 scene objects
// (MEDIA.md §1): `homogeneous` and `heterogeneous` media, their `phase`
// (isotropic, hg) and `volume` (gridvolume, constvolume) children, and
// adds each to the scene once, however many shapes, sensors or emitters
// refer to it. Everything of the family bdlc does not render is an error
// naming the object's file and line, never ignored.
#pragma once

#include <map>
#include <memory>

#include "renderer/media/grid_volume.h"
#include "renderer/media/volume.h"
#include "renderer/scene/loader/build_context.h"
#include "renderer/scene/loader/scene_object.h"
#include "renderer/scene/scene.h"

namespace bdlc {

// Mitsuba 0.6's scattering coefficients of a medium or a `dipole`: a
// `material` preset (Skin1 unless coefficients are given; ×100, as its
// code has it), or sigmaS/sigmaA, or sigmaT/albedo; σ_s reduced by (1 − g)
// (the preset's g, or `g`); both times `scale`. `preset_eta`: the preset's
// index of refraction (the default material's when coefficients are given).
struct Mitsuba06Coefficients {
  Color sigma_s_reduced, sigma_a;
  float preset_eta = 1;
};
Mitsuba06Coefficients ReadMitsuba06Coefficients(const SceneObject& o, float scale);

class MediumFactory {
 public:
  MediumFactory(BuildContext& ctx, Scene& scene) : ctx_(ctx), scene_(scene) {}

  // The scene's index of the medium `obj` describes (a <medium>).
  int Get(const std::shared_ptr<SceneObject>& obj);
  // The medium an object names with `name` (a shape's "interior" or
  // "exterior"), or that it holds as an unnamed child (a sensor's or an
  // emitter's); −1 for none.
  int Named(const SceneObject& owner, const std::string& name);
  int Child(const SceneObject& owner);

 private:
  std::unique_ptr<Medium> Build(const SceneObject& o);
  std::unique_ptr<Medium> BuildHomogeneous(const SceneObject& o);
  std::unique_ptr<Medium> BuildHeterogeneous(const SceneObject& o);
  // `sggx`, when given, receives an SGGX phase's grid of matrices S.
  std::unique_ptr<PhaseFunction> BuildPhase(const SceneObject& medium,
                                            std::shared_ptr<const GridVolume>* sggx = nullptr);
  std::shared_ptr<const Volume> BuildVolume(const SceneObject& medium, const std::string& name,
                                            bool required);
  std::shared_ptr<const GridVolume> BuildGrid(const SceneObject& v);

  BuildContext& ctx_;
  Scene& scene_;
  std::map<const SceneObject*, int> built_;
};

}  // namespace bdlc
