#include "renderer/scene/loader/mitsuba_xml.h"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <pugixml.hpp>
#include <spdlog/spdlog.h>

#include "renderer/core/error.h"
#include "renderer/image/srgb.h"
#include "renderer/scene/spectrum.h"

namespace bdlc {
namespace fs = std::filesystem;

std::string CamelToSnake(const std::string& name) {
  std::string out;
  for (size_t i = 0; i < name.size(); ++i) {
    char c = name[i];
    if (std::isupper(static_cast<unsigned char>(c))) {
      bool prev_lower = i > 0 && (std::islower(static_cast<unsigned char>(name[i - 1])) ||
                                  std::isdigit(static_cast<unsigned char>(name[i - 1])));
      if (prev_lower) out += '_';
      out += char(std::tolower(static_cast<unsigned char>(c)));
    } else {
      out += c;
    }
  }
  return out;
}

namespace {

constexpr int kMaxIncludeDepth = 32;
constexpr const char* kRefTag = "<ref>";

const std::set<std::string> kObjectTags = {"integrator", "sensor",  "film",    "sampler",
                                           "rfilter",    "shape",   "bsdf",    "emitter",
                                           "texture",    "medium",  "phase",   "volume",
                                           "subsurface"};

// One XML document being read: its text (for line numbers) and name.
struct Document {
  std::string name, directory, text;
  pugi::xml_document doc;
  int version_major = 3;

  int LineOf(const pugi::xml_node& node) const {
    ptrdiff_t off = node.offset_debug();
    if (off < 0 || size_t(off) > text.size()) return 0;
    return 1 + int(std::count(text.begin(), text.begin() + off, '\n'));
  }
  SourceLocation Loc(const pugi::xml_node& node) const { return {name, LineOf(node)}; }
};

class Parser {
 public:
  Parser(const XmlParseOptions& options, ParsedScene* out) : opts_(options), out_(out) {
    params_ = options.defines;
  }

  void ParseDocument(Document& d, SceneObject* scene, int depth) {
    pugi::xml_node root = d.doc.child("scene");
    if (!root) throw InputError(d.name, "no <scene> root element");
    std::string version = root.attribute("version").value();
    if (version.empty())
      throw InputError(d.Loc(root).str(), "<scene> lacks the version attribute (e.g. \"3.0.0\")");
    d.version_major = ParseVersion(d, root, version);
    if (depth == 0) out_->version_major = d.version_major;
    for (pugi::xml_node child : root.children()) {
      if (child.type() != pugi::node_element) continue;
      ParseSceneChild(d, child, scene, depth);
    }
  }

 private:
  int ParseVersion(Document& d, const pugi::xml_node& n, const std::string& v) {
    int major = -1;
    auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), major);
    if (ec != std::errc() || major < 0 || (*ptr != '.' && *ptr != '\0'))
      Fail(d, n, "malformed version '" + v + "'");
    if (major != 0 && major != 2 && major != 3)
      Fail(d, n, "unsupported scene version '" + v + "' (supported: 0.5, 0.6, 2.x, 3.x)");
    return major;
  }

  [[noreturn]] void Fail(Document& d, const pugi::xml_node& n, const std::string& msg) {
    throw InputError(d.Loc(n).str(), "<" + std::string(n.name()) + ">: " + msg);
  }

  void Warn(Document& d, const pugi::xml_node& n, const std::string& msg) {
    spdlog::warn("{}: <{}>: {} (skipped: --lenient)", d.Loc(n).str(), n.name(), msg);
  }

  // $name substitution in attribute values.
  std::string Attr(Document& d, const pugi::xml_node& n, const char* key, bool required = true) {
    pugi::xml_attribute a = n.attribute(key);
    if (!a) {
      if (required) Fail(d, n, std::string("missing attribute '") + key + "'");
      return {};
    }
    std::string v = a.value();
    size_t pos = 0;
    while ((pos = v.find('$', pos)) != std::string::npos) {
      size_t end = pos + 1;
      while (end < v.size() && (std::isalnum(static_cast<unsigned char>(v[end])) || v[end] == '_'))
        ++end;
      std::string key_name = v.substr(pos + 1, end - pos - 1);
      auto it = params_.find(key_name);
      if (key_name.empty() || it == params_.end())
        Fail(d, n, "undefined parameter '$" + key_name +
                       "' (declare it with <default> or pass -D " + key_name + "=...)");
      v.replace(pos, end - pos, it->second);
      pos += it->second.size();
    }
    return v;
  }

