#include "renderer/lightcuts/gather_tree.h"

#include <algorithm>
#include <cmath>

#include "renderer/core/rng.h"
#include "renderer/materials/bsdf.h"

namespace bdlc {

GatherTree::GatherTree(const std::vector<Vps>& vps, uint64_t seed) {
  order_.resize(vps.size());
  for (uint32_t i = 0; i < order_.size(); ++i) order_[i] = i;
  lobe_.resize(vps.size());
  for (size_t i = 0; i < vps.size(); ++i) {
    const Vps& v = vps[i];
    if (v.InMedium()) continue;  // bounded by its phase function, as a lobeless member
    std::optional<LobeBound> b =
        v.hit.bsdf->BoundingLobe(v.wo, BsdfContext{v.hit.uv, Transport::kRadiance, v.hit.uv_width});
    if (!b) continue;
    // Scaled by P_{j−1} (1 for a first VPS); m_cap does the min with Γ_j.
    float scale = float(v.weights.p_prev) / v.alpha_m;
    b->cosine *= scale;
    b->peak *= scale;
    b->axis = v.hit.frame.ToWorld(b->axis);
    // NaN or infinite: bound member by member.
    if (std::isfinite(b->cosine) && std::isfinite(b->peak) && b->rate >= 0) lobe_[i] = b;
  }
  nodes_.reserve(2 * vps.size());
  if (vps.empty()) return;
  Build(vps, 0, uint32_t(vps.size()));
  key_.resize(nodes_.size());
  for (uint32_t i = 0; i < nodes_.size(); ++i) key_[i] = HashCombine(seed, i);
  cdf_.assign(order_.size() + 1, 0.f);
  for (size_t k = 0; k < order_.size(); ++k) cdf_[k + 1] = cdf_[k] + vps[order_[k]].S.Luminance();
  position_.resize(order_.size());
  for (uint32_t k = 0; k < order_.size(); ++k) position_[order_[k]] = k;
  // A node's lobeless members are contiguous in the tree order: index them
  // by the count of lobeless members before each position.
  std::vector<uint32_t> before(order_.size() + 1, 0);
  for (size_t k = 0; k < order_.size(); ++k) {
    bool lobeless = !lobe_[order_[k]];
    before[k + 1] = before[k] + lobeless;
    if (lobeless) lobeless_.push_back(order_[k]);
  }
  for (GatherNode& n : nodes_) {
    n.lobeless_first = before[n.first];
    n.lobeless_count = before[n.first + n.count] - before[n.first];
  }
  std::vector<std::optional<LobeBound>>().swap(lobe_);
  BuildMaps(vps);
}

float MaxMaterialOverCone(const Vps& v, const Cone& world) {
  if (v.InMedium()) return float(v.weights.FoldMaterialBound(v.phase_fn->MaxEvalOverCone(v.wo_world, world, v.phase)));
  float m = v.hit.bsdf->MaxEvalOverCone(v.wo, world.WithAxis(v.hit.frame.ToLocal(world.axis)),
                                        BsdfContext{v.hit.uv, Transport::kRadiance, v.hit.uv_width}) /
            v.alpha_m;
  return float(v.weights.FoldMaterialBound(m));
}

void GatherTree::BuildMaps(const std::vector<Vps>& vps) {
  // Children come after their parent: build bottom-up. A child without its
  // own map gets a temporary one from its members.
  auto members_map = [&](const GatherNode& n) {
    return CubeMapBound::Build(
        [&](const Cone& c) {
          float m = 0;
          for (uint32_t k = n.lobeless_first; k < n.lobeless_first + n.lobeless_count; ++k)
            m = std::max(m, MaxMaterialOverCone(vps[lobeless_[k]], c));
          return m;
        },
        kMapCells);
  };
  for (size_t i = nodes_.size(); i-- > 0;) {
    GatherNode& n = nodes_[i];
    if (n.leaf || n.lobeless_count < kMapMembers) continue;
    CubeMapBound map;
    for (uint32_t child : {n.left, n.right}) {
      const GatherNode& c = nodes_[child];
      if (c.map != GatherNode::kNoMap) map = CubeMapBound::Max(map, maps_[c.map], kMapCells);
      else if (c.lobeless_count > 0) map = CubeMapBound::Max(map, members_map(c), kMapCells);
    }
    nodes_[i].map = uint32_t(maps_.size());
    maps_.push_back(std::move(map));
  }
}

uint32_t GatherTree::Build(const std::vector<Vps>& vps, uint32_t first, uint32_t count) {
  uint32_t id = uint32_t(nodes_.size());
  nodes_.emplace_back();
  if (count == 1) {
    GatherNode& n = nodes_[id];
    const Vps& v = vps[order_[first]];
    n.lo = n.hi = v.hit.p;
    n.S = v.S;
    n.m_cap = float(v.weights.FoldMaterialBound(kInfinity));
    n.rep = order_[first];
    n.first = first;
    n.count = 1;
    n.leaf = 1;
    n.subsurface = IsSubsurfaceEntry(v);
    if (const std::optional<LobeBound>& b = lobe_[n.rep]) {
      // The cosine lobe is on wo's side of the shading normal (LobeBound).
      Vec3 normal = v.hit.frame.n * (v.wo.z >= 0 ? 1.f : -1.f);
      n.normals = Cone{normal, 1, 0};
      n.lobed = 1;
      n.m_cos = b->cosine;
      if (b->peak > 0) n.lobes[int(b->shape)] = {Cone{b->axis, 1, 0}, b->peak, b->rate};
    }
    return id;
  }
  Bounds3 b;
  for (uint32_t k = first; k < first + count; ++k) b.Extend(vps[order_[k]].hit.p);
  Vec3 extent = b.Diagonal();
  int axis = extent.x > extent.y ? (extent.x > extent.z ? 0 : 2) : (extent.y > extent.z ? 1 : 2);
  uint32_t mid = count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + first + mid,
                   order_.begin() + first + count, [&](uint32_t a, uint32_t c) {
                     float ka = vps[a].hit.p[axis], kc = vps[c].hit.p[axis];
                     return ka < kc || (ka == kc && a < c);
                   });
  uint32_t left = Build(vps, first, mid);
  uint32_t right = Build(vps, first + mid, count - mid);
  GatherNode& n = nodes_[id];
  const GatherNode& l = nodes_[left];
  const GatherNode& r = nodes_[right];
  n.lo = b.lo;
  n.hi = b.hi;
  n.S = l.S + r.S;
  n.left = left;
  n.right = right;
  n.first = first;
  n.count = count;
  n.m_cos = std::max(l.m_cos, r.m_cos);
  n.m_cap = std::max(l.m_cap, r.m_cap);
  n.lobed = l.lobed | r.lobed;
  n.subsurface = l.subsurface | r.subsurface;
  if (l.lobed && r.lobed) n.normals = ConeUnion(l.normals, r.normals);
  else n.normals = l.lobed ? l.normals : r.normals;
  // Per shape: the widest axes, the highest peak, the slowest fall-off.
  for (int s = 0; s < kLobeShapes; ++s) {
    const GatherNode::Lobes &a = l.lobes[s], &b = r.lobes[s];
    if (a.peak > 0 && b.peak > 0)
      n.lobes[s] = {ConeUnion(a.axes, b.axes), std::max(a.peak, b.peak), std::min(a.rate, b.rate)};
    else
      n.lobes[s] = a.peak > 0 ? a : b;
  }
  return id;
}

uint32_t GatherTree::Representative(uint32_t node, uint32_t salt) const {
  const GatherNode& n = nodes_[node];
  // The high bits of (node key ⊕ salt key) times an odd constant: both keys
  // are already mixed, and the product's high bits depend on all of theirs.
  float u = float(((key_[node] ^ Mix64(salt)) * 0xbf58476d1ce4e5b9ull) >> 40) * 0x1p-24f;
  float lo = cdf_[n.first], hi = cdf_[n.first + n.count];
  if (!(hi > lo)) return order_[n.first + std::min(n.count - 1, uint32_t(u * float(n.count)))];
  // The last position whose running sum is ≤ the target: its own interval
  // holds the target, and has width (strength) > 0.
  float target = lo + u * (hi - lo);
  uint32_t at = n.first, len = n.count;
  while (len > 1) {
    uint32_t half = len / 2;
    at = cdf_[at + half] <= target ? at + half : at;
    len -= half;
  }
  return order_[at];
}

}  // namespace bdlc
