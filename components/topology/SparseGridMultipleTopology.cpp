/// SparseGridMultipleTopology (SOFA's tag and fields): SparseGridTopology
/// over several closed surfaces, `fileTopologies`, each a region with its
/// own stiffness and mass coefficient (stiffnessCoefs, massCoefs; one per
/// file), e.g. a soft body holding a stiff inclusion.
///
/// Each surface is voxelised on the finest grid (nbVirtualFinerLevels below
/// this one), and the regions are merged in file order, as SOFA merges them:
///   a cell inside surface i (or on it, without fillWeighted) takes c_i;
///   a cell on surface i (with fillWeighted) takes (c + c_i) / 2 of the
///   coefficient c it had (c_i with erasePreviousCoef), 0 before any region,
///   so that a boundary cell of the first region weighs c_i / 2;
/// so a region listed later overrides an earlier one it lies in. The levels
/// above are built from the finest as in SparseGridTopology: their
/// coefficients are the means of their sub-cells'. The grid's default box
/// is the surfaces' bounding box, widened by 1 % each way.
///
/// What differs from SOFA: SOFA skips a missing file and pads missing
/// coefficients with 1 (with a warning): both are errors here.
/// finestConnectivity="true" (SOFA's default for this tag) cuts the finest
/// cells apart where `fileTopology`'s surface does not cross their shared
/// face, and SOFA's ramification then duplicates a hexahedron whose material
/// falls apart in pieces: flexgraph builds the grid without those cuts, so it
/// refuses finestConnectivity="true", and, with computeRamifications, a
/// hexahedron whose finest cells make more than one 6-connected piece.
/// fileTopology is then unused (SOFA reads it only for those cuts); the file
/// must exist.

#include <string>
#include <vector>

#include "components/topology/SparseGridTopology.h"
#include "framework/core/ObjectFactory.h"
#include "framework/core/Text.h"

namespace flexgraph {

namespace {

class SparseGridMultipleTopology final : public SparseGridTopology {
public:
    Data<std::vector<std::string>> d_fileTopologies{
        this,
        "fileTopologies",
        {},
        "the regions' closed surfaces (mesh files), in order: a later region overrides "
        "an earlier one it lies in"};
    Data<std::vector<double>> d_stiffnessCoefs{this,
                                               "stiffnessCoefs",
                                               {},
                                               "each region's stiffness coefficient (scales Young's modulus), one "
                                               "per file in fileTopologies"};
    Data<std::vector<double>> d_massCoefs{this,
                                          "massCoefs",
                                          {},
                                          "each region's mass coefficient (scales the density), one per file in "
                                          "fileTopologies"};
    Data<bool> d_erasePreviousCoef{this, "erasePreviousCoef", false,
                                   "a cell on a region's surface takes that region's coefficient, not the mean of it "
                                   "and the one it had"};
    Data<bool> d_computeRamifications{this, "computeRamifications", true,
                                      "SOFA: duplicate a hexahedron whose material falls apart in pieces; flexgraph "
                                      "refuses such a grid when true (see the component's description)"};
    Data<bool> d_finestConnectivity{this, "finestConnectivity", true,
                                    "SOFA: cut the finest cells apart where fileTopology's surface does not cross "
                                    "their shared face; only false is supported (SOFA's default is true)"};

    void init(InitContext& ctx) override {
        if (d_finestConnectivity.value())
            throw ComponentError("finestConnectivity=\"true\" (SOFA's default here) is not supported: it cuts the "
                                 "finest cells apart where the surface does not cross their shared face, and "
                                 "duplicates hexahedra (SOFA's ramification); set finestConnectivity=\"false\"");
        SparseGridTopology::init(ctx);
        if (d_computeRamifications.value())
            refuseRamifiedCells();
    }

protected:
    std::vector<ClosedSurface> readSurfaces() override {
        for (const BaseData* field :
             {static_cast<const BaseData*>(&d_position), static_cast<const BaseData*>(&d_triangles),
              static_cast<const BaseData*>(&d_quads)})
            if (field->isSet())
                throw ComponentError("'" + field->name() +
                                     "' is not an input here: the regions come from "
                                     "fileTopologies");
        if (!l_src.empty())
            throw ComponentError("src is not an input here: the regions come from fileTopologies");
        const std::vector<std::string>& files = d_fileTopologies.value();
        if (files.empty())
            throw ComponentError("fileTopologies is empty: give the regions' closed surfaces");
        for (const Data<std::vector<double>>* coefs : {&d_stiffnessCoefs, &d_massCoefs}) {
            if (coefs->value().size() != files.size())
                throw ComponentError(coefs->name() + " has " + std::to_string(coefs->value().size()) + " values for " +
                                     std::to_string(files.size()) + " files in fileTopologies: give one per file");
            for (double c : coefs->value())
                if (!(c >= 0))
                    throw ComponentError(coefs->name() + " must be >= 0, not " + text::formatDouble(c));
        }
        if (d_fileTopology.isSet())
            resolveFile(d_fileTopology.value()); // unused (see the top), but a missing file is an error
        std::vector<ClosedSurface> surfaces;
        for (const std::string& file : files)
            surfaces.push_back(readSurfaceFile(FilePath{file}));
        return surfaces;
    }

