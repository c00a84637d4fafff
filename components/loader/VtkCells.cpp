#include "components/loader/VtkCells.h"

namespace flexgraph {

namespace {

/// The vertex count a fixed-size type needs, 0 for types of any size (at least `least`), -1 if unsupported.
int fixedSize(long type, std::size_t& least) {
    least = 1;
    switch (type) {
    case 1:
        return 1;
    case 3:
        return 2;
    case 5:
        return 3;
    case 9:
    case 10:
        return 4;
    case 12:
        return 8;
    case 2:
        return 0;
    case 4:
        least = 2;
        return 0;
    case 6:
    case 7:
        least = 3;
        return 0;
    default:
        return -1;
    }
}

void addPolygon(LoadedMesh& mesh, std::span<const Index> v) {
    if (v.size() == 4) {
        mesh.quads.push_back({v[0], v[1], v[2], v[3]});
        return;
    }
    for (std::size_t j = 2; j < v.size(); ++j)
        mesh.triangles.push_back({v[0], v[j - 1], v[j]});
}

} // namespace

std::string addVtkCell(LoadedMesh& mesh, long type, std::span<const Index> v, std::size_t cell, int line) {
    std::size_t least = 1;
    const int size = fixedSize(type, least);
    const std::string name = "cell " + std::to_string(cell) + " of type " + std::to_string(type);
    if (size < 0)
        return "cell type " + std::to_string(type) + " is not supported (cell " + std::to_string(cell) +
               "; 1 vertex, 2 poly-vertex, 3 line, 4 polyline, 5 triangle, 6 triangle strip, "
               "7 polygon, 9 quad, 10 tetrahedron, 12 hexahedron are)";
    if (size > 0 && v.size() != static_cast<std::size_t>(size))
        return name + " has " + std::to_string(v.size()) + " vertices, not " + std::to_string(size);
    if (v.size() < least)
        return name + " has " + std::to_string(v.size()) + " vertices; it needs at least " + std::to_string(least);
    switch (type) {
    case 3:
    case 4:
        for (std::size_t j = 1; j < v.size(); ++j)
            mesh.edges.push_back({v[j - 1], v[j]});
        break;
    case 5:
        mesh.triangles.push_back({v[0], v[1], v[2]});
        break;
    case 6:
        for (std::size_t j = 2; j < v.size(); ++j)
            mesh.triangles.push_back(j % 2 == 0 ? Triangle{v[j - 2], v[j - 1], v[j]}
                                                : Triangle{v[j - 1], v[j - 2], v[j]});
        break;
    case 7:
        addPolygon(mesh, v);
        break;
    case 9:
        mesh.quads.push_back({v[0], v[1], v[2], v[3]});
        break;
    case 10:
        mesh.tetrahedra.push_back({v[0], v[1], v[2], v[3]});
        mesh.tetrahedronLines.push_back(line);
        break;
    case 12:
        mesh.hexahedra.push_back({v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]});
        break;
    default:
        break; // vertices
    }
    return {};
}

} // namespace flexgraph
