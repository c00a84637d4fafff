#pragma once
/// What the mesh-reader fuzz targets share: the input bytes become a file
/// (the readers take a path), and a mesh that reads must be consistent:
/// every element's vertices are points of the mesh, every tetrahedron has
/// the file line it came from, normals and texture coordinates are per point
/// (or absent), and every group is a run of its elements. A std::runtime_error is the expected
/// answer to a bad file; any other exception escapes and libFuzzer reports it.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "components/loader/LoadedMesh.h"

namespace flexgraph::fuzz {

/// Writes the input to a file of this process (in the working folder) and returns its path.
inline std::string inputFile(const std::uint8_t* data, std::size_t size, const char* extension) {
    const std::string path = "fuzz-input-" + std::to_string(::getpid()) + extension;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return path;
}

template <class Elements>
void requireVerticesInMesh(const Elements& elements, std::size_t points, const char* what) {
    for (const auto& e : elements)
        for (Index v : e)
            if (v >= points) {
                std::fprintf(stderr, "mesh fuzzing: a %s uses point %u of %zu\n", what, v, points);
                std::abort();
            }
}

template <class Elements>
void requireGroupsInside(const std::vector<PrimitiveGroup>& groups, const Elements& elements, const char* what) {
    for (const PrimitiveGroup& g : groups)
        if (g.count == 0 || g.first + g.count > elements.size()) {
            std::fprintf(stderr, "mesh fuzzing: a %s group [%zu, +%zu) of %zu\n", what, g.first, g.count,
                         elements.size());
            std::abort();
        }
}

inline void requirePerPoint(std::size_t values, std::size_t points, const char* what) {
    if (values != 0 && values != points) {
        std::fprintf(stderr, "mesh fuzzing: %zu %s for %zu points\n", values, what, points);
        std::abort();
    }
}

/// Reads the input with `read` and checks what it returns.
template <class Reader>
int readAndCheck(const std::uint8_t* data, std::size_t size, const char* extension, Reader read) {
    const std::string path = inputFile(data, size, extension);
    LoadedMesh mesh;
    try {
        mesh = read(path);
    } catch (const std::runtime_error&) {
        std::remove(path.c_str());
        return 0; // expected for a bad file
    }
    std::remove(path.c_str());
    const std::size_t n = mesh.points.size();
    requireVerticesInMesh(mesh.edges, n, "line");
    requireVerticesInMesh(mesh.triangles, n, "triangle");
    requireVerticesInMesh(mesh.quads, n, "quad");
    requireVerticesInMesh(mesh.tetrahedra, n, "tetrahedron");
    requireVerticesInMesh(mesh.hexahedra, n, "hexahedron");
    requirePerPoint(mesh.normals.size(), n, "normals");
    requirePerPoint(mesh.texcoords.size(), n, "texture coordinates");
    requireGroupsInside(mesh.edgeGroups, mesh.edges, "line");
    requireGroupsInside(mesh.triangleGroups, mesh.triangles, "triangle");
    requireGroupsInside(mesh.quadGroups, mesh.quads, "quad");
    if (mesh.tetrahedronLines.size() != mesh.tetrahedra.size()) {
        std::fprintf(stderr, "mesh fuzzing: %zu tetrahedra but %zu line numbers\n", mesh.tetrahedra.size(),
                     mesh.tetrahedronLines.size());
        std::abort();
    }
    return 0;
}

} // namespace flexgraph::fuzz
