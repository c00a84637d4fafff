#pragma once
/// A mesh topology: points and the elements connecting them (SOFA's
/// BaseMeshTopology). Components find theirs in their node or an ancestor,
/// or through an explicit `topology` link.

#include <cstddef>
#include <vector>

#include "framework/core/Component.h"
#include "framework/math/Types.h"

namespace flexgraph {

class Topology : public Component {
public:
    /// Point coordinates (m); may be empty when the state alone holds them.
    virtual const std::vector<Vec3>& points() const = 0;
    virtual const std::vector<Edge>& edges() const = 0;
    virtual const std::vector<Triangle>& triangles() const = 0;
    virtual const std::vector<Quad>& quads() const = 0;
    virtual const std::vector<Tetrahedron>& tetrahedra() const = 0;
    virtual const std::vector<Hexahedron>& hexahedra() const = 0;

    /// Number of points: the coordinates' count, else one past the largest index used.
    std::size_t pointCount() const;
};

} // namespace flexgraph
