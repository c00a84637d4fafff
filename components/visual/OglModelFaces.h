#pragma once
/// The faces an OglModel draws: triangles and quads written (or taken from a
/// loader through src), else those of a topology, a volume's being the
/// boundary surface of its tetrahedra. Quads are drawn as two triangles
/// (0 1 2, 0 2 3), SOFA's split.

#include <cstddef>
#include <string>
#include <vector>

#include "framework/math/Types.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

struct OglModelFaces {
    std::vector<Triangle> triangles;
    std::vector<Quad> quads;
    std::string origin; ///< where they come from, for messages ("triangles/quads", "topology '/root/t'")

    /// `origin` says where they come from in messages (e.g. "src '@loader'").
    static OglModelFaces fromFields(const std::vector<Triangle>& triangles, const std::vector<Quad>& quads,
                                    std::string origin);
    /// The boundary of its tetrahedra if it has any, else its triangles, else its quads.
    static OglModelFaces fromTopology(const Topology& topology);
    /// What an OglModel without vertices of its own draws of its topology: the
    /// boundary of the tetrahedra, else the triangles, else the quads split
    /// (q0 q1 q2), (q0 q2 q3).
    static std::vector<Triangle> stateSurface(const Topology& topology);

    /// The triangles to draw, quads split; throws ComponentError when there is
    /// none (unless `mayBeEmpty`: the model draws lines) or a vertex index is
    /// not below `vertexCount` (`owner` names the model).
    std::vector<Triangle> drawnTriangles(std::size_t vertexCount, const std::string& owner, bool mayBeEmpty) const;
};

} // namespace flexgraph
