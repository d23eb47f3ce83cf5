#include "renderer/lightcuts/cube_map_bound.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <queue>

namespace bdlc {
namespace {

// Geometry ids of the first cell of each level.
constexpr uint32_t LevelOffset(int level) {
  uint32_t off = 0;
  for (int l = 0; l < level; ++l) off += 6u << (2 * l);
  return off;
}
constexpr uint32_t kGeometryCells = LevelOffset(CubeMapBound::kMaxLevel + 1);

// Solid angle of a level's cell, up to a constant: what refinement weighs.
float CellWeight(int level) { return 1.f / float(1u << (2 * level)); }

// The direction of face f at face coordinates (u, v) ∈ [−1, 1]², unnormalised.
Vec3 FacePoint(int face, float u, float v) {
  int a = face / 2;
  Vec3 d;
  d[a] = face % 2 ? -1.f : 1.f;
  d[(a + 1) % 3] = u;
  d[(a + 2) % 3] = v;
  return d;
}

uint32_t DeinterleaveEven(uint32_t m) {
  uint32_t x = 0;
  for (int b = 0; b < 16; ++b) x |= ((m >> (2 * b)) & 1u) << b;
  return x;
}

std::vector<Cone> MakeCellCones() {
  std::vector<Cone> cones(kGeometryCells);
  for (int level = 0; level <= CubeMapBound::kMaxLevel; ++level) {
    uint32_t per_face = 1u << (2 * level);
    float size = 2.f / float(1u << level);
    for (int face = 0; face < 6; ++face) {
      for (uint32_t m = 0; m < per_face; ++m) {
        float u0 = -1 + size * float(DeinterleaveEven(m)), v0 = -1 + size * float(DeinterleaveEven(m >> 1));
        Vec3 center = Normalize(FacePoint(face, u0 + 0.5f * size, v0 + 0.5f * size));
        // The cell is spherically convex and within a hemisphere of its centre:
        // the cone through its farthest corner contains it.
        float half = 0;
        for (int c = 0; c < 4; ++c) {
          Vec3 corner = Normalize(FacePoint(face, u0 + size * float(c & 1), v0 + size * float(c >> 1)));
          half = std::max(half, AngleBetween(center, corner));
        }
        cones[LevelOffset(level) + uint32_t(face) * per_face + m] =
            Cone::FromAngle(center, half * 1.0001f + 1e-6f);
      }
    }
  }
  return cones;
}

// Whether two cones share a direction (true when in doubt: rounding).
bool Overlap(const Cone& a, const Cone& b) {
  if (a.cos_half + b.cos_half <= 0) return true;  // half angles sum to π or more
  float cos_sum = a.cos_half * b.cos_half - a.sin_half * b.sin_half;
  return Dot(a.axis, b.axis) >= cos_sum - 1e-6f;
}

}  // namespace

const Cone& CubeMapCellCone(uint32_t id) {
  static const std::vector<Cone> cones = MakeCellCones();
  return cones[id];
}

uint32_t CubeMapFirstChildId(uint32_t id, int level) {
  return LevelOffset(level + 1) + 4 * (id - LevelOffset(level));
}

CubeMapBound CubeMapBound::Build(const ConeBound& f, int max_cells) {
  CubeMapBound map;
  map.cells_.resize(6);
  struct Item {
    float key;
    uint32_t cell, id;
    int level;
    bool operator<(const Item& o) const { return key < o.key; }
  };
  std::priority_queue<Item> queue;
  for (uint32_t face = 0; face < 6; ++face) {
    float v = f(CubeMapCellCone(face));
    map.cells_[face].value = v;
    if (v > 0) queue.push({v * CellWeight(0), face, face, 0});
  }
  // Refine the cell that holds the most bound (value × solid angle).
  while (!queue.empty() && map.cells_.size() + 4 <= size_t(std::max(max_cells, 6))) {
    Item it = queue.top();
    queue.pop();
    uint32_t first = uint32_t(map.cells_.size());
    uint32_t id0 = CubeMapFirstChildId(it.id, it.level);
    float parent = map.cells_[it.cell].value, largest = 0;
    for (uint32_t k = 0; k < 4; ++k) {
      // A child lies inside its parent: the parent's bound holds for it too.
      float v = std::min(parent, f(CubeMapCellCone(id0 + k)));
      map.cells_.push_back({v, 0});
      largest = std::max(largest, v);
      if (v > 0 && it.level + 1 < kMaxLevel)
        queue.push({v * CellWeight(it.level + 1), first + k, id0 + k, it.level + 1});
    }
    map.cells_[it.cell] = {largest, first};
  }
  return map;
}

CubeMapBound CubeMapBound::Max(const CubeMapBound& a, const CubeMapBound& b, int max_cells) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  CubeMapBound out;
  out.cells_.resize(6);
  // Each task fills one output cell from a cell of each input, or from the
  // value of a leaf the other input has already reached.
  struct Task {
    uint32_t out;
    int64_t a, b;  // cell index, or −1: the leaf value below
    float va, vb;
  };
  std::vector<Task> stack;
  for (uint32_t face = 0; face < 6; ++face) stack.push_back({face, face, face, 0, 0});
  while (!stack.empty()) {
    Task t = stack.back();
    stack.pop_back();
    const Cell* ca = t.a >= 0 ? &a.cells_[size_t(t.a)] : nullptr;
    const Cell* cb = t.b >= 0 ? &b.cells_[size_t(t.b)] : nullptr;
    float va = ca ? ca->value : t.va, vb = cb ? cb->value : t.vb;
    out.cells_[t.out].value = std::max(va, vb);
    bool split_a = ca && ca->children, split_b = cb && cb->children;
    if (!split_a && !split_b) continue;
    uint32_t first = uint32_t(out.cells_.size());
    out.cells_[t.out].children = first;
    out.cells_.resize(out.cells_.size() + 4);
    for (uint32_t k = 0; k < 4; ++k) {
      stack.push_back({first + k, split_a ? int64_t(ca->children + k) : -1,
                       split_b ? int64_t(cb->children + k) : -1, va, vb});
    }
  }
  out.Coarsen(max_cells);
  return out;
}

