#pragma once
/// MeshTopology: points and elements written in the scene or copied from a
/// loader with src="@loader" (SOFA's tag and fields), or filled by a
/// topological mapping in its node (output="@mesh"), as SOFA's mappings
/// write into any mesh container.

#include "components/topology/MappableTopology.h"
#include "framework/core/Data.h"

namespace flexgraph {

class MeshTopology final : public MappableTopology {
public:
    Data<std::vector<Vec3>> d_position{this, "position", {}, "point coordinates (m)"};
    Data<std::vector<Edge>> d_edges{this, "edges", {}, "edges (line elements), pairs of point indices"};
    Data<std::vector<Triangle>> d_triangles{this, "triangles", {}, "triangles, triples of point indices"};
    Data<std::vector<Quad>> d_quads{this, "quads", {}, "quads, four point indices each"};
    Data<std::vector<Tetrahedron>> d_tetrahedra{this, "tetrahedra", {}, "tetrahedra, four point indices each"};
    Data<std::vector<Hexahedron>> d_hexahedra{this, "hexahedra", {}, "hexahedra, eight point indices each"};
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

    Level level() const override { return Level::Hexahedron; }

protected:
    std::vector<const BaseData*> elementFields() const override {
        return {&d_position, &d_edges, &d_triangles, &d_quads, &d_tetrahedra, &d_hexahedra};
    }
    void store(Mapped mapped) override {
        d_position.setValue(std::move(mapped.points));
        d_triangles.setValue(std::move(mapped.triangles));
        d_tetrahedra.setValue(std::move(mapped.tetrahedra));
    }
};

} // namespace flexgraph