  std::string PropName(Document& d, const pugi::xml_node& n) {
    std::string name = Attr(d, n, "name");
    return d.version_major < 2 ? CamelToSnake(name) : name;
  }

  void ParseSceneChild(Document& d, const pugi::xml_node& n, SceneObject* scene, int depth) {
    std::string tag = n.name();
    if (tag == "include") {
      Include(d, n, scene, depth);
    } else if (tag == "default") {
      std::string name = Attr(d, n, "name");
      std::string value = Attr(d, n, "value");
      params_.emplace(name, value);  // a -D define wins over <default>
    } else if (tag == "path") {
      fs::path p = Attr(d, n, "value");
      if (p.is_relative()) p = fs::path(d.directory) / p;
      out_->search_paths.push_back(p.string());
    } else if (kObjectTags.count(tag)) {
      auto obj = ParseObject(d, n);
      if (obj) scene->children.push_back(obj);
    } else {
      ParseProperty(d, n, scene);
    }
  }

  void Include(Document& d, const pugi::xml_node& n, SceneObject* scene, int depth) {
    if (depth >= kMaxIncludeDepth) Fail(d, n, "includes nested too deeply (a cycle?)");
    if (!opts_.allow_files) Fail(d, n, "file access is disabled");
    fs::path p = Attr(d, n, "filename");
    if (p.is_relative()) p = fs::path(d.directory) / p;
    Document inc;
    inc.name = p.string();
    inc.directory = p.parent_path().string();
    Load(inc, d.Loc(n).str());
    ParseDocument(inc, scene, depth + 1);
  }

 public:
  void Load(Document& d, const std::string& referrer) {
    std::string located = opts_.locate ? opts_.locate(d.name) : d.name;
    std::ifstream in(located, std::ios::binary);
    if (located.empty() || !in) {
      throw InputError(referrer.empty() ? d.name : referrer,
                       "cannot open scene file '" + d.name + "'");
    }
    std::stringstream ss;
    ss << in.rdbuf();
    d.text = ss.str();
    ParseText(d);
  }

  // Replaces <ref> placeholders by the objects they name, everywhere.
  // An object may not refer to one that contains it: the scene would be
  // circular (and its shared pointers never freed).
  void ResolveRefs(SceneObject* obj, std::set<SceneObject*>* seen) {
    std::set<SceneObject*> enclosing;
    ResolveRefs(obj, seen, &enclosing);
  }
  void ResolveRefs(SceneObject* obj, std::set<SceneObject*>* seen, std::set<SceneObject*>* enclosing) {
    if (!seen->insert(obj).second) return;
    enclosing->insert(obj);
    auto resolve = [&](std::shared_ptr<SceneObject>& slot) {
      if (slot->tag == kRefTag) {
        auto it = ids_.find(slot->id);
        if (it == ids_.end())
          throw InputError(slot->loc.str(), "<ref>: reference to undefined id '" + slot->id + "'");
        if (enclosing->count(it->second.get()))
          throw InputError(slot->loc.str(), "<ref>: '" + slot->id + "' refers to an object that contains it");
        slot = it->second;
      }
      ResolveRefs(slot.get(), seen, enclosing);
    };
    for (auto& c : obj->children) resolve(c);
    for (Property& p : obj->props)
      if (p.object) resolve(p.object);
    enclosing->erase(obj);
  }

