#include "neubot/obj_mesh.hpp"

#include "neubot/check_spec.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace neubot {
namespace {

[[noreturn]] void fail(const std::string& name, int line, const std::string& what) {
    throw std::invalid_argument(name + ":" + std::to_string(line) + ": " + what);
}

// Whether the bytes are UTF-8 as Python decodes it (strictly: no overlong forms, no surrogates), so
// that messages quoting them can be read in Python.
bool utf8(const std::string& s) {
    auto byte = [&](std::size_t i) { return static_cast<unsigned char>(s[i]); };
    for (std::size_t i = 0; i < s.size();) {
        const unsigned c = byte(i);
        int n;
        unsigned lo = 0x80, hi = 0xBF;  // allowed range of the second byte
        if (c < 0x80)
            n = 0;
        else if (c >= 0xC2 && c <= 0xDF)
            n = 1;
        else if (c >= 0xE0 && c <= 0xEF)
            n = 2, lo = c == 0xE0 ? 0xA0 : 0x80, hi = c == 0xED ? 0x9F : 0xBF;
        else if (c >= 0xF0 && c <= 0xF4)
            n = 3, lo = c == 0xF0 ? 0x90 : 0x80, hi = c == 0xF4 ? 0x8F : 0xBF;
        else
            return false;
        if (i + n >= s.size()) return false;
        for (int k = 1; k <= n; ++k) {
            const unsigned b = byte(i + k);
            if (k == 1 ? (b < lo || b > hi) : (b >> 6) != 0x2) return false;
        }
        i += n + 1;
    }
    return true;
}

// One face corner: 'i', 'i/t', 'i//n' or 'i/t/n'; only the vertex index matters for collision.
int corner_index(const std::string& token, int n_vertices, const std::string& name, int line) {
    const std::string head = token.substr(0, token.find('/'));
    std::size_t used = 0;
    long idx = 0;
    try {
        idx = std::stol(head, &used);
    } catch (const std::exception&) {
        fail(name, line, "bad face index '" + token + "'");
    }
    if (used != head.size()) fail(name, line, "bad face index '" + token + "'");
    const long resolved = idx > 0 ? idx - 1 : n_vertices + idx;  // negative indices count from the end
    if (idx == 0 || resolved < 0 || resolved >= n_vertices)
        fail(
            name, line,
            "face index " + std::to_string(idx) + " out of range (" + std::to_string(n_vertices) + " vertices so far)");
    return static_cast<int>(resolved);
}

}  // namespace

MeshSpec parse_obj(std::istream& in, const std::string& name, std::vector<int>* triangle_lines) {
    MeshSpec mesh;
    std::string text;
    int line = 0;
    while (std::getline(in, text)) {
        ++line;
        if (!utf8(text)) fail(name, line, "not UTF-8 text");
        std::istringstream ls(text);
        std::string kind;
        if (!(ls >> kind) || kind[0] == '#') continue;
        if (kind == "v") {
            double c[3];
            for (double& x : c)
                if (!(ls >> x) || !std::isfinite(x)) fail(name, line, "a vertex needs three finite coordinates");
            mesh.vertices.insert(mesh.vertices.end(), c, c + 3);
        } else if (kind == "f") {
            const int n_vertices = static_cast<int>(mesh.vertices.size() / 3);
            std::vector<int> corners;
            std::string token;
            while (ls >> token) corners.push_back(corner_index(token, n_vertices, name, line));
            if (corners.size() < 3) fail(name, line, "a face needs at least three vertices");
            for (std::size_t k = 1; k + 1 < corners.size(); ++k) {
                mesh.triangles.insert(mesh.triangles.end(), {corners[0], corners[k], corners[k + 1]});
                if (triangle_lines) triangle_lines->push_back(line);
            }
        }
    }
    if (mesh.triangles.empty()) fail(name, line, "no faces: a collision mesh needs at least one triangle");
    return mesh;
}

MeshSpec read_obj(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::invalid_argument(path + ": cannot open the .obj file");
    std::vector<int> lines;
    MeshSpec mesh = parse_obj(in, path, &lines);
    if (signed_volume(mesh) < 0)  // many files wind their faces inward: turn every face
        for (std::size_t k = 0; k + 2 < mesh.triangles.size(); k += 3)
            std::swap(mesh.triangles[k + 1], mesh.triangles[k + 2]);
    int t;
    const std::string problem = mesh_problem(mesh, &t);
    if (!problem.empty())
        throw std::invalid_argument(path + (t >= 0 ? ":" + std::to_string(lines[t]) : "") + ": " + problem);
    return mesh;
}

}  // namespace neubot