    Voxels finestVoxels(const GridBox& finest, const std::vector<ClosedSurface>& surfaces) const override {
        Voxels v;
        v.kinds.assign(finest.cellCount(), CellKind::Outside);
        v.stiffness.assign(finest.cellCount(), 0.0);
        v.mass.assign(finest.cellCount(), 0.0);
        const bool weighted = d_fillWeighted.value(), erase = d_erasePreviousCoef.value();
        for (std::size_t i = 0; i < surfaces.size(); ++i) {
            const std::vector<CellKind> region = voxelizeClosedSurface(finest, surfaces[i]);
            const double stiffness = d_stiffnessCoefs.value()[i], mass = d_massCoefs.value()[i];
            for (std::size_t c = 0; c < region.size(); ++c) {
                if (region[c] == CellKind::Inside || (region[c] == CellKind::Boundary && !weighted)) {
                    v.kinds[c] = CellKind::Inside;
                    v.stiffness[c] = stiffness;
                    v.mass[c] = mass;
                } else if (region[c] == CellKind::Boundary) {
                    if (v.kinds[c] != CellKind::Inside)
                        v.kinds[c] = CellKind::Boundary;
                    v.stiffness[c] = erase ? stiffness : (v.stiffness[c] + stiffness) / 2;
                    v.mass[c] = erase ? mass : (v.mass[c] + mass) / 2;
                }
            }
        }
        return v;
    }

private:
    /// Throws ComponentError naming the first hexahedron whose finest cells
    /// (those not outside every region) make more than one piece, 6-connected
    /// within the hexahedron: SOFA would duplicate it.
    void refuseRamifiedCells() const {
        const int side = 1 << virtualFinerLevels();
        const GridBox& coarse = grid();
        const GridBox& fine = finestGrid();
        const std::array<Index, 3> c = coarse.cellsPerAxis();
        std::vector<int> piece(std::size_t(side) * side * side);
        std::vector<std::array<int, 3>> stack;
        for (std::size_t h = 0; h < regularCells().size(); ++h) {
            const std::size_t cell = regularCells()[h];
            const std::array<Index, 3> origin{Index(cell % c[0] * side), Index(cell / c[0] % c[1] * side),
                                              Index(cell / (std::size_t(c[0]) * c[1]) * side)};
            const auto filled = [&](const std::array<int, 3>& s) {
                return finest().kinds[fine.cell(origin[0] + s[0], origin[1] + s[1], origin[2] + s[2])] !=
                       CellKind::Outside;
            };
            const auto at = [&](const std::array<int, 3>& s) -> int& {
                return piece[std::size_t(s[0]) + std::size_t(side) * (std::size_t(s[1]) + std::size_t(side) * s[2])];
            };
            std::fill(piece.begin(), piece.end(), 0);
            int pieces = 0;
            for (int k = 0; k < side; ++k)
                for (int j = 0; j < side; ++j)
                    for (int i = 0; i < side; ++i) {
                        if (!filled({i, j, k}) || at({i, j, k}) != 0)
                            continue;
                        if (++pieces > 1)
                            throw ComponentError(
                                "hexahedron " + std::to_string(h) +
                                " holds material in separate pieces at the finest level: SOFA's ramification "
                                "would duplicate it, which flexgraph does not do (computeRamifications=\"false\" "
                                "keeps it as one hexahedron, or refine the grid)");
                        stack.assign(1, {i, j, k});
                        at({i, j, k}) = pieces;
                        while (!stack.empty()) {
                            const std::array<int, 3> s = stack.back();
                            stack.pop_back();
                            for (int axis = 0; axis < 3; ++axis)
                                for (int step : {-1, 1}) {
                                    std::array<int, 3> n = s;
                                    n[axis] += step;
                                    if (n[axis] < 0 || n[axis] >= side || !filled(n) || at(n) != 0)
                                        continue;
                                    at(n) = pieces;
                                    stack.push_back(n);
                                }
                        }
                    }
        }
    }
};

const bool registered = registerComponent<SparseGridMultipleTopology>(
    {.tag = "SparseGridMultipleTopology",
     .description = "SparseGridTopology over several closed surfaces, each a region with its own stiffness and mass "
                    "coefficients (a soft body with stiff inclusions)"});

} // namespace
} // namespace flexgraph
