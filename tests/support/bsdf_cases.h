// The BSDF configurations every material test runs over.
#pragma once

#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "renderer/materials/bsdf.h"

namespace bdlc::test {

struct BsdfCase {
  std::string name;
  std::function<std::shared_ptr<Bsdf>()> make;
  float lobe_width;  // radians, for the chi-square binning
  bool transmits = false;
};

inline void PrintTo(const BsdfCase& c, std::ostream* os) { *os << c.name; }

// Every non-delta material, from broad to extremely sharp lobes.
std::vector<BsdfCase> Cases();

}  // namespace bdlc::test
