#include "renderer/scene/loader/scene_loader.h"

#include <cmath>
#include <filesystem>

#include <spdlog/spdlog.h>

#include "renderer/core/error.h"
#include "renderer/image/image_io.h"
#include "renderer/lights/delta_lights.h"
#include "renderer/lights/environment_light.h"
#include "renderer/materials/diffuse.h"
#include "renderer/scene/loader/build_context.h"
#include "renderer/scene/loader/daylight_factory.h"
#include "renderer/scene/loader/medium_factory.h"
#include "renderer/scene/loader/mesh_io.h"
#include "renderer/scene/loader/mitsuba_xml.h"

namespace bdlc {
namespace {

// Parameters Mitsuba plugins accept that do not change the image bdlc
// renders (output formatting, clipping planes): read and ignored.
void IgnoreCosmetic(const SceneObject& o, std::initializer_list<const char*> names) {
  for (const char* n : names)
    if (const Property* p = o.Find(n)) p->used = true;
}

struct SensorResult {
  CameraParams camera;
  PixelFilter filter = PixelFilter::Box();
  int spp = 0;
  std::optional<uint64_t> seed;
};

PixelFilter BuildFilter(const SceneObject& f, BuildContext& ctx) {
  PixelFilter result = PixelFilter::Box();
  if (f.type == "box") {
    result = PixelFilter::Box(f.GetFloat("radius", 0.5f));
  } else if (f.type == "tent") {
    result = PixelFilter::Tent(f.GetFloat("radius", 1.f));
  } else if (f.type == "gaussian") {
    float s = f.GetFloat("stddev", 0.5f);
    if (!(s > 0)) f.Fail("stddev must be positive");
    result = PixelFilter::Gaussian(s);
  } else {
    ctx.Unsupported(f, "reconstruction filter '" + f.type +
                           "' is not supported (filters with negative lobes cannot be importance "
                           "sampled); using box");
    return result;
  }
  if (!(result.radius() > 0) || result.radius() > 16) f.Fail("filter radius must be in (0, 16]");
  ctx.CheckUnused(f);
  return result;
}

SensorResult BuildSensor(const SceneObject& s, BuildContext& ctx) {
  if (s.type != "perspective" && s.type != "thinlens")
    s.Fail("unsupported sensor type '" + s.type + "' (perspective, thinlens)");
  SensorResult r;
  CameraParams& c = r.camera;
  if (s.Has("focal_length")) {
    std::string fl = s.GetString("focal_length", "50mm");
    float mm = std::strtof(fl.c_str(), nullptr);
    if (!(mm > 0)) s.Fail("malformed focal_length '" + fl + "'");
    c.fov_deg = 2 * std::atan(36.f / (2 * mm)) * 180 / kPi;  // 35 mm film, along x
  }
  c.fov_deg = s.GetFloat("fov", c.fov_deg);
  if (!(c.fov_deg > 0 && c.fov_deg < 180)) s.Fail("fov must be in (0, 180) degrees");
  std::string axis = s.GetString("fov_axis", "x");
  using Axis = CameraParams::FovAxis;
  if (axis == "x") c.fov_axis = Axis::kX;
  else if (axis == "y") c.fov_axis = Axis::kY;
  else if (axis == "diagonal") c.fov_axis = Axis::kDiagonal;
  else if (axis == "smaller") c.fov_axis = Axis::kSmaller;
  else if (axis == "larger") c.fov_axis = Axis::kLarger;
  else s.Fail("unknown fov_axis '" + axis + "' (x, y, diagonal, smaller, larger)");
  c.near_clip = s.GetFloat("near_clip", 1e-2f);
  if (!(c.near_clip >= 0)) s.Fail("near_clip must be non-negative");
  c.to_world = s.GetTransform("to_world");
  if (c.to_world.IsSingular()) s.Fail("to_world is singular");
  if (s.type == "thinlens") {
    c.aperture_radius = s.GetFloat("aperture_radius", 0.03f);
    c.focus_distance = s.GetFloat("focus_distance", 2.f);
    if (!(c.aperture_radius >= 0) || !(c.focus_distance > 0))
      s.Fail("aperture_radius must be >= 0 and focus_distance > 0");
  } else {
    s.GetFloat("focus_distance", 0);  // a perspective camera is in focus everywhere
  }
  IgnoreCosmetic(s, {"far_clip", "shutter_open", "shutter_close", "principal_point_offset_x",
                     "principal_point_offset_y"});
  for (const auto& film : s.TakeChildren("film")) {
    if (film->type != "hdrfilm" && film->type != "ldrfilm")
      film->Fail("unsupported film type '" + film->type + "'");
    c.width = int(film->GetInt("width", 768));
    c.height = int(film->GetInt("height", 576));
    if (c.width <= 0 || c.height <= 0 || c.width > 65536 || c.height > 65536)
      film->Fail("width and height must be in 1..65536");
    if (film->Has("crop_width") || film->Has("crop_height") || film->Has("crop_offset_x") ||
        film->Has("crop_offset_y"))
      ctx.Unsupported(*film, "crop windows are not supported");
    for (const auto& f : film->TakeChildren("rfilter")) r.filter = BuildFilter(*f, ctx);
    IgnoreCosmetic(*film, {"banner", "pixel_format", "file_format", "component_format",
                           "high_quality_edges", "attach_log", "gamma", "exposure",
                           "tonemap_method", "crop_width", "crop_height", "crop_offset_x",
                           "crop_offset_y"});
    ctx.CheckUnused(*film);
  }
  for (const auto& smp : s.TakeChildren("sampler")) {
    int64_t spp = smp->GetInt("sample_count", 4);
    if (spp <= 0 || spp > (1 << 24)) smp->Fail("sample_count must be in 1..2^24");
    r.spp = int(spp);
    if (smp->Has("seed")) r.seed = uint64_t(smp->GetInt("seed", 0));
    if (smp->type != "independent")
      spdlog::info("{}: sampler '{}': bdlc draws independent samples", smp->loc.str(), smp->type);
    IgnoreCosmetic(*smp, {"dimension", "scramble", "jitter"});
    ctx.CheckUnused(*smp);
  }
  ctx.CheckUnused(s);
  return r;
}

Color GetRadiance(const SceneObject& o, const std::string& name, Color def) {
  Color c = o.GetColor(name, def);
  if (!c.IsFinite() || c.r < 0 || c.g < 0 || c.b < 0) o.Fail(name + " must be finite and >= 0");
  return c;
}

std::vector<std::unique_ptr<Light>> BuildEmitter(const SceneObject& e, BuildContext& ctx) {
  std::unique_ptr<Light> light;
  Transform to_world = e.GetTransform("to_world");
  if (e.type == "point") {
    Vec3 p = e.Has("position") ? e.GetVector("position", Vec3(0)) : to_world.Point(Vec3(0));
    light = std::make_unique<PointLight>(p, GetRadiance(e, "intensity", Color(1.f)));
  } else if (e.type == "spot") {
    float cutoff = e.GetFloat("cutoff_angle", 20.f);
    float beam = e.GetFloat("beam_width", cutoff * 0.75f);
    if (!(cutoff > 0 && cutoff <= 90) || !(beam > 0)) e.Fail("angles must be in (0, 90] degrees");
    Vec3 axis = to_world.Vector(Vec3(0, 0, 1));
    if (!(Length(axis) > 0)) e.Fail("to_world collapses the spot direction");
    light = std::make_unique<SpotLight>(to_world.Point(Vec3(0)), Frame::FromNormal(Normalize(axis)),
                                        GetRadiance(e, "intensity", Color(1.f)), cutoff, beam);
  } else if (e.type == "directional") {
    Vec3 d = e.Has("direction") ? e.GetVector("direction", Vec3(0, 0, 1))
                                : to_world.Vector(Vec3(0, 0, 1));
    if (!(Length(d) > 0)) e.Fail("direction is zero");
    light = std::make_unique<DirectionalLight>(d, GetRadiance(e, "irradiance", Color(1.f)));
  } else if (e.type == "constant") {
    light = std::make_unique<ConstantLight>(GetRadiance(e, "radiance", Color(1.f)));
  } else if (e.type == "envmap") {
    std::string file = ctx.ResolvePath(e, e.GetString("filename", ""));
    Image image = ReadImage(file);
    for (const Color& c : image.pixels)
      if (!c.IsFinite() || c.r < 0 || c.g < 0 || c.b < 0)
        e.Fail("environment map '" + file + "' has negative or non-finite texels");
    float scale = e.GetFloat("scale", 1.f);
    if (!(scale >= 0) || !std::isfinite(scale)) e.Fail("scale must be finite and >= 0");
    light = std::make_unique<EnvironmentMapLight>(std::move(image), to_world, scale);
  } else if (e.type == "sun" || e.type == "sky" || e.type == "sunsky") {
    std::vector<std::unique_ptr<Light>> lights = BuildDaylight(e);
    IgnoreCosmetic(e, {"sampling_weight"});
    ctx.CheckUnused(e);
    return lights;
  } else {
    ctx.Unsupported(e, "emitter type '" + e.type + "' is not supported yet");
    return {};
  }
  IgnoreCosmetic(e, {"sampling_weight"});
  ctx.CheckUnused(e);
  std::vector<std::unique_ptr<Light>> lights;
  lights.push_back(std::move(light));
  return lights;
}

std::optional<Shape> BuildShape(const SceneObject& o, BuildContext& ctx, MediumFactory& media) {
  Shape shape;
  shape.name = o.Describe() + " at " + o.loc.str();
  Transform to_world = o.GetTransform("to_world");
  if (to_world.IsSingular()) o.Fail("to_world is singular");
  bool flip = o.GetBool("flip_normals", false);
  if (o.type == "sphere") {
    Sphere s;
    Vec3 c = o.GetVector("center", Vec3(0));
    float r = o.GetFloat("radius", 1.f);
    // A sphere under to_world must stay a sphere: uniform scale only.
    Vec3 ax = to_world.Vector(Vec3(1, 0, 0)), ay = to_world.Vector(Vec3(0, 1, 0)),
         az = to_world.Vector(Vec3(0, 0, 1));
    float sx = Length(ax), sy = Length(ay), sz = Length(az);
    if (std::abs(sx - sy) > 1e-4f * sx || std::abs(sx - sz) > 1e-4f * sx)
      o.Fail("to_world scales the sphere non-uniformly (use a mesh)");
    s.center = to_world.Point(c);
    s.radius = r * sx;
    s.flip_normals = flip;
    if (!(s.radius > 0) || !std::isfinite(s.radius) || !IsFinite(s.center))
      o.Fail("radius must be positive and the centre finite");
    shape.geometry = s;
  } else {
    TriangleMesh mesh;
    bool face_normals = false;
    if (o.type == "obj" || o.type == "ply" || o.type == "serialized") {
      std::string file = ctx.ResolvePath(o, o.GetString("filename", ""));
      if (o.type == "obj") {
        mesh = LoadObj(file);
        // Mitsuba flips v by default (OBJ's origin is bottom-left).
        if (o.GetBool("flip_tex_coords", true))
          for (Vec2& uv : mesh.uvs) uv.y = 1 - uv.y;
      } else if (o.type == "ply") {
        mesh = LoadPly(file);
      } else {
        mesh = LoadSerialized(file, int(o.GetInt("shape_index", 0)));
      }
      shape.name = o.type + " '" + std::filesystem::path(file).filename().string() + "' (" +
                   o.loc.str() + ")";
      face_normals = o.GetBool("face_normals", false);
    } else if (o.type == "rectangle") {
      mesh = MakeRectangle();
    } else if (o.type == "cube") {
      mesh = MakeCube();
    } else if (o.type == "disk") {
      mesh = MakeDisk();
    } else {
      ctx.Unsupported(o, "shape type '" + o.type + "' is not supported yet");
      return std::nullopt;
    }
    for (Vec3& p : mesh.positions) p = to_world.Point(p);
    for (Vec3& n : mesh.normals) n = to_world.Normal(n);
    if (to_world.SwapsHandedness()) {
      // Keep the geometric normal where the transformed shading normal is.
      for (size_t t = 0; t < mesh.TriangleCount(); ++t)
        std::swap(mesh.indices[3 * t + 1], mesh.indices[3 * t + 2]);
    }
    size_t dropped = RemoveDegenerateTriangles(&mesh);
    if (dropped) spdlog::debug("{}: dropped {} degenerate triangles", shape.name, dropped);
    if (mesh.indices.empty()) {
      spdlog::warn("{}: no triangles left after removing degenerate ones; skipped", shape.name);
      return std::nullopt;
    }
    if (face_normals || o.type == "rectangle" || o.type == "cube" || o.type == "disk") {
      mesh.normals.clear();
    } else if (mesh.normals.empty()) {
      ComputeVertexNormals(&mesh);
    } else {
      for (Vec3& n : mesh.normals) {
        float l = Length(n);
        n = l > 0 && std::isfinite(l) ? n / l : Vec3(0);
      }
    }
    if (flip) mesh.FlipNormals();
    shape.geometry = std::move(mesh);
  }
  // Media on either side (MEDIA.md §1).
  shape.interior = media.Named(o, "interior");
  shape.exterior = media.Named(o, "exterior");
  // Material: a nested <bsdf>, a <ref> to one, or a named 'bsdf' property.
  std::vector<std::shared_ptr<SceneObject>> bsdfs = o.TakeChildren("bsdf");
  if (auto named = o.GetObject("bsdf")) bsdfs.push_back(named);
  if (bsdfs.size() > 1) o.Fail("has more than one BSDF");
  if (!bsdfs.empty() && bsdfs[0]->type == "null") {
    // Index-matched: not a vertex (Shape::bsdf).
    ctx.CheckUnused(*bsdfs[0]);
  } else if (bsdfs.empty() && ctx.version_major() < 2 && shape.IsMediumTransition()) {
    // Mitsuba 0.6 gives a medium transition without a BSDF the null one.
  } else if (bsdfs.empty()) {
    shape.bsdf = std::make_shared<Diffuse>(MakeConstant(Color(0.5f)));
  } else {
    BuildContext::Surface surface = ctx.GetSurface(bsdfs[0]);
    shape.bsdf = surface.bsdf;
    // The finest level: the ray caster knows no footprint (and needs none
    // to be deterministic); a coloured opacity counts by its mean.
    if (surface.opacity)
      shape.opacity = [opacity = surface.opacity](Vec2 uv) { return opacity->Eval({uv, 0}).Average(); };
    if (shape.opacity && shape.sphere())
      o.Fail("a mask on a sphere is not supported (use a mesh: obj, ply or serialized)");
    shape.shading_normal = std::move(surface.shading_normal);
  }
  // Mitsuba 0.6's subsurface scattering on the shape: our subsurface
  // material in place of its BSDF (dipole_fit.h).
  std::vector<std::shared_ptr<SceneObject>> subsurface = o.TakeChildren("subsurface");
  if (subsurface.size() > 1) o.Fail("has more than one <subsurface>");
  if (!subsurface.empty()) shape.bsdf = ctx.GetDipole(*subsurface[0], bsdfs.empty() ? nullptr : bsdfs[0].get());
  return shape;
}

std::unique_ptr<Scene> Build(const ParsedScene& parsed, const SceneLoadOptions& options) {
  BuildContext ctx(options.lenient, parsed.version_major, parsed.directory, parsed.search_paths,
                   options.allow_files, options.locate);
  const SceneObject& root = *parsed.root;
  auto sensors = root.TakeChildren("sensor");
  if (sensors.empty()) root.Fail("the scene has no <sensor>");
  if (sensors.size() > 1)
    spdlog::warn("{}: the scene has {} sensors; rendering the first", root.loc.str(), sensors.size());
  // The sensor's medium is built once the scene exists to hold it.
  std::vector<std::shared_ptr<SceneObject>> sensor_media = sensors[0]->TakeChildren("medium");
  if (sensor_media.size() > 1) sensors[0]->Fail("has more than one medium");
  SensorResult sensor = BuildSensor(*sensors[0], ctx);
  auto scene = std::make_unique<Scene>(sensor.camera, sensor.filter);
  MediumFactory media(ctx, *scene);
  if (!sensor_media.empty()) scene->SetCameraMedium(media.Get(sensor_media[0]));
  scene->hints().spp = sensor.spp;
  scene->hints().seed = sensor.seed;

  for (const auto& integrator : root.TakeChildren("integrator")) {
    // bdlc's method is chosen on the command line; the path depth settings
    // carry over, anything else of a foreign integrator is informational.
    scene->hints().max_depth = int(integrator->GetInt("max_depth", -1));
    scene->hints().rr_depth = int(integrator->GetInt("rr_depth", 5));
    if (scene->hints().max_depth < -1 || scene->hints().max_depth == 0)
      integrator->Fail("max_depth must be -1 (unbounded) or >= 1");
    if (scene->hints().rr_depth < 1) integrator->Fail("rr_depth must be >= 1");
    for (const std::string& u : integrator->Unused())
      spdlog::debug("{}: integrator '{}': not used by bdlc: {}", integrator->loc.str(),
                    integrator->type, u);
  }
  for (const auto& obj : root.TakeChildren("shape")) {
    std::optional<Shape> shape = BuildShape(*obj, ctx, media);
    std::vector<std::shared_ptr<SceneObject>> emitters = obj->TakeChildren("emitter");
    if (auto named = obj->GetObject("emitter")) emitters.push_back(named);
    if (!shape) continue;
    if (emitters.size() > 1) obj->Fail("has more than one emitter");
    uint32_t index = scene->AddShape(std::move(*shape));
    if (!emitters.empty()) {
      const SceneObject& e = *emitters[0];
      if (e.type != "area") e.Fail("only 'area' emitters can be attached to a shape");
      if (!scene->shapes()[index].bsdf)
        e.Fail("an emitter on a shape with a null (index-matched) BSDF: give the shape a BSDF");
      if (scene->shapes()[index].opacity)
        e.Fail("an emitter on a masked shape: a mask makes a surface partly transparent, and emitted light "
               "would then have to pass through it (remove the mask or the emitter)");
      Color radiance = GetRadiance(e, "radiance", Color(1.f));
      ctx.CheckUnused(e);
      if (!radiance.IsBlack()) scene->AddAreaLight(index, radiance);
    }
    ctx.CheckUnused(*obj);
  }
  for (const auto& e : root.TakeChildren("emitter")) {
    if (e->type == "area") {
      // Defined at top level for reference by shapes; used there.
      if (e->id.empty()) e->Fail("an area emitter must be nested in (or referenced by) a shape");
      continue;
    }
    int medium = media.Child(*e);
    for (auto& light : BuildEmitter(*e, ctx)) {
      if (medium >= 0) {
        if (light->IsInfinite())
          e->Fail("a light at infinity cannot sit in a medium (Mitsuba's neither): remove the <medium>");
        scene->SetLightMedium(light.get(), medium);
      }
      scene->AddLight(std::move(light));
    }
  }
  // Top-level BSDFs and textures exist to be referenced; anything else left
  // over is an element bdlc did not understand.
  root.TakeChildren("bsdf");
  root.TakeChildren("texture");
  root.TakeChildren("medium");
  ctx.CheckUnused(root);
  std::string skipped = ctx.ReportSkipped();
  if (scene->lights().empty() && !skipped.empty())
    root.Fail("no light is left after skipping what bdlc does not support (" + skipped + ")");
  if (scene->lights().empty())
    root.Fail("the scene has no light: give it an emitter (area, point, spot, directional, constant, envmap, sun, sky, sunsky)");
  if (ctx.texture_footprints()) scene->EnableTextureFootprints();
  return scene;
}

}  // namespace

std::unique_ptr<Scene> LoadScene(const std::string& path, const SceneLoadOptions& options) {
  XmlParseOptions xo{options.defines, options.lenient, options.allow_files, options.locate};
  ParsedScene parsed = ParseMitsubaXmlFile(path, xo);
  return Build(parsed, options);
}

std::unique_ptr<Scene> LoadSceneFromString(const std::string& xml, const std::string& name,
                                           const std::string& directory,
                                           const SceneLoadOptions& options) {
  XmlParseOptions xo{options.defines, options.lenient, options.allow_files, options.locate};
  ParsedScene parsed = ParseMitsubaXmlString(xml, name, directory, xo);
  return Build(parsed, options);
}

}  // namespace bdlc
