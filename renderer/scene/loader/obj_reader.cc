#include <unordered_map>

#include <spdlog/spdlog.h>
#include <tiny_obj_loader.h>

#include "renderer/core/error.h"
#include "renderer/scene/loader/mesh_io.h"

namespace bdlc {

TriangleMesh LoadObj(const std::string& path) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  config.mtl_search_path = "/nonexistent";  // materials come from the XML
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(path, config)) {
    std::string err = reader.Error();
    while (!err.empty() && (err.back() == '\n')) err.pop_back();
    ThrowInputError(path, "cannot read OBJ file: {}", err.empty() ? "unknown error" : err);
  }
  const tinyobj::attrib_t& a = reader.GetAttrib();
  TriangleMesh mesh;
  bool any_normals = false, any_uvs = false;
  for (const auto& shape : reader.GetShapes())
    for (const auto& idx : shape.mesh.indices) {
      any_normals |= idx.normal_index >= 0;
      any_uvs |= idx.texcoord_index >= 0;
    }
  // One output vertex per distinct (position, normal, uv) triple.
  struct Key {
    int v, n, t;
    bool operator==(const Key& o) const { return v == o.v && n == o.n && t == o.t; }
  };
  struct KeyHash {
    size_t operator()(const Key& k) const {
      return std::hash<long long>()((long long)k.v * 73856093ll ^ (long long)k.n * 19349663ll ^
                                    (long long)k.t * 83492791ll);
    }
  };
  std::unordered_map<Key, uint32_t, KeyHash> remap;
  size_t nv = a.vertices.size() / 3, nn = a.normals.size() / 3, nt = a.texcoords.size() / 2;
  for (const auto& shape : reader.GetShapes()) {
    for (const auto& idx : shape.mesh.indices) {
      if (idx.vertex_index < 0 || size_t(idx.vertex_index) >= nv ||
          (idx.normal_index >= 0 && size_t(idx.normal_index) >= nn) ||
          (idx.texcoord_index >= 0 && size_t(idx.texcoord_index) >= nt)) {
        ThrowInputError(path, "face of object '{}' refers to a vertex that does not exist",
                        shape.name);
      }
      Key key{idx.vertex_index, any_normals ? idx.normal_index : -1,
              any_uvs ? idx.texcoord_index : -1};
      auto [it, inserted] = remap.try_emplace(key, uint32_t(mesh.positions.size()));
      if (inserted) {
        mesh.positions.emplace_back(a.vertices[3 * key.v], a.vertices[3 * key.v + 1],
                                    a.vertices[3 * key.v + 2]);
        if (any_normals) {
          mesh.normals.push_back(key.n >= 0 ? Vec3(a.normals[3 * key.n], a.normals[3 * key.n + 1],
                                                   a.normals[3 * key.n + 2])
                                            : Vec3(0));
        }
        if (any_uvs) {
          mesh.uvs.push_back(key.t >= 0 ? Vec2(a.texcoords[2 * key.t], a.texcoords[2 * key.t + 1])
                                        : Vec2());
        }
      }
      mesh.indices.push_back(it->second);
    }
  }
  if (mesh.indices.empty()) ThrowInputError(path, "OBJ file has no faces");
  return mesh;
}

}  // namespace bdlc