  void ParseText(Document& d) {
    pugi::xml_parse_result r = d.doc.load_buffer(d.text.data(), d.text.size(), pugi::parse_default);
    if (!r) {
      int line = 1 + int(std::count(d.text.begin(),
                                    d.text.begin() + std::min<size_t>(r.offset, d.text.size()), '\n'));
      throw InputError(d.name + ":" + std::to_string(line),
                       std::string("malformed XML: ") + r.description());
    }
  }

 private:
  std::shared_ptr<SceneObject> ParseObject(Document& d, const pugi::xml_node& n) {
    auto obj = std::make_shared<SceneObject>();
    obj->tag = n.name();
    obj->type = Attr(d, n, "type", obj->tag != "scene");
    obj->id = Attr(d, n, "id", false);
    obj->loc = d.Loc(n);
    for (pugi::xml_node c : n.children()) {
      if (c.type() != pugi::node_element) continue;
      std::string tag = c.name();
      if (kObjectTags.count(tag)) {
        auto child = ParseObject(d, c);
        if (!child) continue;
        if (c.attribute("name")) {
          Property p;
          p.kind = Property::Kind::kObject;
          p.name = PropName(d, c);
          p.loc = child->loc;
          p.object = child;
          AddProperty(d, c, obj.get(), std::move(p));
        } else {
          obj->children.push_back(child);
        }
      } else {
        ParseProperty(d, c, obj.get());
      }
    }
    if (!obj->id.empty()) {
      if (ids_.count(obj->id)) Fail(d, n, "duplicate id '" + obj->id + "'");
      ids_[obj->id] = obj;
    }
    return obj;
  }

  void AddProperty(Document& d, const pugi::xml_node& n, SceneObject* obj, Property p) {
    for (const Property& q : obj->props)
      if (q.name == p.name)
        Fail(d, n, "parameter '" + p.name + "' given twice (first at " + q.loc.str() + ")");
    obj->props.push_back(std::move(p));
  }

