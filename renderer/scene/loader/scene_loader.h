// Loads a Mitsuba XML scene (or the built-in default scene) into a Scene.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "renderer/scene/loader/file_locator.h"
#include "renderer/scene/scene.h"

namespace bdlc {

struct SceneLoadOptions {
  std::map<std::string, std::string> defines;  // -D name=value
  // Warn about and skip unsupported plugins and parameters instead of failing.
  bool lenient = false;
  // False: any reference to a file (include, mesh, image) is an error. For
  // fuzzing and other untrusted input.
  bool allow_files = true;
  // Where every file the scene names (the XML itself, includes, meshes,
  // images) is read from; see file_locator.h.
  FileLocator locate = LocateOnDisk;
};

// Throws InputError (file:line and the element) on malformed or unsupported
// input. The returned scene is not finalised: callers may still change the
// resolution, then call Finalize().
std::unique_ptr<Scene> LoadScene(const std::string& path, const SceneLoadOptions& options = {});
std::unique_ptr<Scene> LoadSceneFromString(const std::string& xml, const std::string& name,
                                           const std::string& directory,
                                           const SceneLoadOptions& options = {});

// The built-in default scene: the classic Cornell box with a sharply glossy
// Ward ball (ρd, ρs, α) = (0.03, 0.22, 0.015) on the short block and the
// original area light; 512×512.
std::unique_ptr<Scene> MakeBuiltinScene();

}  // namespace bdlc
