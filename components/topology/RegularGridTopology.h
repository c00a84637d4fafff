#pragma once
/// RegularGridTopology (SOFA's tag, fields and numbering): a box of
/// n[0] x n[1] x n[2] nodes, evenly spaced between `min` and `max` (m).
/// Node (i, j, k) has index i + n0 (j + n1 k) and sits at p0 + (i dx, j dy,
/// k dz), dx = (max - min)_x / (n0 - 1). Cell (i, j, k) is the hexahedron
///     (i,j,k) (i+1,j,k) (i+1,j+1,k) (i,j+1,k) and the same at k+1,
/// right-handed. As in SOFA the grid also lists every quad between nodes (the
/// interior ones too), two triangles per quad, and the edges of those
/// triangles (or the grid lines when triangles are off). A MechanicalObject in
/// the same node takes the nodes as its positions.

#include <array>

#include "framework/core/Data.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

class RegularGridTopology final : public Topology {
public:
    Data<std::vector<Index>> d_n{this,
                                 "n",
                                 {2, 2, 2},
                                 "nodes along x, y, z: 3 numbers, each >= 1 (1 makes the grid flat on that axis; "
                                 "a grid has hexahedra only when all three are >= 2)",
                                 {"3 numbers", [](const std::vector<Index>& n) {
                                      return n.size() == 3 ? std::string()
                                                           : "needs 3 numbers (nodes along x, y, z), got " +
                                                                 std::to_string(n.size());
                                  }}};
    Data<Vec3> d_min{this, "min", Vec3::Zero(), "lower corner of the box (m)"};
    Data<Vec3> d_max{this, "max", Vec3::Ones(), "upper corner of the box (m); above min on every axis with n > 1"};
    Data<Vec3> d_p0{this, "p0", Vec3::Zero(),
                    "position of node (0,0,0) (m), which moves the whole grid; default: min (on a flat axis "
                    "with n = 1, SOFA's rule: the middle of min and max for x and y, min for z)"};
    Data<double> d_cellWidth{this, "cellWidth", 0.0,
                             "if > 0, n is ceil((max - min) / cellWidth) + 1 on each axis (then do not set n)",
                             rules::nonNegative<double>()};
    // SOFA's older spelling, read by its parser (all three / all six, instead of n / min max).
    Data<int> d_nx{this, "nx", 0, "nodes along x, with ny and nz (SOFA's older form of n)", rules::nonNegative<int>()};
    Data<int> d_ny{this, "ny", 0, "nodes along y, with nx and nz", rules::nonNegative<int>()};
    Data<int> d_nz{this, "nz", 0, "nodes along z, with nx and ny", rules::nonNegative<int>()};
    Data<double> d_xmin{this, "xmin", 0.0, "min x (m), with ymin zmin xmax ymax zmax (SOFA's older form of min max)"};
    Data<double> d_ymin{this, "ymin", 0.0, "min y (m), with the other five bounds"};
    Data<double> d_zmin{this, "zmin", 0.0, "min z (m), with the other five bounds"};
    Data<double> d_xmax{this, "xmax", 0.0, "max x (m), with the other five bounds"};
    Data<double> d_ymax{this, "ymax", 0.0, "max y (m), with the other five bounds"};
    Data<double> d_zmax{this, "zmax", 0.0, "max z (m), with the other five bounds"};
    Data<double> d_scale{this, "scale", 1.0, "factor on xmin ... zmax (only on those, as in SOFA)",
                         rules::positive<double>()};
    Data<bool> d_computeHexaList{this, "computeHexaList", true, "list the hexahedra (cells)"};
    Data<bool> d_computeQuadList{this, "computeQuadList", true, "list every quad between neighbouring nodes"};
    Data<bool> d_computeTriangleList{this, "computeTriangleList", true,
                                     "list two triangles per quad (0 1 2 and 0 2 3), as SOFA does"};
    Data<bool> d_computeEdgeList{this, "computeEdgeList", true,
                                 "list the edges: those of the triangles when there are triangles, else the grid "
                                 "lines"};
    Data<bool> d_computePointList{this, "computePointList", true, "list the node positions"};
    Data<bool> d_createTexCoords{this, "createTexCoords", false,
                                 "texture coordinates; not supported (there is no renderer): must stay false"};

    Data<std::vector<Vec3>> d_position{this, "position", {}, "the nodes (m)", {}, BaseData::Kind::Output};
    Data<std::vector<Hexahedron>> d_hexahedra{this, "hexahedra", {}, "the cells", {}, BaseData::Kind::Output};
    Data<std::vector<Quad>> d_quads{this, "quads", {}, "the quads", {}, BaseData::Kind::Output};
    Data<std::vector<Triangle>> d_triangles{this, "triangles", {}, "the triangles", {}, BaseData::Kind::Output};
    Data<std::vector<Edge>> d_edges{this, "edges", {}, "the edges", {}, BaseData::Kind::Output};

    void init(InitContext& ctx) override;

    const std::vector<Vec3>& points() const override { return d_position.value(); }
    const std::vector<Edge>& edges() const override { return d_edges.value(); }
    const std::vector<Triangle>& triangles() const override { return d_triangles.value(); }
    const std::vector<Quad>& quads() const override { return d_quads.value(); }
    const std::vector<Tetrahedron>& tetrahedra() const override { return noTetrahedra_; }
    const std::vector<Hexahedron>& hexahedra() const override { return d_hexahedra.value(); }

    /// Nodes per axis, after init (cellWidth applied).
    const std::array<Index, 3>& nodesPerAxis() const { return n_; }
    /// The index of node (i, j, k).
    Index node(Index i, Index j, Index k) const { return i + n_[0] * (j + n_[1] * k); }

private:
    void readOlderForm();
    void checkResolution();
    /// Fills the output lists.
    void build();
    static double listBytes(double nodes);
    std::vector<Vec3> nodePositions() const;
    std::vector<Quad> allQuads() const;
    std::vector<Edge> gridLines() const;

    std::array<Index, 3> n_{2, 2, 2};
    Vec3 lo_ = Vec3::Zero(), hi_ = Vec3::Ones(); ///< the box, from min max or xmin ... zmax
    std::vector<Tetrahedron> noTetrahedra_;
};

} // namespace flexgraph
