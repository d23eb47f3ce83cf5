// The built-in default scene. Geometry: the Cornell box as measured by the
// Cornell Program of Computer Graphics (the data of Mitsuba's cbox), light
// lowered 0.1 below the ceiling so the two never coincide. Colours: the RGB
// conversion of the measured spectra used by Mitsuba 3's cbox-rgb.
#include "renderer/materials/diffuse.h"
#include "renderer/materials/ward.h"
#include "renderer/scene/loader/scene_loader.h"

namespace bdlc {
namespace {

TriangleMesh Quad(Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
  TriangleMesh m;
  m.positions = {a, b, c, d};
  m.indices = {0, 1, 2, 2, 3, 0};
  return m;
}

void Append(TriangleMesh* dst, const TriangleMesh& src) {
  uint32_t base = uint32_t(dst->positions.size());
  dst->positions.insert(dst->positions.end(), src.positions.begin(), src.positions.end());
  for (uint32_t i : src.indices) dst->indices.push_back(base + i);
}

// A block standing on the floor, from its four top corners in the order
// that makes the top face up; the sides face outward (diffuse is one-sided).
TriangleMesh Block(const Vec3 (&top)[4]) {
  TriangleMesh m = Quad(top[0], top[1], top[2], top[3]);
  for (int i = 0; i < 4; ++i) {
    Vec3 a = top[i], b = top[(i + 1) % 4];
    Append(&m, Quad(Vec3(a.x, 0, a.z), Vec3(b.x, 0, b.z), b, a));
  }
  return m;
}

}  // namespace

std::unique_ptr<Scene> MakeBuiltinScene() {
  CameraParams cam;
  cam.width = cam.height = 512;
  cam.fov_deg = 39.3077f;
  cam.fov_axis = CameraParams::FovAxis::kSmaller;
  cam.near_clip = 10;
  cam.to_world = Transform::LookAt({278, 273, -800}, {278, 273, -799}, {0, 1, 0});
  auto scene = std::make_unique<Scene>(cam, PixelFilter::Box());
  scene->hints().spp = 64;

  auto diffuse = [](Color c) { return std::make_shared<Diffuse>(MakeConstant(c)); };
  auto white = diffuse({0.885809f, 0.698859f, 0.666422f});
  auto red = diffuse({0.570068f, 0.0430135f, 0.0443706f});
  auto green = diffuse({0.105421f, 0.37798f, 0.076425f});
  auto ward = std::make_shared<Ward>(MakeConstant(Color(0.03f)), MakeConstant(Color(0.22f)),
                                     0.015f, 0.015f, WardVariant::kBalanced);

  auto add = [&](const char* name, TriangleMesh mesh, std::shared_ptr<const Bsdf> bsdf) {
    Shape s;
    s.name = std::string("builtin ") + name;
    s.geometry = std::move(mesh);
    s.bsdf = std::move(bsdf);
    return scene->AddShape(std::move(s));
  };
  add("floor", Quad({552.8f, 0, 0}, {0, 0, 0}, {0, 0, 559.2f}, {549.6f, 0, 559.2f}), white);
  add("ceiling", Quad({556, 548.8f, 0}, {556, 548.8f, 559.2f}, {0, 548.8f, 559.2f}, {0, 548.8f, 0}),
      white);
  add("back", Quad({549.6f, 0, 559.2f}, {0, 0, 559.2f}, {0, 548.8f, 559.2f}, {556, 548.8f, 559.2f}),
      white);
  add("green wall", Quad({0, 0, 559.2f}, {0, 0, 0}, {0, 548.8f, 0}, {0, 548.8f, 559.2f}), green);
  add("red wall", Quad({552.8f, 0, 0}, {549.6f, 0, 559.2f}, {556, 548.8f, 559.2f}, {556, 548.8f, 0}),
      red);
  const Vec3 short_top[4] = {{130, 165, 65}, {82, 165, 225}, {240, 165, 272}, {290, 165, 114}};
  add("short block", Block(short_top), white);
  const Vec3 tall_top[4] = {{423, 330, 247}, {265, 330, 296}, {314, 330, 456}, {472, 330, 406}};
  add("tall block", Block(tall_top), white);

  Shape ball;
  ball.name = "builtin ward ball";
  ball.geometry = Sphere{{186, 165 + 80, 168.5f}, 80, false};
  ball.bsdf = ward;
  scene->AddShape(std::move(ball));

  uint32_t light = add(
      "light", Quad({343, 548.7f, 227}, {343, 548.7f, 332}, {213, 548.7f, 332}, {213, 548.7f, 227}),
      diffuse({0.936461f, 0.740433f, 0.705267f}));
  scene->AddAreaLight(light, {18.387f, 10.9873f, 2.75357f});
  return scene;
}

}  // namespace bdlc
