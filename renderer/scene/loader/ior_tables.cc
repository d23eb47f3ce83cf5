#include "renderer/scene/loader/ior_tables.h"

#include <utility>

namespace bdlc {
namespace {

// Mitsuba 0.6/3, src/libcore/ior.cpp (from the CRC Handbook).
const std::pair<const char*, float> kIors[] = {
    {"vacuum", 1.0f},           {"helium", 1.00004f},         {"hydrogen", 1.00013f},
    {"air", 1.000277f},         {"carbon dioxide", 1.00045f}, {"water", 1.333f},
    {"acetone", 1.36f},         {"ethanol", 1.361f},          {"carbon tetrachloride", 1.461f},
    {"glycerol", 1.4729f},      {"benzene", 1.501f},          {"silicone oil", 1.52045f},
    {"bromine", 1.661f},        {"water ice", 1.31f},         {"fused quartz", 1.458f},
    {"pyrex", 1.47f},           {"acrylic glass", 1.49f},     {"polypropylene", 1.49f},
    {"bk7", 1.5046f},           {"sodium chloride", 1.544f},  {"amber", 1.55f},
    {"pet", 1.575f},            {"diamond", 2.419f},
};

// Spectral eta/k of common metals integrated to linear Rec. 709 RGB (the
// values Mitsuba's RGB mode produces from its spectral tables).
struct Metal {
  const char* name;
  Color eta, k;
};
const Metal kMetals[] = {
    {"Ag", {0.155265f, 0.116723f, 0.138342f}, {4.82835f, 3.12225f, 2.14696f}},
    {"Al", {1.65746f, 0.880369f, 0.521229f}, {9.22387f, 6.26952f, 4.837f}},
    {"Au", {0.143119f, 0.374957f, 1.44248f}, {3.98316f, 2.38572f, 1.60322f}},
    {"Cu", {0.200438f, 0.924033f, 1.10221f}, {3.91295f, 2.45285f, 2.14219f}},
    {"Cr", {4.36968f, 2.9167f, 1.6547f}, {5.20643f, 4.23136f, 3.75495f}},
};

}  // namespace

std::optional<float> LookupIor(const std::string& name) {
  for (const auto& [n, v] : kIors)
    if (name == n) return v;
  return std::nullopt;
}

std::optional<ConductorIor> LookupConductor(const std::string& name) {
  if (name == "none") return ConductorIor{Color(0.f), Color(1.f), true};
  for (const Metal& m : kMetals)
    if (name == m.name) return ConductorIor{m.eta, m.k, false};
  return std::nullopt;
}

std::string ConductorNames() {
  std::string s = "none";
  for (const Metal& m : kMetals) s += std::string(", ") + m.name;
  return s;
}

}  // namespace bdlc
