// The parsed, not yet instantiated form of a Mitsuba scene: a tree of
// objects (`<bsdf type="diffuse">`, `<shape type="obj">`, ...) with typed
// properties. Every object and property remembers where it was written, so
// the scene builder can report "file:line: <bsdf type='ward'>: ..." and
// flag parameters that nothing used.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "renderer/core/transform.h"
#include "renderer/core/vec.h"

namespace bdlc {

struct SourceLocation {
  std::string file;
  int line = 0;
  std::string str() const { return line > 0 ? file + ":" + std::to_string(line) : file; }
};

struct SceneObject;

struct Property {
  enum class Kind { kBool, kInteger, kFloat, kString, kColor, kVector, kTransform, kObject };
  Kind kind;
  std::string name;
  SourceLocation loc;
  bool b = false;
  int64_t i = 0;
  double f = 0;
  std::string s;
  Color color;
  Vec3 v;
  Transform transform;
  std::shared_ptr<SceneObject> object;  // nested or referenced
  mutable bool used = false;

  static const char* KindName(Kind k);
};

struct SceneObject {
  std::string tag;   // element name: bsdf, shape, emitter, texture, sensor, film, ...
  std::string type;  // plugin: diffuse, obj, area, ...
  std::string id;
  SourceLocation loc;
  std::vector<Property> props;  // named parameters, in file order
  // Unnamed nested objects and <ref id=".."/> without a name, in file order.
  std::vector<std::shared_ptr<SceneObject>> children;
  mutable std::vector<bool> child_used;

  // "<bsdf type='ward'> at file:line"
  std::string Describe() const;

  const Property* Find(const std::string& name) const;
  bool Has(const std::string& name) const { return Find(name) != nullptr; }

  // Typed getters mark the property used and throw InputError naming the
  // object and line on a type mismatch. An integer is accepted for a float.
  bool GetBool(const std::string& name, bool def) const;
  int64_t GetInt(const std::string& name, int64_t def) const;
  float GetFloat(const std::string& name, float def) const;
  std::string GetString(const std::string& name, const std::string& def) const;
  Color GetColor(const std::string& name, Color def) const;
  Vec3 GetVector(const std::string& name, Vec3 def) const;
  Transform GetTransform(const std::string& name) const;  // identity if absent
  std::shared_ptr<SceneObject> GetObject(const std::string& name) const;  // null if absent

  // Unnamed children with the given tag, marked used.
  std::vector<std::shared_ptr<SceneObject>> TakeChildren(const std::string& tag) const;

  // Parameters and children nothing asked for.
  std::vector<std::string> Unused() const;

  [[noreturn]] void Fail(const std::string& message) const;
  [[noreturn]] void Fail(const Property& p, const std::string& message) const;
};

}  // namespace bdlc
