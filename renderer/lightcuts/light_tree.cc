#include "renderer/lightcuts/light_tree.h"

#include <algorithm>
#include <numeric>

#include "renderer/core/rng.h"

namespace bdlc {
namespace {

// The probability of descending into the left child, from intensities.
float LeftProbability(const LightNode& l, const LightNode& r) {
  float a = l.I.Luminance(), b = r.I.Luminance();
  if (!(a + b > 0)) return 0.5f;
  return a / (a + b);
}

float HashToUnit(uint32_t node, uint32_t set) {
  return float(Mix64((uint64_t(node) << 32) | set) >> 40) * 0x1p-24f;
}

bool Oriented(VplKind k) { return k == VplKind::kSurface || k == VplKind::kCosine; }

}  // namespace

LightTree::LightTree(const std::vector<Vpl>& vpls) {
  std::vector<uint32_t> finite, infinite;
  Bounds3 b;
  for (uint32_t i = 0; i < vpls.size(); ++i) {
    if (vpls[i].kind == VplKind::kInfinite) {
      infinite.push_back(i);
    } else {
      finite.push_back(i);
      b.Extend(vpls[i].p);
    }
  }
  // A unit of normal difference counts like an eighth of the scene's size:
  // clusters prefer spatial coherence, but split sharply differing normals.
  float scale = b.Empty() ? 1.f : 0.125f * Length(b.Diagonal());
  nodes_.reserve(2 * vpls.size());
  if (!finite.empty()) finite_root_ = Build(vpls, finite.data(), uint32_t(finite.size()), false, scale);
  if (!infinite.empty())
    infinite_root_ = Build(vpls, infinite.data(), uint32_t(infinite.size()), true, 1.f);
}

uint32_t LightTree::Build(const std::vector<Vpl>& vpls, uint32_t* idx, uint32_t n, bool infinite,
                          float direction_scale) {
  uint32_t id = uint32_t(nodes_.size());
  nodes_.emplace_back();
  if (n == 1) {
    const Vpl& v = vpls[idx[0]];
    LightNode& node = nodes_[id];
    node.lo = node.hi = infinite ? v.n : v.p;
    node.I = v.I;
    node.vpl = node.rep = idx[0];
    node.count = 1;
    node.leaf = 1;
    node.infinite = infinite;
    return id;
  }
  // The key of a VPL: position (finite) and scaled normal (oriented kinds),
  // or its direction (infinite). Split at the median of the widest axis.
  auto key = [&](uint32_t i, int axis) -> float {
    const Vpl& v = vpls[i];
    if (infinite) return axis < 3 ? v.n[axis] : 0.f;
    if (axis < 3) return v.p[axis];
    return Oriented(v.kind) ? v.n[axis - 3] * direction_scale : 0.f;
  };
  int dims = infinite ? 3 : 6;
  int best = 0;
  float best_extent = -1;
  for (int a = 0; a < dims; ++a) {
    float lo = kInfinity, hi = -kInfinity;
    for (uint32_t k = 0; k < n; ++k) {
      float x = key(idx[k], a);
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
    if (hi - lo > best_extent) {
      best_extent = hi - lo;
      best = a;
    }
  }
  uint32_t mid = n / 2;
  std::nth_element(idx, idx + mid, idx + n, [&](uint32_t a, uint32_t b) {
    float ka = key(a, best), kb = key(b, best);
    return ka < kb || (ka == kb && a < b);  // total order: the same tree every run
  });
  uint32_t left = Build(vpls, idx, mid, infinite, direction_scale);
  uint32_t right = Build(vpls, idx + mid, n - mid, infinite, direction_scale);
  LightNode& node = nodes_[id];
  const LightNode& l = nodes_[left];
  const LightNode& r = nodes_[right];
  node.lo = Min(l.lo, r.lo);
  node.hi = Max(l.hi, r.hi);
  node.I = l.I + r.I;
  node.left = left;
  node.right = right;
  node.count = l.count + r.count;
  node.infinite = infinite;
  node.rep = HashToUnit(id, 0) < LeftProbability(l, r) ? l.rep : r.rep;
  return id;
}

LightTree LightTree::FromNodes(std::vector<LightNode> nodes, uint32_t finite_root,
                               uint32_t infinite_root) {
  LightTree t;
  t.nodes_ = std::move(nodes);
  t.finite_root_ = finite_root;
  t.infinite_root_ = infinite_root;
  return t;
}

uint32_t LightTree::Representative(uint32_t node, uint32_t set) const {
  if (set == 0) return nodes_[node].rep;
  for (;;) {
    const LightNode& n = nodes_[node];
    if (n.leaf) return n.vpl;
    node = HashToUnit(node, set) < LeftProbability(nodes_[n.left], nodes_[n.right]) ? n.left : n.right;
  }
}

}  // namespace bdlc
