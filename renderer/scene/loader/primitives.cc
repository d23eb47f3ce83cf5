#include <cmath>

#include "renderer/core/frame.h"
#include "renderer/scene/loader/mesh_io.h"

namespace bdlc {

TriangleMesh MakeRectangle() {
  TriangleMesh m;
  m.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  m.indices = {0, 1, 2, 2, 3, 0};
  return m;
}

TriangleMesh MakeCube() {
  // Six faces with their own vertices so that the faces stay flat.
  TriangleMesh m;
  const Vec3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const Vec3& n : normals) {
    Frame f = Frame::FromNormal(n);
    uint32_t base = uint32_t(m.positions.size());
    const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const auto& c : corners) {
      m.positions.push_back(n + f.s * c[0] + f.t * c[1]);
      m.uvs.push_back(Vec2(0.5f * (c[0] + 1), 0.5f * (c[1] + 1)));
    }
    // Frame (s, t, n) is right-handed, so this winding faces along n.
    for (uint32_t i : {0u, 1u, 2u, 2u, 3u, 0u}) m.indices.push_back(base + i);
  }
  return m;
}

TriangleMesh MakeDisk(int segments) {
  TriangleMesh m;
  m.positions.push_back({0, 0, 0});
  m.uvs.push_back({0, 0});
  for (int i = 0; i < segments; ++i) {
    float phi = 2 * kPi * i / segments;
    m.positions.push_back({std::cos(phi), std::sin(phi), 0});
    m.uvs.push_back({1, float(i) / segments});
  }
  for (int i = 0; i < segments; ++i) {
    m.indices.push_back(0);
    m.indices.push_back(1 + i);
    m.indices.push_back(1 + (i + 1) % segments);
  }
  return m;
}

void ComputeVertexNormals(TriangleMesh* mesh) {
  std::vector<Vec3> n(mesh->positions.size(), Vec3(0));
  for (size_t t = 0; t < mesh->TriangleCount(); ++t) {
    uint32_t idx[3] = {mesh->indices[3 * t], mesh->indices[3 * t + 1], mesh->indices[3 * t + 2]};
    Vec3 face = Cross(mesh->positions[idx[1]] - mesh->positions[idx[0]],
                      mesh->positions[idx[2]] - mesh->positions[idx[0]]);
    float len = Length(face);
    if (!(len > 0)) continue;
    face = face / len;
    for (int k = 0; k < 3; ++k) {
      Vec3 e1 = mesh->positions[idx[(k + 1) % 3]] - mesh->positions[idx[k]];
      Vec3 e2 = mesh->positions[idx[(k + 2) % 3]] - mesh->positions[idx[k]];
      float l1 = Length(e1), l2 = Length(e2);
      if (!(l1 > 0 && l2 > 0)) continue;
      float angle = std::acos(std::clamp(Dot(e1, e2) / (l1 * l2), -1.f, 1.f));
      n[idx[k]] += face * angle;
    }
  }
  for (Vec3& v : n) {
    float len = Length(v);
    v = len > 0 ? v / len : Vec3(0);
  }
  mesh->normals = std::move(n);
}

size_t RemoveDegenerateTriangles(TriangleMesh* mesh) {
  size_t kept = 0, total = mesh->TriangleCount();
  for (size_t t = 0; t < total; ++t) {
    const Vec3& a = mesh->positions[mesh->indices[3 * t]];
    const Vec3& b = mesh->positions[mesh->indices[3 * t + 1]];
    const Vec3& c = mesh->positions[mesh->indices[3 * t + 2]];
    if (!IsFinite(a) || !IsFinite(b) || !IsFinite(c)) continue;
    if (!(LengthSquared(Cross(b - a, c - a)) > 0)) continue;
    for (int k = 0; k < 3; ++k) mesh->indices[3 * kept + k] = mesh->indices[3 * t + k];
    ++kept;
  }
  mesh->indices.resize(3 * kept);
  return total - kept;
}

}  // namespace bdlc
