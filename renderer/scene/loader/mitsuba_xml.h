// Parser for the Mitsuba XML scene format, versions 0.5/0.6 (camelCase
// parameter names) and 2/3 (snake_case), into a SceneObject tree.
//
// Handles <include>, <default>, $name substitution, <ref>/id, <path>,
// transforms (translate, rotate, scale, matrix, lookat) and value types
// (boolean, integer, float, string, rgb, srgb, spectrum, vector, point).
// Parameter names of version-0.x files are upgraded to snake_case
// (toWorld → to_world, intIOR → int_ior), as Mitsuba 3 itself does, so the
// builder sees a single dialect.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "renderer/scene/loader/file_locator.h"
#include "renderer/scene/loader/scene_object.h"

namespace bdlc {

struct XmlParseOptions {
  std::map<std::string, std::string> defines;  // -D name=value, override <default>
  bool lenient = false;  // warn and skip unsupported elements instead of failing
  bool allow_files = true;  // false: <include> fails (for fuzzing untrusted input)
  FileLocator locate = LocateOnDisk;  // where included files are read from
};

struct ParsedScene {
  std::shared_ptr<SceneObject> root;  // tag "scene"; children are the top-level objects
  int version_major = 3;
  std::string directory;  // of the main file, for relative paths
  std::vector<std::string> search_paths;
};

// Throws InputError naming file and line on malformed or unsupported input.
ParsedScene ParseMitsubaXmlFile(const std::string& path, const XmlParseOptions& options);
// Same for an in-memory document; `name` appears in messages, includes and
// relative paths resolve against `directory`.
ParsedScene ParseMitsubaXmlString(const std::string& xml, const std::string& name,
                                  const std::string& directory, const XmlParseOptions& options);

// camelCase → snake_case, Mitsuba 3's upgrade rule for version-0.x names.
std::string CamelToSnake(const std::string& name);

}  // namespace bdlc
