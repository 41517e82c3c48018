// A minimal Wavefront .obj reader for module collision shapes (ch. 5, GeometryLoader).
// Reads 'v x y z' vertices and 'f a b c ...' faces (1-based or negative indices, 'a/b/c' forms),
// fan-triangulating polygons; other statements (vn, vt, o, g, s, usemtl, mtllib, comments) are ignored.
// Bad input throws std::invalid_argument naming the file and line.
#pragma once

#include "neubot/spec.hpp"

#include <istream>
#include <string>

namespace neubot {

MeshSpec read_obj(const std::string& path);
MeshSpec parse_obj(std::istream& in, const std::string& name);

}  // namespace neubot
