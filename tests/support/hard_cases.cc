#include "tests/support/hard_cases.h"

#include "tests/support/test_scenes.h"

namespace bdlc::test {
namespace {

const std::string kDown = R"(<lookat origin="0,0.3,0.95" target="0,-1,-0.6" up="0,1,0"/>)";
std::string Sphere(const std::string& bsdf, float scale = 1) {
  std::string s = std::to_string(scale);
  return R"(<shape type="sphere"><point name="center" x=")" + std::to_string(0.3f * scale) +
         R"(" y=")" + std::to_string(-0.5f * scale) + R"(" z=")" + std::to_string(-0.2f * scale) +
         R"("/><float name="radius" value=")" + std::to_string(0.4f * scale) + R"("/>)" + bsdf +
         "</shape>";
}

}  // namespace

std::unique_ptr<Scene> HardScene(const HardCase& c, int res) {
  std::string s = std::to_string(c.scale);
  std::string body = R"(
    <shape type="cube"><boolean name="flip_normals" value="true"/>
      <transform name="to_world"><scale value=")" + s + R"("/></transform>
      <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.6, 0.5"/></bsdf></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.25"/>
      <rotate x="1" angle="90"/><translate y="0.98"/><scale value=")" + s + R"("/></transform>
      <emitter type="area"><rgb name="radiance" value="10"/></emitter></shape>)" + c.body;
  // The near clip plane scales with the scene, or a 10^-3 box is all clipped.
  std::string near_clip = R"(<float name="near_clip" value=")" + std::to_string(1e-2f * c.scale) + R"("/>)";
  return test::LoadXml(test::SceneXml(body, res, res, c.camera, 70, near_clip));
}

const std::vector<HardCase>& HardCases() {
  static const std::vector<HardCase> kCases = {
        HardCase{"phong_exponent_1e4",
                 Sphere(R"(<bsdf type="phong"><float name="exponent" value="10000"/>
                   <rgb name="diffuse_reflectance" value="0.05"/><rgb name="specular_reflectance" value="0.5"/></bsdf>)"),
                 kDown, 1, 0.94, 0.96},
        HardCase{"ward_alpha_0_005",
                 Sphere(R"(<bsdf type="ward"><float name="alpha_u" value="0.005"/><float name="alpha_v" value="0.005"/>
                   <rgb name="diffuse_reflectance" value="0.05"/><rgb name="specular_reflectance" value="0.5"/></bsdf>)"),
                 kDown, 1, 0.91, 0.98},
        HardCase{"ggx_alpha_0_001",
                 Sphere(R"(<bsdf type="roughconductor"><string name="distribution" value="ggx"/>
                   <float name="alpha" value="0.001"/></bsdf>)"),
                 kDown, 1, 0.86, 0.95},
        HardCase{"mirror_chain",
                 R"(<shape type="rectangle"><transform name="to_world"><scale value="0.5"/><rotate y="1" angle="60"/>
                      <translate x="-0.5" y="-0.4"/></transform><bsdf type="conductor"/></shape>
                    <shape type="rectangle"><transform name="to_world"><scale value="0.5"/><rotate y="1" angle="-60"/>
                      <translate x="0.5" y="-0.4"/></transform><bsdf type="conductor"/></shape>)",
                 kDown, 1, 0.66, 0.95, 1.06, 128},
        HardCase{"grazing_eye_rays", Sphere(R"(<bsdf type="diffuse"/>)"),
                 R"(<lookat origin="0,-0.98,0.95" target="0,-0.99,-1" up="0,1,0"/>)", 1, 0.95, 0.95},
        HardCase{"emitter_seen_only_through_glass",
                 R"(<shape type="rectangle"><transform name="to_world"><scale value="0.6"/>
                      <translate z="-0.3"/></transform><bsdf type="dielectric"/></shape>
                    <shape type="rectangle"><transform name="to_world"><scale value="0.1"/>
                      <translate z="-0.9"/></transform><emitter type="area"><rgb name="radiance" value="20"/></emitter></shape>)",
                 R"(<lookat origin="0,0,0.95" target="0,0,-1" up="0,1,0"/>)", 1, 0.78, 0.95, 1.06, 128},
        HardCase{"scale_1e_minus3",
                 Sphere(R"(<bsdf type="ward"><float name="alpha_u" value="0.05"/><float name="alpha_v" value="0.05"/></bsdf>)", 1e-3f),
                 R"(<lookat origin="0,0.0003,0.00095" target="0,-0.001,-0.0006" up="0,1,0"/>)", 1e-3f, 0.95, 0.95},
        HardCase{"scale_1e5",
                 Sphere(R"(<bsdf type="ward"><float name="alpha_u" value="0.05"/><float name="alpha_v" value="0.05"/></bsdf>)", 1e5f),
                 R"(<lookat origin="0,30000,95000" target="0,-100000,-60000" up="0,1,0"/>)", 1e5f, 0.93, 0.94}};
  return kCases;
}

}  // namespace bdlc::test
