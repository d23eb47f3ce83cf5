// The numerical hard cases every method must render finite and near the
// path tracer (issue 10): extreme gloss (Phong 10^4, Ward α 0.005, GGX α
// 0.001), a mirror chain, grazing eye rays, an emitter seen only through
// glass, scene scales 10^-3 and 10^5. Each is a small closed box with a
// diffuse area light under its ceiling, plus the case's shapes.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "renderer/scene/scene.h"

namespace bdlc::test {

struct HardCase {
  const char* name;
  std::string body;         // the shapes besides the box and its light
  std::string camera;       // lookat
  float scale = 1;          // of the whole scene
  // bdlc and bdlc-kk: the energy they keep at the least, bdlc-kk's at most
  // (bdlc_test says why each case loses what it does).
  double floor_bdlc = 0.9, floor_kk = 0.9;
  double ceiling_kk = 1.06;
  int eye_paths = 8;  // more where caustics are rendered by BSDF sampling alone
};

// The case's scene at res × res pixels.
std::unique_ptr<Scene> HardScene(const HardCase& c, int res);

const std::vector<HardCase>& HardCases();

}  // namespace bdlc::test
