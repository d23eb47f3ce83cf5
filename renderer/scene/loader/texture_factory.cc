// Texture factories: Mitsuba's checkerboard, bitmap and scale.
#include <cmath>
#include <map>

#include <spdlog/spdlog.h>

#include "renderer/core/error.h"
#include "renderer/scene/loader/build_context.h"
#include "renderer/textures/bitmap_texture.h"

namespace bdlc {
namespace {

// Mitsuba 0.6's uscale, vscale, uoffset, voffset, or Mitsuba 3's to_uv (an
// affine map of the plane; its z and w parts must be the identity's).
UvTransform GetUvTransform(const SceneObject& t) {
  UvTransform m;
  if (t.Has("to_uv")) {
    Transform to_uv = t.GetTransform("to_uv");
    const Transform::Matrix& x = to_uv.matrix();
    m = {float(x[0][0]), float(x[0][1]), float(x[1][0]), float(x[1][1]), float(x[0][3]), float(x[1][3])};
  } else {
    m.a = t.GetFloat("uscale", 1), m.d = t.GetFloat("vscale", 1);
    m.e = t.GetFloat("uoffset", 0), m.f = t.GetFloat("voffset", 0);
  }
  for (float v : {m.a, m.b, m.c, m.d, m.e, m.f})
    if (!std::isfinite(v)) t.Fail("the uv transform must be finite");
  return m;
}

WrapMode GetWrap(const SceneObject& t, const std::string& name, WrapMode def) {
  const Property* p = t.Find(name);
  if (!p) return def;
  std::string s = t.GetString(name, "");
  static const std::map<std::string, WrapMode> kModes = {{"repeat", WrapMode::kRepeat},
                                                         {"mirror", WrapMode::kMirror},
                                                         {"clamp", WrapMode::kClamp},
                                                         {"zero", WrapMode::kZero},
                                                         {"black", WrapMode::kZero},
                                                         {"one", WrapMode::kOne},
                                                         {"white", WrapMode::kOne}};
  auto it = kModes.find(s);
  if (it == kModes.end()) t.Fail(*p, "unknown wrap mode '" + s + "' (repeat, mirror, clamp, zero, one)");
  return it->second;
}

}  // namespace

TextureRef BuildContext::GetTexture(const SceneObject& obj, const std::string& name, Color def) {
  const Property* p = obj.Find(name);
  if (!p) return MakeConstant(def);
  if (p->kind == Property::Kind::kObject) {
    p->used = true;
    if (p->object->tag != "texture") obj.Fail(*p, "expected a texture, found " + p->object->Describe());
    return GetTextureObject(p->object);
  }
  Color c = obj.GetColor(name, def);
  if (!c.IsFinite() || c.r < 0 || c.g < 0 || c.b < 0)
    obj.Fail(*p, "colour must be finite and non-negative");
  return MakeConstant(c);
}

TextureRef BuildContext::GetTextureObject(const std::shared_ptr<SceneObject>& obj) {
  auto it = textures_.find(obj.get());
  if (it != textures_.end()) return it->second;
  TextureRef t = BuildTexture(*obj);
  textures_[obj.get()] = t;
  return t;
}

TextureRef BuildContext::BuildTexture(const SceneObject& t) {
  if (t.type == "checkerboard") {
    Color c0 = t.GetColor("color0", Color(0.4f)), c1 = t.GetColor("color1", Color(0.2f));
    UvTransform m = GetUvTransform(t);
    if (m.b != 0 || m.c != 0) t.Fail("to_uv with rotation or shear is not supported for checkerboard");
    CheckUnused(t);
    return std::make_shared<CheckerboardTexture>(c0, c1, Vec2(m.a, m.d), Vec2(m.e, m.f));
  }
  if (t.type == "bitmap") return BuildBitmap(t);
  if (t.type == "scale") {
    // The nested texture may be named (Mitsuba names it as it likes) or not.
    std::shared_ptr<SceneObject> inner;
    for (const Property& p : t.props)
      if (p.kind == Property::Kind::kObject && p.object->tag == "texture") {
        if (inner) t.Fail(p, "a scale texture scales one texture");
        inner = p.object;
        p.used = true;
      }
    for (const auto& c : t.TakeChildren("texture")) {
      if (inner) t.Fail("a scale texture scales one texture");
      inner = c;
    }
    if (!inner) t.Fail("a scale texture needs a nested texture");
    Color scale = t.GetColor("scale", Color(1.f));
    if (!scale.IsFinite() || scale.r < 0 || scale.g < 0 || scale.b < 0)
      t.Fail(*t.Find("scale"), "scale must be finite and non-negative");
    TextureRef nested = GetTextureObject(inner);
    CheckUnused(t);
    return std::make_shared<ScaleTexture>(nested, scale);
  }
  Unsupported(t, "texture type '" + t.type + "' is not supported yet; using grey 0.5");
  return MakeConstant(Color(0.5f));
}

TextureRef BuildContext::BuildBitmap(const SceneObject& t) {
  const Property* file_prop = t.Find("filename");
  if (!file_prop) t.Fail("a bitmap needs a filename");
  std::string path = ResolvePath(t, t.GetString("filename", ""), file_prop);

  // Mitsuba 0.6 filters by EWA unless told otherwise, Mitsuba 3 bilinearly
  // without mip-mapping. EWA is approximated by trilinear mip-mapping here.
  bool v3 = version_major() >= 2;
  std::string filter_name = t.GetString("filter_type", v3 ? "bilinear" : "ewa");
  TextureFilter filter;
  if (filter_name == "ewa" || filter_name == "trilinear") filter = TextureFilter::kTrilinear;
  else if (filter_name == "bilinear") filter = TextureFilter::kBilinear;
  else if (filter_name == "nearest") filter = TextureFilter::kNearest;
  else t.Fail(*t.Find("filter_type"), "unknown filter type '" + filter_name + "' (ewa, trilinear, bilinear, nearest)");
  t.GetFloat("max_anisotropy", 20);  // EWA's: no meaning for trilinear lookups
  t.GetBool("cache", false);         // Mitsuba 0.6's MIP-map cache files: none here

  WrapMode wrap = GetWrap(t, "wrap_mode", WrapMode::kRepeat);
  WrapMode wrap_u = GetWrap(t, "wrap_mode_u", wrap), wrap_v = GetWrap(t, "wrap_mode_v", wrap);

  BitmapDecoding how;
  if (const Property* g = t.Find("gamma")) {
    how.gamma = t.GetFloat("gamma", 0);
    if (!(how.gamma == -1 || (how.gamma > 0 && how.gamma < 10))) t.Fail(*g, "gamma must be -1 (sRGB) or in (0, 10)");
  }
  if (t.GetBool("raw", false)) how.gamma = 1;  // Mitsuba 3: the file's values as they are
  if (const Property* c = t.Find("channel")) {
    static const std::map<std::string, int> kChannels = {{"r", 0}, {"g", 1}, {"b", 2}, {"a", 3}};
    auto it = kChannels.find(t.GetString("channel", ""));
    if (it == kChannels.end()) t.Fail(*c, "unknown channel '" + c->s + "' (r, g, b, a)");
    how.channel = it->second;
  }
  UvTransform to_uv = GetUvTransform(t);
  CheckUnused(t);

  std::string key = path + "|" + std::to_string(how.gamma) + "|" + std::to_string(how.channel) + "|" +
                    std::to_string(int(wrap_u)) + std::to_string(int(wrap_v));
  std::shared_ptr<const MipMap>& texels = mip_maps_[key];
  if (!texels) {
    try {
      texels = std::make_shared<MipMap>(DecodeBitmap(ReadBitmapFile(path), how, path), wrap_u, wrap_v);
    } catch (const InputError& e) {
      t.Fail(*file_prop, e.what());
    }
  }
  texture_footprints_ |= filter == TextureFilter::kTrilinear;
  return std::make_shared<BitmapTexture>(texels, filter, to_uv);
}

}  // namespace bdlc