  void ParseProperty(Document& d, const pugi::xml_node& n, SceneObject* obj) {
    std::string tag = n.name();
    if (tag == "blackbody" || tag == "alias") {
      std::string msg = "not supported by bdlc yet";
      if (!opts_.lenient) Fail(d, n, msg);
      Warn(d, n, msg);
      return;
    }
    if (tag == "ref") {
      // Resolved once the whole scene is read: Mitsuba allows a reference
      // to an object defined later (e.g. after the <include> that uses it).
      auto placeholder = std::make_shared<SceneObject>();
      placeholder->tag = kRefTag;
      placeholder->id = Attr(d, n, "id");
      placeholder->loc = d.Loc(n);
      if (n.attribute("name")) {
        Property p;
        p.kind = Property::Kind::kObject;
        p.name = PropName(d, n);
        p.loc = d.Loc(n);
        p.object = placeholder;
        AddProperty(d, n, obj, std::move(p));
      } else {
        obj->children.push_back(placeholder);
      }
      return;
    }
    Property p;
    p.name = PropName(d, n);
    p.loc = d.Loc(n);
    if (tag == "boolean") {
      std::string v = Attr(d, n, "value");
      std::string lower = v;
      for (char& c : lower) c = char(std::tolower(static_cast<unsigned char>(c)));
      if (lower != "true" && lower != "false")
        Fail(d, n, "boolean value must be true or false, not '" + v + "'");
      p.kind = Property::Kind::kBool;
      p.b = lower == "true";
    } else if (tag == "integer") {
      std::string v = Attr(d, n, "value");
      p.kind = Property::Kind::kInteger;
      auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), p.i);
      if (ec != std::errc() || ptr != v.data() + v.size())
        Fail(d, n, "malformed integer '" + v + "'");
    } else if (tag == "float") {
      p.kind = Property::Kind::kFloat;
      p.f = ParseNumber(d, n, Attr(d, n, "value"));
    } else if (tag == "string") {
      p.kind = Property::Kind::kString;
      p.s = Attr(d, n, "value");
    } else if (tag == "rgb" || tag == "srgb" || tag == "color") {
      p.kind = Property::Kind::kColor;
      std::vector<double> v = ParseList(d, n, Attr(d, n, "value"));
      if (v.size() == 1) v = {v[0], v[0], v[0]};
      if (v.size() != 3) Fail(d, n, "expected 1 or 3 values");
      p.color = Color(float(v[0]), float(v[1]), float(v[2]));
      if (tag == "srgb")
        p.color = Color(SrgbToLinear(p.color.r), SrgbToLinear(p.color.g), SrgbToLinear(p.color.b));
    } else if (tag == "spectrum") {
      p.kind = Property::Kind::kColor;
      p.color = ParseSpectrum(d, n);
    } else if (tag == "vector" || tag == "point") {
      p.kind = Property::Kind::kVector;
      p.v = ParseVec3(d, n, 0.f);
    } else if (tag == "transform") {
      p.kind = Property::Kind::kTransform;
      p.transform = ParseTransform(d, n);
    } else {
      std::string msg = "unknown element";
      if (!opts_.lenient) Fail(d, n, msg);
      Warn(d, n, msg);
      return;
    }
    AddProperty(d, n, obj, std::move(p));
  }

  double ParseNumber(Document& d, const pugi::xml_node& n, std::string s) {
    s.erase(0, s.find_first_not_of(" \t\r\n"));
    s.erase(s.find_last_not_of(" \t\r\n") + 1);
    double v = 0;
    auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || ptr != s.data() + s.size() || s.empty())
      Fail(d, n, "malformed number '" + s + "'");
    if (!std::isfinite(v)) Fail(d, n, "number '" + s + "' is not finite");
    return v;
  }

  // Comma and/or whitespace separated numbers.
  std::vector<double> ParseList(Document& d, const pugi::xml_node& n, const std::string& s) {
    std::vector<double> out;
    std::string token;
    auto flush = [&] {
      if (!token.empty()) out.push_back(ParseNumber(d, n, token));
      token.clear();
    };
    for (char c : s) {
      if (c == ',' || std::isspace(static_cast<unsigned char>(c))) flush();
      else token += c;
    }
    flush();
    if (out.empty()) Fail(d, n, "expected a value");
    return out;
  }

  Color ParseSpectrum(Document& d, const pugi::xml_node& n) {
    if (n.attribute("filename")) Fail(d, n, "spectra from files are not supported");
    std::string value = Attr(d, n, "value");
    if (value.find(':') == std::string::npos) {
      std::vector<double> v = ParseList(d, n, value);
      if (v.size() != 1)
        Fail(d, n, "a spectrum is one value or a list of wavelength:value pairs");
      return Color(float(v[0]));
    }
    std::vector<SpectrumSample> samples;
    std::string item;
    std::stringstream ss(value);
    while (std::getline(ss, item, ',')) {
      size_t colon = item.find(':');
      if (colon == std::string::npos) Fail(d, n, "expected wavelength:value, found '" + item + "'");
      float lambda = float(ParseNumber(d, n, item.substr(0, colon)));
      float v = float(ParseNumber(d, n, item.substr(colon + 1)));
      if (!samples.empty() && lambda <= samples.back().wavelength_nm)
        Fail(d, n, "wavelengths must increase");
      samples.push_back({lambda, v});
    }
    return SpectrumToRgb(samples);
  }

  // x/y/z attributes or a value="x y z" list; missing components = `def`.
  Vec3 ParseVec3(Document& d, const pugi::xml_node& n, float def, bool uniform_value = false) {
    if (n.attribute("value")) {
      std::vector<double> v = ParseList(d, n, Attr(d, n, "value"));
      if (v.size() == 1 && uniform_value) return Vec3(float(v[0]));
      if (v.size() != 3) Fail(d, n, "expected 3 values");
      return Vec3(float(v[0]), float(v[1]), float(v[2]));
    }
    Vec3 r(def);
    const char* keys[3] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i)
      if (n.attribute(keys[i])) r[i] = float(ParseNumber(d, n, Attr(d, n, keys[i])));
    return r;
  }

  Vec3 ParseVec3Attr(Document& d, const pugi::xml_node& n, const char* key) {
    std::vector<double> v = ParseList(d, n, Attr(d, n, key));
    if (v.size() != 3) Fail(d, n, std::string("attribute '") + key + "' needs 3 values");
    return Vec3(float(v[0]), float(v[1]), float(v[2]));
  }

  Transform ParseTransform(Document& d, const pugi::xml_node& t) {
    Transform result;
    for (pugi::xml_node n : t.children()) {
      if (n.type() != pugi::node_element) continue;
      std::string tag = n.name();
      for (char& c : tag) c = char(std::tolower(static_cast<unsigned char>(c)));
      Transform op;
      if (tag == "translate") {
        op = Transform::Translate(ParseVec3(d, n, 0.f));
      } else if (tag == "scale") {
        op = Transform::Scale(ParseVec3(d, n, 1.f, /*uniform_value=*/true));
      } else if (tag == "rotate") {
        Vec3 axis = n.attribute("axis") ? ParseVec3Attr(d, n, "axis") : ParseVec3(d, n, 0.f);
        if (axis == Vec3(0)) Fail(d, n, "rotation axis is zero");
        op = Transform::Rotate(axis, float(ParseNumber(d, n, Attr(d, n, "angle"))));
      } else if (tag == "matrix") {
        std::vector<double> v = ParseList(d, n, Attr(d, n, "value"));
        Transform::Matrix m{};
        if (v.size() == 16) {
          for (int i = 0; i < 16; ++i) m[i / 4][i % 4] = v[i];
        } else if (v.size() == 9) {
          for (int i = 0; i < 9; ++i) m[i / 3][i % 3] = v[i];
          m[3][3] = 1;
        } else {
          Fail(d, n, "matrix needs 16 (4x4) or 9 (3x3) values, found " + std::to_string(v.size()));
        }
        op = Transform(m);
      } else if (tag == "lookat") {
        Vec3 origin = ParseVec3Attr(d, n, "origin"), target = ParseVec3Attr(d, n, "target");
        Vec3 up = n.attribute("up") ? ParseVec3Attr(d, n, "up") : Vec3(0, 1, 0);
        Vec3 dir = target - origin;
        if (!(LengthSquared(dir) > 0)) Fail(d, n, "origin and target coincide");
        if (!(LengthSquared(Cross(up, dir)) > 0)) Fail(d, n, "up vector is parallel to the view direction");
        op = Transform::LookAt(origin, target, up);
      } else {
        Fail(d, n, "unknown transform operation");
      }
      result = op * result;
    }
    return result;
  }

  const XmlParseOptions& opts_;
  ParsedScene* out_;
  std::map<std::string, std::string> params_;
  std::map<std::string, std::shared_ptr<SceneObject>> ids_;
};

}  // namespace

ParsedScene ParseMitsubaXmlFile(const std::string& path, const XmlParseOptions& options) {
  ParsedScene out;
  out.root = std::make_shared<SceneObject>();
  out.root->tag = "scene";
  Parser parser(options, &out);
  Document d;
  d.name = path;
  d.directory = fs::path(path).parent_path().string();
  out.root->loc = {path, 1};
  out.directory = d.directory;
  parser.Load(d, "");
  parser.ParseDocument(d, out.root.get(), 0);
  std::set<SceneObject*> seen;
  parser.ResolveRefs(out.root.get(), &seen);
  return out;
}

ParsedScene ParseMitsubaXmlString(const std::string& xml, const std::string& name,
                                  const std::string& directory, const XmlParseOptions& options) {
  ParsedScene out;
  out.root = std::make_shared<SceneObject>();
  out.root->tag = "scene";
  Parser parser(options, &out);
  Document d;
  d.name = name;
  d.directory = directory;
  d.text = xml;
  out.root->loc = {name, 1};
  out.directory = directory;
  parser.ParseText(d);
  parser.ParseDocument(d, out.root.get(), 0);
  std::set<SceneObject*> seen;
  parser.ResolveRefs(out.root.get(), &seen);
  return out;
}

}  // namespace bdlc
