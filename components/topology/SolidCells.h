#pragma once
/// Prisms and pyramids, the cells SOFA's element-FEM API adds to tetrahedra
/// and hexahedra (SOFA's BaseMeshTopology lists them; flexgraph's Topology
/// interface does not, so that adding them did not touch every topology).
/// A topology that can hold them (MeshTopology) implements SolidCells too;
/// users ask through prismsOf / pyramidsOf, which give an empty list for
/// any other topology.
///
/// Corner orders are SOFA's: a prism is the triangle 0 1 2 and the triangle
/// 3 4 5 above it (3 above 0, ...); a pyramid is the quadrilateral base
/// 0 1 2 3 and the apex 4.

#include <array>
#include <vector>

#include "framework/topology/Topology.h"

namespace flexgraph {

using Prism = std::array<Index, 6>;
using Pyramid = std::array<Index, 5>;

class SolidCells {
public:
    virtual ~SolidCells() = default;
    virtual const std::vector<Prism>& prisms() const = 0;
    virtual const std::vector<Pyramid>& pyramids() const = 0;
};

inline const std::vector<Prism>& prismsOf(const Topology& topology) {
    static const std::vector<Prism> none;
    const auto* cells = dynamic_cast<const SolidCells*>(&topology);
    return cells != nullptr ? cells->prisms() : none;
}

inline const std::vector<Pyramid>& pyramidsOf(const Topology& topology) {
    static const std::vector<Pyramid> none;
    const auto* cells = dynamic_cast<const SolidCells*>(&topology);
    return cells != nullptr ? cells->pyramids() : none;
}

} // namespace flexgraph
