// Where the scene loader finds the files a scene names.
//
// Paths are as the scene resolves them: the XML's directory (or a <path>
// entry) joined with a relative name, or an absolute name. The locator
// answers with the path to read that file's bytes from, or "" when there
// is no such file. The default reads the disk; a scene bundle replays the
// files it recorded from a local cache, so a worker needs no shared
// filesystem (renderer/frame/scene_bundle.h).
#pragma once

#include <functional>
#include <string>

namespace bdlc {

using FileLocator = std::function<std::string(const std::string& path)>;

// The disk: `path` itself when a file exists there.
std::string LocateOnDisk(const std::string& path);

}  // namespace bdlc
