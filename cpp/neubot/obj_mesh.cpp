#include "neubot/obj_mesh.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace neubot {
namespace {

[[noreturn]] void fail(const std::string& name, int line, const std::string& what) {
    throw std::invalid_argument(name + ":" + std::to_string(line) + ": " + what);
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
        fail(name, line, "face index " + std::to_string(idx) + " out of range (" + std::to_string(n_vertices) +
                             " vertices so far)");
    return static_cast<int>(resolved);
}

}  // namespace

MeshSpec parse_obj(std::istream& in, const std::string& name) {
    MeshSpec mesh;
    std::string text;
    int line = 0;
    while (std::getline(in, text)) {
        ++line;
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
            for (std::size_t k = 1; k + 1 < corners.size(); ++k)
                mesh.triangles.insert(mesh.triangles.end(), {corners[0], corners[k], corners[k + 1]});
        }
    }
    if (mesh.triangles.empty()) fail(name, line, "no faces: a collision mesh needs at least one triangle");
    return mesh;
}

MeshSpec read_obj(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::invalid_argument(path + ": cannot open the .obj file");
    return parse_obj(in, path);
}

}  // namespace neubot
