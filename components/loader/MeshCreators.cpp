/// SOFA's procedural mesh "loaders" (Sofa.Component.IO.Mesh), with their tags
/// and fields: they build a mesh instead of reading one, then apply the
/// MeshLoader options and transform like any loader.
///   GridMeshCreator: resolution = (nx, ny) vertices on the unit square of
///     the z = 0 plane, x = i/(nx-1), y = j/(ny-1), point j*nx + i; each cell
///     a quad (trianglePattern 0) or two counter-clockwise triangles split
///     along the diagonal from (i, j) to (i+1, j+1) (2, "upward"), along the
///     other one (3, "downward"), or alternating between the two in a
///     checkerboard (1). Default 2, as SOFA's.
///   StringMeshCreator: resolution = n vertices on the unit segment of the x
///     axis, x = i/(n-1), joined by n-1 edges.
/// SOFA's creators inherit MeshLoader's filename, and its scenes write
/// filename="nofile": the field is accepted, and a notice says it is not read.

#include <limits>

#include "components/loader/MeshLoader.h"
#include "framework/core/ObjectFactory.h"

namespace flexgraph {

namespace {

/// At most this many vertices: the grid and string are built in memory at
/// init, so a mistyped resolution must not ask for gigabytes.
constexpr int kMaxVertices = 1 << 22;

class MeshCreator : public MeshLoader {
public:
    Data<FilePath> d_filename{this, "filename", FilePath(),
                              "not read (SOFA's creators inherit it from MeshLoader; its scenes write \"nofile\")"};

protected:
    LoadedMesh produceMesh(InitContext& ctx, std::string& source) final {
        if (d_filename.isSet())
            ctx.diagnostics().notice(location(), path(),
                                     "filename=\"" + d_filename.value().text +
                                         "\" is not read: this creator builds "
                                         "its mesh from resolution");
        source = path();
        return create();
    }
    virtual LoadedMesh create() const = 0;
};

class GridMeshCreator final : public MeshCreator {
public:
    Data<std::array<double, 2>> d_resolution{this,
                                             "resolution",
                                             {2, 2},
                                             "the number of vertices along x and along y (whole numbers, >= 2)",
                                             wholeNumbersFrom2()};
    Data<int> d_trianglePattern{this, "trianglePattern", 2,
                                "0: quads; 1: triangles, diagonals alternating; 2: upward diagonals; 3: downward",
                                rules::inRange(0, 3)};

protected:
    LoadedMesh create() const override {
        const int nx = static_cast<int>(d_resolution.value()[0]);
        const int ny = static_cast<int>(d_resolution.value()[1]);
        if (static_cast<long long>(nx) * ny > kMaxVertices)
            throw ComponentError("resolution " + std::to_string(nx) + " x " + std::to_string(ny) +
                                 " asks for more than " + std::to_string(kMaxVertices) + " vertices");
        LoadedMesh mesh;
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
                mesh.points.emplace_back(double(i) / (nx - 1), double(j) / (ny - 1), 0.0);
        const auto at = [nx = nx](int i, int j) {
            return static_cast<Index>(j * nx + i);
        };
        for (int j = 0; j + 1 < ny; ++j)
            for (int i = 0; i + 1 < nx; ++i)
                addCell(mesh, at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1), (i + j) % 2 == 0);
        return mesh;
    }

private:
    static Rule<std::array<double, 2>> wholeNumbersFrom2() {
        return {"whole numbers >= 2", [](const std::array<double, 2>& r) {
                    for (double n : r)
                        if (!(n >= 2 && n <= kMaxVertices && n == static_cast<int>(n)))
                            return std::string("needs whole numbers of vertices, at least 2 each way");
                    return std::string();
                }};
    }

    /// Corners a b c d counter-clockwise from the cell's lower left.
    void addCell(LoadedMesh& mesh, Index a, Index b, Index c, Index d, bool even) const {
        const int pattern = d_trianglePattern.value();
        if (pattern == 0) {
            mesh.quads.push_back({a, b, c, d});
            return;
        }
        const bool upward = pattern == 2 || (pattern == 1 && even);
        if (upward) {
            mesh.triangles.push_back({a, b, c});
            mesh.triangles.push_back({a, c, d});
        } else {
            mesh.triangles.push_back({a, b, d});
            mesh.triangles.push_back({b, c, d});
        }
    }
};

class StringMeshCreator final : public MeshCreator {
public:
    Data<int> d_resolution{this, "resolution", 2, "the number of vertices", rules::inRange(2, kMaxVertices)};

protected:
    LoadedMesh create() const override {
        const int n = d_resolution.value();
        LoadedMesh mesh;
        for (int i = 0; i < n; ++i)
            mesh.points.emplace_back(double(i) / (n - 1), 0.0, 0.0);
        for (int i = 0; i + 1 < n; ++i)
            mesh.edges.push_back({static_cast<Index>(i), static_cast<Index>(i + 1)});
        return mesh;
    }
};

const bool registeredGrid = registerComponent<GridMeshCreator>(
    {.tag = "GridMeshCreator",
     .description = "Builds a grid of points on the unit square (z = 0), with quads or triangles: a cloth or a plate"});
const bool registeredString = registerComponent<StringMeshCreator>(
    {.tag = "StringMeshCreator",
     .description = "Builds a string of points on the unit segment of the x axis, joined by edges: a cable"});

} // namespace
} // namespace flexgraph
