#include "renderer/lightcuts/light_tree.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>

#include <tbb/parallel_for.h>

#include "renderer/core/huge_pages.h"
#include "renderer/core/rng.h"

namespace bdlc {
namespace {

// The probability of descending into the left child, from intensities.
float LeftProbability(const LightNode& l, const LightNode& r) {
  float a = l.I.Luminance(), b = r.I.Luminance();
  if (!(a + b > 0)) return 0.5f;
  return a / (a + b);
}

bool Oriented(VplKind k) { return k == VplKind::kSurface || k == VplKind::kCosine; }

}  // namespace


LightTree::LightTree(const std::vector<Vpl>& vpls, float c_d, const std::vector<uint8_t>* glossy,
                     const GlossyBound& glossy_bound, uint32_t map_members,
                     const std::vector<uint8_t>* delta)
    : c_d_(c_d), glossy_(glossy), delta_(delta) {
  std::vector<uint32_t> finite, infinite, subsurface;
  Bounds3 b;
  for (uint32_t i = 0; i < vpls.size(); ++i) {
    if (vpls[i].kind == VplKind::kInfinite) {
      infinite.push_back(i);
    } else if (vpls[i].kind == VplKind::kSubsurfaceEntry) {
      subsurface.push_back(i);
    } else {
      finite.push_back(i);
      b.Extend(vpls[i].p);
    }
  }
  // A unit of normal difference counts like an eighth of the scene's size:
  // clusters prefer spatial coherence, but split sharply differing normals.
  float scale = b.Empty() ? 1.f : 0.125f * Length(b.Diagonal());
  // The split keys: position and scaled normal (oriented kinds), or the
  // direction (at infinity), copied next to their VPL index so that the
  // splits scan and permute contiguous memory.
  auto items_of = [&](const std::vector<uint32_t>& ids, bool at_infinity) {
    std::vector<BuildItem> items(ids.size());
    for (size_t k = 0; k < ids.size(); ++k) {
      const Vpl& v = vpls[ids[k]];
      Vec3 n = v.n;
      BuildItem& it = items[k];
      it.vpl = ids[k];
      for (int a = 0; a < 3; ++a) {
        it.key[a] = at_infinity ? n[a] : v.p[a];
        it.key[a + 3] = !at_infinity && Oriented(v.kind) ? n[a] * scale : 0.f;
      }
    }
    return items;
  };
  nodes_.reserve(2 * vpls.size());
  if (!finite.empty()) {
    std::vector<BuildItem> items = items_of(finite, false);
    finite_root_ = Build(vpls, items.data(), uint32_t(items.size()), false);
  }
  if (!infinite.empty()) {
    std::vector<BuildItem> items = items_of(infinite, true);
    infinite_root_ = Build(vpls, items.data(), uint32_t(items.size()), true);
  }
  if (!subsurface.empty()) {
    std::vector<BuildItem> items = items_of(subsurface, false);
    subsurface_root_ = Build(vpls, items.data(), uint32_t(items.size()), false);
    // Built last: its nodes are the array's tail.
    for (size_t k = subsurface_root_; k < nodes_.size(); ++k) nodes_[k].subsurface = 1;
  }
  if (glossy_ && glossy_bound) BuildMaps(glossy_bound, std::max(map_members, 2u));
  glossy_ = delta_ = nullptr;  // the caller's flags are needed during the build only
  BuildDeltaIntensities();
  BuildDescentSteps();
  BuildRepresentativeTable();
  MoveToHugePages(&nodes_);
  MoveToHugePages(&descent_);
}

void LightTree::BuildMaps(const GlossyBound& bound, uint32_t map_members) {
  // Glossy members and the end of each subtree (nodes are depth first).
  size_t n = nodes_.size();
  std::vector<uint32_t> count(n, 0), end(n, 0);
  for (size_t i = n; i-- > 0;) {
    const LightNode& node = nodes_[i];
    if (node.leaf) {
      count[i] = (*glossy_)[node.rep] != 0;
      end[i] = uint32_t(i + 1);
    } else {
      count[i] = count[i + 1] + count[node.right];
      end[i] = end[node.right];
    }
  }
  auto is_mapped = [&](uint32_t i) { return !nodes_[i].leaf && count[i] >= map_members; };
  // The unmapped children of mapped nodes get a map from their members, in
  // parallel (each is independent: the same maps for any thread count).
  std::vector<uint32_t> from_members;
  for (uint32_t i = 0; i < n; ++i) {
    if (!is_mapped(i)) continue;
    for (uint32_t c : {Left(i), nodes_[i].right})
      if (!is_mapped(c) && count[c] > 0) from_members.push_back(c);
  }
  std::vector<CubeMapBound> member_maps(from_members.size());
  tbb::parallel_for(size_t(0), from_members.size(), [&](size_t t) {
    std::vector<uint32_t> members;
    for (uint32_t k = from_members[t]; k < end[from_members[t]]; ++k)
      if (nodes_[k].leaf && (*glossy_)[nodes_[k].rep]) members.push_back(nodes_[k].rep);
    member_maps[t] = CubeMapBound::Build(bound(members), kMapCells);
  });
  // Bottom-up: a mapped node's map is the max of its children's.
  std::vector<int64_t> map_of(n, -1), member_map_of(n, -1);
  for (size_t t = 0; t < from_members.size(); ++t) member_map_of[from_members[t]] = int64_t(t);
  std::vector<CubeMapBound> maps;
  for (size_t i = n; i-- > 0;) {
    if (!is_mapped(uint32_t(i))) continue;
    CubeMapBound map;
    for (uint32_t c : {Left(uint32_t(i)), nodes_[i].right}) {
      if (map_of[c] >= 0) map = CubeMapBound::Max(map, maps[size_t(map_of[c])], kMapCells);
      else if (member_map_of[c] >= 0)
        map = CubeMapBound::Max(map, member_maps[size_t(member_map_of[c])], kMapCells);
    }
    map_of[i] = int64_t(maps.size());
    maps.push_back(std::move(map));
  }
  mapped_.clear();
  maps_.clear();
  for (uint32_t i = 0; i < n; ++i) {
    if (map_of[i] < 0) continue;
    nodes_[i].mapped = 1;
    nodes_[i].d_hemi = 0;  // only glossy members set it: the map covers them
    mapped_.push_back(i);
    maps_.push_back(std::move(maps[size_t(map_of[i])]));
  }
}

void LightTree::ReorderVpls(std::vector<Vpl>* vpls) {
  std::vector<uint32_t> new_index(vpls->size(), 0);
  std::vector<Vpl> ordered;
  ordered.reserve(vpls->size());
  for (const LightNode& n : nodes_) {
    if (!n.leaf) continue;
    new_index[n.rep] = uint32_t(ordered.size());
    ordered.push_back((*vpls)[n.rep]);
  }
  for (LightNode& n : nodes_) n.rep = new_index[n.rep];
  for (size_t i = 0; i < nodes_.size(); ++i)
    if (nodes_[i].leaf) descent_[i].right = nodes_[i].rep;
  for (uint32_t& v : table_) v = new_index[v];
  *vpls = std::move(ordered);
  MoveToHugePages(vpls);
}

void LightTree::BuildDeltaIntensities() {
  delta_i_.clear();
  // Into flagged subtrees only (Build flags a delta leaf's ancestors; a
  // blob brings its flags), restating each flag from what is below it.
  auto visit = [&](auto&& self, uint32_t node) -> Color {
    LightNode& n = nodes_[node];
    if (!n.delta) return Color();
    Color sum = n.leaf ? n.I : self(self, Left(node)) + self(self, n.right);
    n.delta = sum.Max() > 0;
    if (n.delta) delta_i_.push_back({node, sum.Max()});
    return sum;
  };
  for (uint32_t root : roots())
    if (root != kNone) visit(visit, root);
  std::sort(delta_i_.begin(), delta_i_.end());
}

float LightTree::FlaggedDeltaIntensity(uint32_t node) const {
  auto it = std::lower_bound(delta_i_.begin(), delta_i_.end(), std::pair<uint32_t, float>{node, 0.f});
  return it != delta_i_.end() && it->first == node ? it->second : 0.f;
}

const CubeMapBound* LightTree::MapOf(uint32_t node) const {
  if (!nodes_[node].mapped) return nullptr;
  auto it = std::lower_bound(mapped_.begin(), mapped_.end(), node);
  return it != mapped_.end() && *it == node ? &maps_[size_t(it - mapped_.begin())] : nullptr;
}

size_t LightTree::bytes() const {
  size_t b = nodes_.size() * (sizeof(LightNode) + sizeof(DescentStep)) +
             table_.size() * sizeof(uint32_t) + mapped_.size() * sizeof(uint32_t);
  for (const CubeMapBound& m : maps_) b += m.bytes() + sizeof(CubeMapBound);
  return b;
}

void LightTree::BuildDescentSteps() {
  descent_.resize(nodes_.size());
  for (size_t i = 0; i < nodes_.size(); ++i) {
    const LightNode& n = nodes_[i];
    descent_[i] = n.leaf ? DescentStep{n.rep, -1.f}
                         : DescentStep{n.right, LeftProbability(nodes_[Left(uint32_t(i))], nodes_[n.right])};
  }
}

void LightTree::BuildRepresentativeTable() {
  table_.clear();
  size_t leaves = (nodes_.size() + 1) / 2;
  int max_depth = 0;
  // ≈ 0.7 log2(n): the table costs 2^depth · 64 · 4 bytes ≈ n^0.7 · 256 bytes,
  // a few bytes per VPL at 10^5..10^6, and descents below it cross at most
  // 0.3 log2(n) levels of a small, contiguous subtree.
  while (std::pow(2.0, max_depth + 1) <= std::pow(double(leaves), 0.7)) ++max_depth;
  std::vector<std::pair<uint32_t, int>> stack;
  for (uint32_t root : roots())
    if (root != kNone) stack.push_back({root, 0});
  uint32_t slots = 0;
  while (!stack.empty()) {
    auto [node, depth] = stack.back();
    stack.pop_back();
    LightNode& n = nodes_[node];
    n.slot = 0xffff;
    if (n.leaf || depth >= max_depth || slots >= 0xffff) continue;
    n.slot = uint16_t(slots++);
    stack.push_back({Left(node), depth + 1});
    stack.push_back({n.right, depth + 1});
  }
  table_.resize(size_t(slots) * kTabulatedSets);
  for (uint32_t i = 0; i < nodes_.size(); ++i) {
    if (nodes_[i].slot == 0xffff) continue;
    for (uint32_t s = 0; s < kTabulatedSets; ++s)
      table_[size_t(nodes_[i].slot) * kTabulatedSets + s] = Descend(i, s);
  }
}

uint32_t LightTree::Build(const std::vector<Vpl>& vpls, BuildItem* items, uint32_t n,
                          bool infinite) {
  uint32_t id = uint32_t(nodes_.size());
  nodes_.emplace_back();
  if (n == 1) {
    const Vpl& v = vpls[items[0].vpl];
    LightNode& node = nodes_[id];
    node.lo = node.hi = infinite ? Vec3(v.n) : v.p;
    node.I = v.I;
    node.rep = items[0].vpl;
    node.leaf = 1;
    node.infinite = infinite;
    node.delta = delta_ && (*delta_)[items[0].vpl];
    SetLeafBounds(&node, v, glossy_ ? (*glossy_)[items[0].vpl] : 0);
    return id;
  }
  // Split at the median of the widest key axis (the first of equals).
  int dims = infinite ? 3 : 6;
  float lo[6], hi[6];
  for (int a = 0; a < dims; ++a) lo[a] = kInfinity, hi[a] = -kInfinity;
  for (uint32_t k = 0; k < n; ++k) {
    for (int a = 0; a < dims; ++a) {
      lo[a] = std::min(lo[a], items[k].key[a]);
      hi[a] = std::max(hi[a], items[k].key[a]);
    }
  }
  int best = 0;
  for (int a = 1; a < dims; ++a)
    if (hi[a] - lo[a] > hi[best] - lo[best]) best = a;
  uint32_t mid = n / 2;
  std::nth_element(items, items + mid, items + n, [&](const BuildItem& x, const BuildItem& y) {
    float kx = x.key[best], ky = y.key[best];
    return kx < ky || (kx == ky && x.vpl < y.vpl);  // total order: the same tree every run
  });
  uint32_t left = Build(vpls, items, mid, infinite);
  uint32_t right = Build(vpls, items + mid, n - mid, infinite);
  LightNode& node = nodes_[id];
  const LightNode& l = nodes_[left];
  const LightNode& r = nodes_[right];
  node.lo = Min(l.lo, r.lo);
  node.hi = Max(l.hi, r.hi);
  node.I = l.I + r.I;
  assert(left == Left(id));
  node.right = right;
  node.infinite = infinite;
  node.rep = HashToUnit(id, 0) < LeftProbability(l, r) ? l.rep : r.rep;
  node.oriented = l.oriented || r.oriented;
  node.delta = l.delta || r.delta;
  if (l.oriented && r.oriented) node.cone = ConeUnion(l.cone, r.cone);
  else node.cone = l.oriented ? l.cone : r.cone;
  node.d_cos = std::max(l.d_cos, r.d_cos);
  node.d_hemi = std::max(l.d_hemi, r.d_hemi);
  node.d_omni = std::max(l.d_omni, r.d_omni);
  return id;
}

void LightTree::SetLeafBounds(LightNode* node, const Vpl& v, uint8_t glossy) const {
  switch (v.kind) {
    // Emitter VPLs keep their whole D: the weight applies no C_D to them.
    case VplKind::kCosine:  // D = cos θ / α about n
      node->cone = Cone{v.n, 1, 0};
      node->oriented = 1;
      node->d_cos = 1.0001f / v.alpha_d;
      break;
    case VplKind::kSurface: {
      // The side light arrived on, which is the side it leaves from: a
      // two-sided surface lit from behind sends it against its winding.
      Vec3 ng = v.ng, wi = v.wi;
      node->cone = Cone{Dot(wi, ng) >= 0 ? ng : -ng, 1, 0};
      node->oriented = 1;
      if (glossy == 2) {
        // Transmitting: light leaves on either side, capped at C_D (a cube
        // map covers it in clusters of many, which drop d_hemi).
        node->cone = Cone::Sphere();
        node->d_hemi = c_d_;
      } else if (glossy) {
        // Any lobe: the diffuse-VPL constraint caps min(D, C_D) at C_D.
        node->d_hemi = c_d_;
      } else {
        // Lambertian: D = (ρ/π) |ω·ng| |wi·ns| / (|wi·ng| α) with α ≥ ρ.
        Vec3 wi = v.wi;
        float ratio = std::abs(Dot(wi, v.n)) / std::max(std::abs(Dot(wi, v.ng)), 1e-6f);
        node->d_cos = std::min(kInvPi * ratio * 1.0001f, c_d_);
      }
      break;
    }
    case VplKind::kMedium:
      if (glossy) {
        // An anisotropic phase function: light leaves every way, min(D, C_D)
        // ≤ C_D (a cube map covers clusters of many, which drop d_hemi).
        node->cone = Cone::Sphere();
        node->oriented = 1;
        node->d_hemi = c_d_;
      } else {
        node->d_omni = std::min(1.0001f / (4 * kPi), c_d_);  // isotropic: D = 1/(4π)
      }
      break;
    case VplKind::kIsotropic:
    case VplKind::kSpot:  // falloff ≤ 1
    case VplKind::kInfinite:
      node->d_omni = 1.0001f / v.alpha_d;
      break;
    case VplKind::kSubsurfaceEntry:  // D = π g / max_c π g ≤ 1 toward its own shape only
      node->d_omni = 1.0001f;
      break;
  }
}

LightTree LightTree::FromNodes(std::vector<LightNode> nodes, uint32_t finite_root,
                               uint32_t infinite_root, uint32_t subsurface_root, std::vector<uint32_t> mapped,
                               std::vector<CubeMapBound> maps) {
  LightTree t;
  t.nodes_ = std::move(nodes);
  t.mapped_ = std::move(mapped);
  t.maps_ = std::move(maps);
  t.finite_root_ = finite_root;
  t.infinite_root_ = infinite_root;
  t.subsurface_root_ = subsurface_root;
  t.BuildDeltaIntensities();
  t.BuildDescentSteps();
  t.BuildRepresentativeTable();
  MoveToHugePages(&t.nodes_);
  MoveToHugePages(&t.descent_);
  return t;
}

uint32_t LightTree::ChildRepresentative(uint32_t parent, uint32_t parent_rep, uint32_t child,
                                        uint32_t set) const {
  if (set == 0) return nodes_[child].rep;
  const DescentStep& d = descent_[parent];
  uint32_t chosen = Step(parent, d, set);
  return chosen == child ? parent_rep : Representative(child, set);
}

uint32_t LightTree::Representative(uint32_t node, uint32_t set) const {
  if (set == 0) return nodes_[node].rep;
  const LightNode& n = nodes_[node];
  if (n.slot != 0xffff && set < kTabulatedSets) return table_[size_t(n.slot) * kTabulatedSets + set];
  return Descend(node, set);
}

uint32_t LightTree::Descend(uint32_t node, uint32_t set) const {
  if (set == 0) return nodes_[node].rep;
  for (;;) {
    const DescentStep& d = descent_[node];
    if (d.p_left < 0) return d.right;
    node = Step(node, d, set);
  }
}

}  // namespace bdlc
