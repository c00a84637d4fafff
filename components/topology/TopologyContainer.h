#pragma once
/// SOFA's *SetTopologyContainer family (PointSet, EdgeSet, TriangleSet,
/// QuadSet, TetrahedronSet, HexahedronSet): a static topology whose elements
/// are written in the scene, copied from a loader (src="@loader") or produced
/// by a topological mapping in the same node (Hexa2TetraTopologicalMapping,
/// Tetra2TriangleTopologicalMapping). As in SOFA, a container lists its lower
/// elements too: the edges of its triangles or tetrahedra, and the faces of
/// its tetrahedra, when they are not given. flexgraph topologies never change
/// during a run.

#include <string>

#include "components/topology/MappableTopology.h"
#include "framework/core/Data.h"

namespace flexgraph {

class TopologyContainer : public MappableTopology {
public:
    Data<std::vector<Vec3>> d_position{this,
                                       "position",
                                       {},
                                       "point coordinates (m); may stay empty when the "
                                       "state holds the points"};
    Data<std::vector<Edge>> d_edges{this, "edges", {}, "edges; default: those of the triangles or tetrahedra"};
    Data<std::vector<Triangle>> d_triangles{
        this, "triangles", {}, "triangles; default (TetrahedronSet): every face of the tetrahedra"};
    Data<std::vector<Quad>> d_quads{this, "quads", {}, "quads, four point indices each"};
    Data<std::vector<Tetrahedron>> d_tetrahedra{this, "tetrahedra", {}, "tetrahedra, four point indices each"};
    Data<std::vector<Hexahedron>> d_hexahedra{this, "hexahedra", {}, "hexahedra, eight point indices each"};
    Link<Base> l_src{this, "src", "copy same-named fields (position, triangles, ...) from this object, e.g. a loader",
                     "object", BaseLink::Role::Source};
    /// SOFA's fragments (examples/Objects/*SetTopology.xml) write fileTopology="".
    Data<std::string> d_fileTopology{
        this, "fileTopology", "",
        "SOFA's mesh file read by the container itself; flexgraph reads meshes with a loader (src=\"@loader\"), "
        "so only an empty value is accepted",
        Rule<std::string>{"empty", [](const std::string& f) {
                              return f.empty() ? std::string()
                                               : "must be empty: read '" + f +
                                                     "' with a mesh loader and write src=\"@loader\"";
                          }}};

    TopologyContainer();
    void init(InitContext& ctx) override;

    const std::vector<Vec3>& points() const override { return d_position.value(); }
    const std::vector<Edge>& edges() const override { return d_edges.value(); }
    const std::vector<Triangle>& triangles() const override { return d_triangles.value(); }
    const std::vector<Quad>& quads() const override { return d_quads.value(); }
    const std::vector<Tetrahedron>& tetrahedra() const override { return d_tetrahedra.value(); }
    const std::vector<Hexahedron>& hexahedra() const override { return d_hexahedra.value(); }

protected:
    std::vector<const BaseData*> elementFields() const override {
        return {&d_position, &d_edges, &d_triangles, &d_quads, &d_tetrahedra, &d_hexahedra};
    }
    void store(Mapped mapped) override;

private:
    void checkLevel() const;
    void deriveLowerElements();
};

} // namespace flexgraph
