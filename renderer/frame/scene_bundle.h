// A scene as the coordinator sends it: the XML and every file it names
// (includes, meshes, images), each with its SHA-256, so that a worker
// rebuilds the same scene from bytes alone — no shared filesystem — and
// caches files by content across frames.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "renderer/core/sha256.h"  // Sha256Hex, for users of bundles
#include "renderer/scene/loader/scene_loader.h"

namespace bdlc {

struct BundleFile {
  std::string path;    // as the scene's loader resolved it (the key)
  std::string sha256;  // hex, of `bytes`
  std::string bytes;
};

struct SceneBundle {
  std::string main;                             // the XML's path, as given to LoadScene
  std::map<std::string, std::string> defines;   // -D name=value
  std::vector<BundleFile> files;                // sorted by path; the XML included

  // SHA-256 (hex) of the main path, the defines and every (path, sha256):
  // the scene's identity, for caches and journals.
  std::string Digest() const;
  uint64_t bytes() const;  // of all files
};

// Loads `xml` once, recording every file the loader reads. Throws
// InputError as LoadScene does.
SceneBundle BundleScene(const std::string& xml, const SceneLoadOptions& options = {});

// Versioned and length-prefixed; Deserialize checks every file against its
// SHA-256 and throws InputError naming what is wrong.
std::string SerializeSceneBundle(const SceneBundle& bundle);
SceneBundle DeserializeSceneBundle(const std::string& data);

// Writes the bundle's files into `cache_dir` by content (objects/<sha256>/<name>;
// present files are kept) and loads the scene from there.
std::unique_ptr<Scene> LoadBundledScene(const SceneBundle& bundle, const std::string& cache_dir,
                                        bool lenient = false);

}  // namespace bdlc
