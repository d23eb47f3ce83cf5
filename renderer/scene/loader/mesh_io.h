// Mesh file readers and primitive shapes, producing meshes in object space.
// Readers throw InputError naming the file (and line for text formats).
#pragma once

#include <string>

#include "renderer/geometry/shape.h"

namespace bdlc {

// Wavefront OBJ through tinyobjloader; polygons are triangulated. Materials
// (.mtl) are ignored: Mitsuba scenes assign BSDFs in the XML.
TriangleMesh LoadObj(const std::string& path);
// Stanford PLY, ASCII or binary (either endianness): vertex x y z, optional
// nx ny nz and u v (or s t, texture_u texture_v), faces as index lists.
TriangleMesh LoadPly(const std::string& path);
// Mitsuba's .serialized format (versions 3 and 4), sub-mesh `shape_index`.
TriangleMesh LoadSerialized(const std::string& path, int shape_index);

// Mitsuba's primitives: rectangle [-1,1]² at z=0 facing +z; cube [-1,1]³
// facing out; disk of radius 1 at z=0 facing +z (tessellated, `segments`).
TriangleMesh MakeRectangle();
TriangleMesh MakeCube();
TriangleMesh MakeDisk(int segments = 128);

// Smooth vertex normals from incident faces, weighted by the face angle at
// the vertex (what Mitsuba does for meshes without normals).
void ComputeVertexNormals(TriangleMesh* mesh);
// Drops triangles with zero area or non-finite vertices; returns how many.
size_t RemoveDegenerateTriangles(TriangleMesh* mesh);

}  // namespace bdlc
