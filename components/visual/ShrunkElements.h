#pragma once
/// The elements of a topology drawn one by one, as SOFA's VisualMesh draws
/// them: each element's faces with vertices of their own, pulled toward the
/// element's centre c by a fraction s of the way (p' = c + (1 - s)(p - c)), so
/// the gaps show the mesh. Only the elements of the highest dimension the
/// topology has are drawn: tetrahedra, pyramids, prisms and hexahedra (the
/// last three of SOFA's element-FEM API, SolidCells.h), else triangles and
/// quads (a triangle that is half of a listed quad, as a grid lists them, is
/// not drawn again), else edges (as thin tubes). A volume element's faces are turned to
/// face away from its centre, whatever the node order.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "framework/render/RenderScene.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

class ShrunkElements {
public:
    /// Takes the elements of `topology`; throws ComponentError when it has none.
    void build(const Topology& topology);

    /// One past the largest vertex index the elements use.
    std::size_t vertexCountNeeded() const { return vertexCountNeeded_; }
    /// "volume elements", "triangles and quads" ... for messages.
    const std::string& drawn() const { return drawn_; }
    std::size_t elementCount() const { return elements_.size(); }

    /// Appends the shrunk elements at `points` to `scene`; colours per vertex
    /// of `points` (empty: each kind's own colour); `lit` shades the faces.
    void draw(const std::vector<Vec3>& points, double space, const std::vector<RenderColor>& vertexColors, bool lit,
              RenderScene& scene) const;

    enum class Kind : std::uint8_t { Tetrahedron, Pyramid, Prism, Hexahedron, Triangle, Quad, Edge };

private:
    struct Element {
        Kind kind;
        std::array<Index, 8> corners;
    };

    void add(Kind kind, const Index* corners, int count);
    void drawFaces(const Element& e, const std::vector<Vec3>& points, double space,
                   const std::vector<RenderColor>& vertexColors, SurfaceMesh& mesh) const;

    std::vector<Element> elements_;
    std::size_t vertexCountNeeded_ = 0;
    std::string drawn_;
};

} // namespace flexgraph
