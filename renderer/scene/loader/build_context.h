// State shared by the factories that turn SceneObjects into scene parts.
#pragma once

#include <functional>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "renderer/geometry/shape.h"
#include "renderer/materials/bsdf.h"
#include "renderer/scene/loader/file_locator.h"
#include "renderer/scene/loader/scene_object.h"
#include "renderer/textures/mip_map.h"
#include "renderer/textures/texture.h"

namespace bdlc {

class BuildContext {
 public:
  BuildContext(bool lenient, int version_major, std::string directory,
               std::vector<std::string> search_paths, bool allow_files = true,
               FileLocator locate = LocateOnDisk)
      : lenient_(lenient),
        allow_files_(allow_files),
        version_major_(version_major),
        directory_(std::move(directory)),
        search_paths_(std::move(search_paths)),
        locate_(std::move(locate)) {}

  bool lenient() const { return lenient_; }
  // Whether a texture built so far filters over a footprint (trilinear).
  bool texture_footprints() const { return texture_footprints_; }
  int version_major() const { return version_major_; }

  // Resolves a file name against the scene directory and <path> entries;
  // returns the path to read it from (see file_locator.h).
  // Errors name `field`'s line when given, else the object's.
  std::string ResolvePath(const SceneObject& obj, const std::string& name,
                          const Property* field = nullptr) const;

  // An error, or with --lenient a warning that says what is skipped.
  void Unsupported(const SceneObject& obj, const std::string& what) const;
  // Reports parameters and children that `obj`'s factory did not use.
  void CheckUnused(const SceneObject& obj) const;
  // Under --lenient: one warning per kind of skipped element, with its count
  // and where it first appeared. Returns them in one line ("" if none).
  std::string ReportSkipped() const;

  // A colour parameter that may also be a texture (nested or referenced).
  TextureRef GetTexture(const SceneObject& obj, const std::string& name, Color def);
  // A BSDF object, built once per object (shared references share it).
  std::shared_ptr<const Bsdf> GetBsdf(const std::shared_ptr<SceneObject>& obj);
  // What a shape's <bsdf> gives it: the BSDF and, from wrappers around it,
  // an opacity (`mask`, see Shape::opacity) and a perturbed shading normal
  // (`bumpmap`, `normalmap`, see Shape::shading_normal). They are
  // properties of surfaces, not BSDFs: one inside another BSDF is an error.
  struct Surface {
    std::shared_ptr<const Bsdf> bsdf;
    TextureRef opacity;
    std::function<Vec3(const ShadingPoint&)> shading_normal;
  };
  Surface GetSurface(const std::shared_ptr<SceneObject>& obj);
  // Mitsuba 0.6's <subsurface type="dipole"> on a shape, as a subsurface
  // material (dipole_fit.h); `boundary`: the shape's own <bsdf>, if any,
  // which the material's smooth boundary replaces.
  std::shared_ptr<const Bsdf> GetDipole(const SceneObject& obj, const SceneObject* boundary);

 private:
  TextureRef GetTextureObject(const std::shared_ptr<SceneObject>& obj);
  TextureRef BuildTexture(const SceneObject& obj);
  TextureRef BuildBitmap(const SceneObject& obj);
  std::shared_ptr<const Bsdf> BuildBsdf(const SceneObject& obj);

  struct Skipped {
    int count;
    SourceLocation first;
  };
  void Skip(const std::string& what, const SourceLocation& where) const;

  bool lenient_;
  mutable std::map<std::string, Skipped> skipped_;  // what --lenient skipped, by kind
  bool allow_files_;
  bool texture_footprints_ = false;
  int version_major_;
  std::string directory_;
  std::vector<std::string> search_paths_;
  FileLocator locate_;
  std::map<const SceneObject*, std::shared_ptr<const Bsdf>> bsdfs_;
  std::map<const SceneObject*, TextureRef> textures_;
  // Decoded files by (path, decoding, wrap): textures of one file share them.
  std::map<std::string, std::shared_ptr<const MipMap>> mip_maps_;
};

}  // namespace bdlc
