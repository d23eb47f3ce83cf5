#include "renderer/media/grid_volume.h"

#include <algorithm>
#include <cmath>

namespace bdlc {
namespace {

Vec3 DivideEach(const Vec3& a, const Vec3& b) { return {a.x / b.x, a.y / b.y, a.z / b.z}; }

}  // namespace

GridVolume::GridVolume(std::shared_ptr<const VoxelGrid> grid, const GridPlacement& placement)
    : grid_(std::move(grid)), placement_(placement), to_local_(placement.to_world.Inverse()) {}

Vec3 GridVolume::BoxPoint(const Vec3& p) const {
  const Bounds3& box = placement_.box;
  return DivideEach(to_local_.Point(p) - box.lo, box.Diagonal());
}

Vec3 GridVolume::BoxVector(const Vec3& d) const {
  return DivideEach(to_local_.Vector(d), placement_.box.Diagonal());
}

Vec3 GridVolume::GridFromBox(const Vec3& u) const {
  Vec3 g;
  for (int a = 0; a < 3; ++a)
    g[a] = placement_.convention == GridConvention::kVertexCentred ? (grid_->res[a] - 1) * u[a]
                                                                   : grid_->res[a] * u[a] - 0.5f;
  return g;
}

Vec3 GridVolume::GridCoordinates(const Vec3& p) const {
  if (!placement_.tiled()) return GridFromBox(BoxPoint(p));
  const Bounds3& box = placement_.box;
  const GridTiling& t = placement_.tiling;
  Vec3 v = to_local_.Point(p), q = Warp(v);
  // The tile's own coordinates, in [0, 1) across x and y.
  auto fract = [](float x) { return x - std::floor(x); };
  Vec3 u(fract((q.x - box.lo.x) / t.tile.x), fract((q.y - box.lo.y) / t.tile.y),
         (v.z - box.lo.z) / (box.hi.z - box.lo.z));
  return GridFromBox(u);
}

Vec3 GridVolume::Warp(const Vec3& v) const {
  const GridTiling& t = placement_.tiling;
  return Vec3(v.x + t.warp * std::sin(2 * kPi * v.y / t.wavelength.x),
              v.y + t.warp * std::sin(2 * kPi * v.x / t.wavelength.y), v.z);
}

Vec3 GridVolume::UnwarpDirection(const Vec3& v, const Vec3& d) const {
  // J_w = [[1, a, 0], [b, 1, 0], [0, 0, 1]]; its inverse up to the factor
  // 1 / (1 − ab) > 0, which normalising removes.
  const GridTiling& t = placement_.tiling;
  float a = t.warp * 2 * kPi / t.wavelength.x * std::cos(2 * kPi * v.y / t.wavelength.x);
  float b = t.warp * 2 * kPi / t.wavelength.y * std::cos(2 * kPi * v.x / t.wavelength.y);
  return Vec3(d.x - a * d.y, d.y - b * d.x, (1 - a * b) * d.z);
}

int GridVolume::NodeIndex(int i, int axis) const {
  int res = grid_->res[axis];
  if (placement_.convention == GridConvention::kVertexCentred) return i >= 0 && i < res ? i : -1;
  return Wrap(i, axis);
}

float GridVolume::Max() const {
  float m = 0;
  for (int c = 0; c < grid_->channels; ++c) m = std::max(m, grid_->Max(c));
  return m;
}

int GridVolume::Wrap(int i, int axis) const {
  int res = grid_->res[axis];
  // A tile repeats across x and y; along z it is the box's.
  GridWrap wrap = placement_.tiled() ? (axis < 2 ? GridWrap::kRepeat : GridWrap::kClamp) : placement_.wrap;
  switch (wrap) {
    case GridWrap::kClamp:
      return std::clamp(i, 0, res - 1);
    case GridWrap::kRepeat:
      return ((i % res) + res) % res;
    case GridWrap::kMirror: {
      int period = 2 * res, m = ((i % period) + period) % period;
      return m < res ? m : period - 1 - m;
    }
  }
  return 0;
}

template <class Visit>
void GridVolume::ForEachNode(const Vec3& p, Visit&& visit) const {
  Vec3 g = GridCoordinates(p);
  const int* res = grid_->res;
  if (placement_.convention == GridConvention::kCellCentred &&
      placement_.filter == GridFilter::kNearest) {
    int n[3];
    for (int a = 0; a < 3; ++a) n[a] = Wrap(int(std::floor(g[a] + 0.5f)), a);
    visit(1.f, n[0], n[1], n[2]);
    return;
  }
  int i[3];
  float f[3];
  for (int a = 0; a < 3; ++a) {
    if (!std::isfinite(g[a])) return;
    float fl = std::floor(g[a]);
    i[a] = int(std::clamp(fl, -2.f, float(res[a]) + 1));
    f[a] = g[a] - fl;
    if (placement_.convention == GridConvention::kVertexCentred &&
        (i[a] < 0 || i[a] + 1 >= res[a]))
      return;  // Mitsuba 0.6: zero unless all eight nodes exist
  }
  // Each axis's two nodes, wrapped once.
  int nodes[3][2];
  for (int a = 0; a < 3; ++a)
    for (int bit = 0; bit < 2; ++bit)
      nodes[a][bit] = placement_.convention == GridConvention::kCellCentred ? Wrap(i[a] + bit, a) : i[a] + bit;
  for (int k = 0; k < 8; ++k) {
    float w = 1;
    for (int a = 0; a < 3; ++a) w *= (k >> a) & 1 ? f[a] : 1 - f[a];
    if (w > 0) visit(w, nodes[0][k & 1], nodes[1][(k >> 1) & 1], nodes[2][(k >> 2) & 1]);
  }
}

float GridVolume::Lookup(const Vec3& p, int c) const {
  float v = 0;
  ForEachNode(p, [&](float w, int x, int y, int z) { v += w * grid_->At(x, y, z, c); });
  return v;
}

Color GridVolume::LookupColor(const Vec3& p) const {
  if (grid_->channels == 1) return Color(Lookup(p));
  Color v;
  ForEachNode(p, [&](float w, int x, int y, int z) {
    v += w * Color(grid_->At(x, y, z, 0), grid_->At(x, y, z, 1), grid_->At(x, y, z, 2));
  });
  return v;
}

void GridVolume::LookupChannels(const Vec3& p, float* out) const {
  const int n = grid_->channels;
  for (int c = 0; c < n; ++c) out[c] = 0;
  ForEachNode(p, [&](float w, int x, int y, int z) {
    for (int c = 0; c < n; ++c) out[c] += w * grid_->At(x, y, z, c);
  });
}

Vec3 GridVolume::LookupDirection(const Vec3& p) const {
  // T = Σ w d dᵀ; its dominant eigenvector by power iteration on T², as
  // Mitsuba 0.6 does, but started from T's longest column instead of
  // (1,1,1)/√3, which is orthogonal to fibers such as (1,−1,0) and would
  // lose them (our choice; the same result wherever Mitsuba's is nonzero).
  float t[3][3] = {};
  ForEachNode(p, [&](float w, int x, int y, int z) {
    Vec3 d(grid_->At(x, y, z, 0), grid_->At(x, y, z, 1), grid_->At(x, y, z, 2));
    for (int r = 0; r < 3; ++r)
      for (int s = 0; s < 3; ++s) t[r][s] += w * d[r] * d[s];
  });
  float t2[3][3] = {};
  for (int r = 0; r < 3; ++r)
    for (int s = 0; s < 3; ++s)
      for (int k = 0; k < 3; ++k) t2[r][s] += t[r][k] * t[k][s];
  auto apply = [&](const Vec3& v) {
    return Vec3(t2[0][0] * v.x + t2[0][1] * v.y + t2[0][2] * v.z,
                t2[1][0] * v.x + t2[1][1] * v.y + t2[1][2] * v.z,
                t2[2][0] * v.x + t2[2][1] * v.y + t2[2][2] * v.z);
  };
  Vec3 v;
  for (int col = 0; col < 3; ++col) {
    Vec3 c(t[0][col], t[1][col], t[2][col]);
    if (LengthSquared(c) > LengthSquared(v)) v = c;
  }
  for (int step = 0; step < 4; ++step) {
    Vec3 next = apply(v);
    float len = Length(next);
    if (!(len > 0)) return Vec3(0, 0, 0);
    v = next / len;
  }
  Vec3 local = apply(v);
  if (placement_.tiled()) local = UnwarpDirection(to_local_.Point(p), local);
  Vec3 world = placement_.to_world.Vector(local);
  float len = Length(world);
  return len > 0 ? world / len : Vec3(0, 0, 0);
}

Bounds3 GridVolume::WorldBounds() const {
  Bounds3 b;
  const Bounds3& box = placement_.box;
  for (int k = 0; k < 8; ++k)
    b.Extend(placement_.to_world.Point(
        Vec3(k & 1 ? box.hi.x : box.lo.x, k & 2 ? box.hi.y : box.lo.y, k & 4 ? box.hi.z : box.lo.z)));
  return b;
}

}  // namespace bdlc
