#include "renderer/frame/light_data_blob.h"

#include <cstring>

#include <zlib.h>

#include "renderer/core/byte_io.h"
#include "renderer/core/error.h"

namespace bdlc {
namespace {

constexpr char kMagic[8] = {'B', 'D', 'L', 'C', 'V', 'P', 'L', 'S'};

}  // namespace

std::string SerializeLightData(const VplSet& set, const LightTree& tree) {
  ByteWriter w;
  // Sized once: growing a 10^8-byte string by doubling costs a copy and
  // fresh pages per step.
  size_t cells = 0;
  for (const auto& m : tree.maps()) cells += m.raw_cells().size();
  w.out.reserve(64 + set.vpls.size() * 64 + tree.nodes().size() * 96 + tree.maps().size() * 8 +
                cells * 16);
  w.out.append(kMagic, sizeof kMagic);
  w.Put(kLightDataVersion);
  w.Put(uint64_t(set.vpls.size()));
  w.Put(uint64_t(tree.nodes().size()));
  w.Put(set.paths);
  w.Put(set.vertices);
  w.Put(set.i_avg);
  w.Put(tree.finite_root());
  w.Put(tree.infinite_root());
  w.Put(tree.subsurface_root());
  for (const Vpl& v : set.vpls) {
    w.Put(v.p), w.Put(v.n.bits()), w.Put(v.ng.bits()), w.Put(v.s.bits()), w.Put(v.wi.bits());
    w.Put(v.I), w.Put(v.uv), w.Put(v.uv_width);
    w.Put(v.index), w.Put(v.alpha_d), w.Put(uint8_t(v.kind));
  }
  for (const LightNode& n : tree.nodes()) {
    w.Put(n.lo), w.Put(n.hi), w.Put(n.I), w.Put(n.cone.axis), w.Put(n.cone.cos_half);
    w.Put(n.cone.sin_half);
    w.Put(n.d_cos), w.Put(n.d_hemi), w.Put(n.d_omni);
    w.Put(n.right), w.Put(n.rep);
    w.Put(uint8_t(n.leaf | n.infinite << 1 | n.oriented << 2 | n.mapped << 3 | n.delta << 4 | n.subsurface << 5));
  }
  w.Put(uint64_t(tree.maps().size()));
  for (size_t m = 0; m < tree.maps().size(); ++m) {
    const auto& cells = tree.maps()[m].raw_cells();
    w.Put(tree.mapped_nodes()[m]), w.Put(uint32_t(cells.size()));
    for (const auto& c : cells) w.Put(c.value), w.Put(c.children);
  }
  uint32_t crc = uint32_t(crc32(0, reinterpret_cast<const Bytef*>(w.out.data()), uInt(w.out.size())));
  w.Put(crc);
  return std::move(w.out);
}

void DeserializeLightData(std::string_view blob, VplSet* set, LightTree* tree) {
  if (blob.size() < sizeof kMagic + 4 || std::memcmp(blob.data(), kMagic, sizeof kMagic) != 0)
    ThrowInputError("light data", "not a bdlc light-data blob");
  size_t body = blob.size() - 4;
  uint32_t stored;
  std::memcpy(&stored, blob.data() + body, 4);
  uint32_t crc = uint32_t(crc32(0, reinterpret_cast<const Bytef*>(blob.data()), uInt(body)));
  if (crc != stored) ThrowInputError("light data", "checksum mismatch (corrupted transfer?)");
  ByteReader r(blob, body, "light data");
  r.Get<uint64_t>();  // magic, checked above
  uint32_t version = r.Get<uint32_t>();
  if (version != kLightDataVersion)
    ThrowInputError("light data", "version {} but this build reads {}", version, kLightDataVersion);
  uint64_t nv = r.Get<uint64_t>(), nn = r.Get<uint64_t>();
  constexpr size_t kVplBytes = 2 * 12 + 4 * 4 + 8 + 4 + 4 + 4 + 1, kNodeBytes = 4 * 12 + 5 * 4 + 2 * 4 + 1;
  if (nv > body / kVplBytes || nn > body / kNodeBytes || nv * kVplBytes + nn * kNodeBytes > body)
    ThrowInputError("light data", "claims {} VPLs and {} nodes, more than its {} bytes", nv, nn, body);
  set->paths = r.Get<uint64_t>();
  set->vertices = r.Get<uint64_t>();
  set->i_avg = r.Get<double>();
  uint32_t finite_root = r.Get<uint32_t>(), infinite_root = r.Get<uint32_t>();
  uint32_t subsurface_root = r.Get<uint32_t>();
  set->vpls.resize(nv);
  for (Vpl& v : set->vpls) {
    v.p = r.GetVec3();
    v.n = PackedUnit::FromBits(r.Get<uint32_t>()), v.ng = PackedUnit::FromBits(r.Get<uint32_t>());
    v.s = PackedUnit::FromBits(r.Get<uint32_t>()), v.wi = PackedUnit::FromBits(r.Get<uint32_t>());
    v.I = r.GetColor(), v.uv = r.GetVec2(), v.uv_width = r.Get<float>();
    v.index = r.Get<uint32_t>(), v.alpha_d = r.Get<float>();
    uint8_t kind = r.Get<uint8_t>();
    if (kind > uint8_t(VplKind::kSubsurfaceEntry)) ThrowInputError("light data", "bad VPL kind {}", kind);
    v.kind = VplKind(kind);
  }
  std::vector<LightNode> nodes(nn);
  for (uint64_t i = 0; i < nn; ++i) {
    LightNode& n = nodes[i];
    n.lo = r.GetVec3(), n.hi = r.GetVec3(), n.I = r.GetColor(), n.cone.axis = r.GetVec3();
    n.cone.cos_half = r.Get<float>(), n.cone.sin_half = r.Get<float>();
    n.d_cos = r.Get<float>(), n.d_hemi = r.Get<float>(), n.d_omni = r.Get<float>();
    n.right = r.Get<uint32_t>(), n.rep = r.Get<uint32_t>();
    uint8_t flags = r.Get<uint8_t>();
    if (flags > 63) ThrowInputError("light data", "bad flags {} of node {}", flags, i);
    n.leaf = flags & 1, n.infinite = (flags >> 1) & 1, n.oriented = (flags >> 2) & 1;
    n.mapped = (flags >> 3) & 1, n.delta = (flags >> 4) & 1, n.subsurface = (flags >> 5) & 1;
    // Children come after their parent, the left one next (as Build lays
    // them out and descents assume): no cycles.
    bool bad = !n.leaf && (i + 1 >= nn || n.right >= nn || n.right <= i + 1);
    if (bad || n.rep >= nv) ThrowInputError("light data", "node refers outside the data");
  }
  if ((finite_root != LightTree::kNone && finite_root >= nn) ||
      (infinite_root != LightTree::kNone && infinite_root >= nn) ||
      (subsurface_root != LightTree::kNone && subsurface_root >= nn))
    ThrowInputError("light data", "root index outside the tree");
  // Cube maps of the mapped nodes, in increasing node order.
  uint64_t nm = r.Get<uint64_t>();
  if (nm > nn) ThrowInputError("light data", "{} cube maps for {} nodes", nm, nn);
  std::vector<uint32_t> mapped(nm);
  std::vector<CubeMapBound> maps(nm);
  for (uint64_t m = 0; m < nm; ++m) {
    mapped[m] = r.Get<uint32_t>();
    uint32_t cells = r.Get<uint32_t>();
    if (mapped[m] >= nn || !nodes[mapped[m]].mapped || (m > 0 && mapped[m] <= mapped[m - 1]))
      ThrowInputError("light data", "cube map {} names node {}, not a mapped node in order", m, mapped[m]);
    if (cells > (body - r.pos()) / 8) ThrowInputError("light data", "cube map {} overruns the data", m);
    std::vector<CubeMapBound::Cell> raw(cells);
    for (auto& c : raw) c.value = r.Get<float>(), c.children = r.Get<uint32_t>();
    if (!CubeMapBound::FromCells(std::move(raw), &maps[m]))
      ThrowInputError("light data", "cube map {} (node {}) is malformed", m, mapped[m]);
  }
  for (uint64_t i = 0, m = 0; i < nn; ++i) {
    if (!nodes[i].mapped) continue;
    if (m >= nm || mapped[m] != i) ThrowInputError("light data", "mapped node {} has no cube map", i);
    ++m;
  }
  if (r.pos() != body) ThrowInputError("light data", "{} trailing bytes", body - r.pos());
  *tree = LightTree::FromNodes(std::move(nodes), finite_root, infinite_root, subsurface_root,
                               std::move(mapped), std::move(maps));
}

}  // namespace bdlc
