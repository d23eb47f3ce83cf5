#include "renderer/scene/loader/scene_object.h"

#include <fmt/format.h>

#include "renderer/core/error.h"

namespace bdlc {

const char* Property::KindName(Kind k) {
  switch (k) {
    case Kind::kBool: return "boolean";
    case Kind::kInteger: return "integer";
    case Kind::kFloat: return "float";
    case Kind::kString: return "string";
    case Kind::kColor: return "rgb/spectrum";
    case Kind::kVector: return "vector/point";
    case Kind::kTransform: return "transform";
    case Kind::kObject: return "object";
  }
  return "?";
}

std::string SceneObject::Describe() const {
  std::string s = "<" + tag;
  if (!type.empty()) s += " type='" + type + "'";
  if (!id.empty()) s += " id='" + id + "'";
  return s + ">";
}

void SceneObject::Fail(const std::string& message) const {
  throw InputError(loc.str(), Describe() + ": " + message);
}

void SceneObject::Fail(const Property& p, const std::string& message) const {
  throw InputError(p.loc.str(), Describe() + ": parameter '" + p.name + "': " + message);
}

const Property* SceneObject::Find(const std::string& name) const {
  for (const Property& p : props)
    if (p.name == name) return &p;
  return nullptr;
}

namespace {
const Property* Expect(const SceneObject& o, const std::string& name, Property::Kind kind) {
  const Property* p = o.Find(name);
  if (!p) return nullptr;
  p->used = true;
  bool ok = p->kind == kind || (kind == Property::Kind::kFloat && p->kind == Property::Kind::kInteger);
  if (!ok) {
    o.Fail(*p, fmt::format("expected {}, found {}", Property::KindName(kind),
                           Property::KindName(p->kind)));
  }
  return p;
}
}  // namespace

bool SceneObject::GetBool(const std::string& name, bool def) const {
  const Property* p = Expect(*this, name, Property::Kind::kBool);
  return p ? p->b : def;
}
int64_t SceneObject::GetInt(const std::string& name, int64_t def) const {
  const Property* p = Expect(*this, name, Property::Kind::kInteger);
  return p ? p->i : def;
}
float SceneObject::GetFloat(const std::string& name, float def) const {
  const Property* p = Expect(*this, name, Property::Kind::kFloat);
  if (!p) return def;
  return p->kind == Property::Kind::kInteger ? float(p->i) : float(p->f);
}
std::string SceneObject::GetString(const std::string& name, const std::string& def) const {
  const Property* p = Expect(*this, name, Property::Kind::kString);
  return p ? p->s : def;
}
Color SceneObject::GetColor(const std::string& name, Color def) const {
  const Property* p = Find(name);
  if (!p) return def;
  p->used = true;
  if (p->kind == Property::Kind::kFloat) return Color(float(p->f));
  if (p->kind == Property::Kind::kInteger) return Color(float(p->i));
  return Expect(*this, name, Property::Kind::kColor)->color;
}
Vec3 SceneObject::GetVector(const std::string& name, Vec3 def) const {
  const Property* p = Expect(*this, name, Property::Kind::kVector);
  return p ? p->v : def;
}
Transform SceneObject::GetTransform(const std::string& name) const {
  const Property* p = Expect(*this, name, Property::Kind::kTransform);
  return p ? p->transform : Transform();
}
std::shared_ptr<SceneObject> SceneObject::GetObject(const std::string& name) const {
  const Property* p = Expect(*this, name, Property::Kind::kObject);
  return p ? p->object : nullptr;
}

std::vector<std::shared_ptr<SceneObject>> SceneObject::TakeChildren(const std::string& t) const {
  child_used.resize(children.size(), false);
  std::vector<std::shared_ptr<SceneObject>> out;
  for (size_t i = 0; i < children.size(); ++i) {
    if (children[i]->tag != t) continue;
    child_used[i] = true;
    out.push_back(children[i]);
  }
  return out;
}

std::vector<std::string> SceneObject::Unused() const {
  std::vector<std::string> out;
  for (const Property& p : props)
    if (!p.used) out.push_back(fmt::format("parameter '{}' ({})", p.name, p.loc.str()));
  child_used.resize(children.size(), false);
  for (size_t i = 0; i < children.size(); ++i)
    if (!child_used[i])
      out.push_back(fmt::format("nested {} ({})", children[i]->Describe(), children[i]->loc.str()));
  return out;
}

}  // namespace bdlc