void CubeMapBound::Coarsen(int max_cells) {
  max_cells = std::max(max_cells, 6);
  if (cells_.size() <= size_t(max_cells)) return;
  std::vector<uint32_t> parent(cells_.size(), ~0u);
  std::vector<int> level(cells_.size(), 0);
  for (uint32_t i = 0; i < cells_.size(); ++i) {
    if (!cells_[i].children) continue;
    for (uint32_t k = 0; k < 4; ++k) {
      parent[cells_[i].children + k] = i;
      level[cells_[i].children + k] = level[i] + 1;
    }
  }
  auto all_leaves = [&](uint32_t i) {
    for (uint32_t k = 0; k < 4; ++k)
      if (cells_[cells_[i].children + k].children) return false;
    return true;
  };
  // The bound a collapse adds: the children rise to the parent's value.
  auto loss = [&](uint32_t i) {
    float sum = 0;
    for (uint32_t k = 0; k < 4; ++k) sum += cells_[i].value - cells_[cells_[i].children + k].value;
    return sum * CellWeight(level[i] + 1);
  };
  struct Item {
    float loss;
    uint32_t cell;
    bool operator<(const Item& o) const { return loss > o.loss || (loss == o.loss && cell > o.cell); }
  };
  std::priority_queue<Item> queue;  // smallest loss first
  for (uint32_t i = 0; i < cells_.size(); ++i)
    if (cells_[i].children && all_leaves(i)) queue.push({loss(i), i});
  size_t count = cells_.size();
  while (count > size_t(max_cells) && !queue.empty()) {
    uint32_t i = queue.top().cell;
    queue.pop();
    cells_[i].children = 0;  // its 4 children become unreachable
    count -= 4;
    uint32_t p = parent[i];
    if (p != ~0u && all_leaves(p)) queue.push({loss(p), p});
  }
  // Compact: copy the reachable cells, children blocks kept together.
  std::vector<Cell> kept(6);
  std::vector<std::pair<uint32_t, uint32_t>> todo;  // (old, new)
  for (uint32_t face = 0; face < 6; ++face) todo.push_back({face, face});
  while (!todo.empty()) {
    auto [from, to] = todo.back();
    todo.pop_back();
    kept[to].value = cells_[from].value;
    if (!cells_[from].children) continue;
    uint32_t first = uint32_t(kept.size());
    kept[to].children = first;
    kept.resize(kept.size() + 4);
    for (uint32_t k = 0; k < 4; ++k) todo.push_back({cells_[from].children + k, first + k});
  }
  cells_ = std::move(kept);
}

bool CubeMapBound::FromCells(std::vector<Cell> cells, CubeMapBound* map) {
  if (!cells.empty() && cells.size() < 6) return false;
  for (size_t i = 0; i < cells.size(); ++i) {
    uint32_t c = cells[i].children;
    if (c != 0 && (c <= i || c < 6 || size_t(c) + 4 > cells.size())) return false;
    if (std::isnan(cells[i].value)) return false;
  }
  map->cells_ = std::move(cells);
  return true;
}

float CubeMapBound::MaxOver(const Cone& c) const {
  if (cells_.empty()) return 0;
  if (c.cos_half <= 0) return Max();  // a hemisphere or more: little to gain from the cells
  struct Item {
    uint32_t cell, id;
    int level;
  };
  std::array<Item, 6 + 3 * kMaxLevel + 4> stack;  // depth-first: ≤ 3 siblings wait per level
  int n = 0;
  for (uint32_t face = 0; face < 6; ++face) stack[n++] = {face, face, 0};
  float best = 0;
  while (n > 0) {
    Item it = stack[--n];
    const Cell& cell = cells_[it.cell];
    if (cell.value <= best || !Overlap(CubeMapCellCone(it.id), c)) continue;
    if (!cell.children) {
      best = cell.value;
      continue;
    }
    uint32_t id0 = CubeMapFirstChildId(it.id, it.level);
    for (uint32_t k = 0; k < 4; ++k) stack[n++] = {cell.children + k, id0 + k, it.level + 1};
  }
  return best;
}

float CubeMapBound::Max() const {
  float m = 0;
  for (size_t face = 0; face < std::min<size_t>(6, cells_.size()); ++face)
    m = std::max(m, cells_[face].value);
  return m;
}

}  // namespace bdlc
