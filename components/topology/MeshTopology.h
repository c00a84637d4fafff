#pragma once
/// MeshTopology: points and elements written in the scene, copied from a
/// loader with src="@loader", read from a mesh file with filename (as SOFA's
/// MeshTopology reads one; components/loader/MeshFile.h), or filled by a
/// topological mapping in its node (output="@mesh"), as SOFA's mappings
/// write into any mesh container (SOFA's tag and fields).

#include "components/topology/MappableTopology.h"
#include "framework/core/Data.h"

namespace flexgraph {

class MeshTopology final : public MappableTopology, public SolidCells {
public:
    Data<std::vector<Vec3>> d_position{this, "position", {}, "point coordinates (m)"};
    Data<std::vector<Edge>> d_edges{this, "edges", {}, "edges (line elements), pairs of point indices"};
    Data<std::vector<Triangle>> d_triangles{this, "triangles", {}, "triangles, triples of point indices"};
    Data<std::vector<Quad>> d_quads{this, "quads", {}, "quads, four point indices each"};
    Data<std::vector<Tetrahedron>> d_tetrahedra{this, "tetrahedra", {}, "tetrahedra, four point indices each"};
    Data<std::vector<Hexahedron>> d_hexahedra{this, "hexahedra", {}, "hexahedra, eight point indices each"};
    Data<std::vector<Prism>> d_prisms{
        this, "prisms", {}, "prisms (wedges), six point indices each: the triangle 0 1 2, then 3 4 5 above it"};
    Data<std::vector<Pyramid>> d_pyramids{this,
                                          "pyramids",
                                          {},
                                          "pyramids, five point indices each: the quadrilateral base 0 1 2 3, then the "
                                          "apex"};
    Data<FilePath> d_filename{
        this, "filename", FilePath(),
        "a mesh file (.obj, .off, .stl, .msh, .vtk, .vtu, .vtp) to read the points and elements from, "
        "instead of writing them or giving src"};
    Link<Base> l_src{this, "src", "copy same-named fields (position, edges, ...) from this object, e.g. a loader",
                     "object", BaseLink::Role::Source};

    MeshTopology();
    void init(InitContext& ctx) override;

    const std::vector<Vec3>& points() const override { return d_position.value(); }
    const std::vector<Edge>& edges() const override { return d_edges.value(); }
    const std::vector<Triangle>& triangles() const override { return d_triangles.value(); }
    const std::vector<Quad>& quads() const override { return d_quads.value(); }
    const std::vector<Tetrahedron>& tetrahedra() const override { return d_tetrahedra.value(); }
    const std::vector<Hexahedron>& hexahedra() const override { return d_hexahedra.value(); }
    const std::vector<Prism>& prisms() const override { return d_prisms.value(); }
    const std::vector<Pyramid>& pyramids() const override { return d_pyramids.value(); }

    Level level() const override { return Level::Hexahedron; }

protected:
    std::vector<const BaseData*> elementFields() const override {
        return {&d_position, &d_edges, &d_triangles, &d_quads, &d_tetrahedra, &d_hexahedra, &d_prisms, &d_pyramids};
    }
    void store(Mapped mapped) override {
        d_position.setValue(std::move(mapped.points));
        d_triangles.setValue(std::move(mapped.triangles));
        d_tetrahedra.setValue(std::move(mapped.tetrahedra));
        d_prisms.setValue(std::move(mapped.prisms));
    }

private:
    void readFile();
};

} // namespace flexgraph
