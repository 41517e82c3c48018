// A minimal Wavefront .obj reader for module collision shapes (ch. 5, GeometryLoader).
// Reads 'v x y z' vertices and 'f a b c ...' faces (1-based or negative indices, 'a/b/c' forms),
// fan-triangulating polygons; other statements (vn, vt, o, g, s, usemtl, mtllib, comments) are ignored.
// Bad input (also bytes that are not UTF-8) throws std::invalid_argument naming the file and line.
// read_obj also checks that the mesh can be a collision shape (mesh_problem in check_spec.hpp).
#pragma once

#include "neubot/spec.hpp"

#include <istream>
#include <string>
#include <vector>

namespace neubot {

MeshSpec read_obj(const std::string& path);
// The syntax only; triangle_lines, if given, receives the line of each triangle.
MeshSpec parse_obj(std::istream& in, const std::string& name, std::vector<int>* triangle_lines = nullptr);

}  // namespace neubot
