#pragma once
/// A topology that a topological mapping may fill (SOFA's mesh containers:
/// the *SetTopologyContainer family and MeshTopology). The mapping in the same
/// node writes the points and elements once, at init; the container then
/// initialises as if the scene had written them. A container filled this way
/// must leave its element fields unwritten in the scene.

#include <string>
#include <vector>

#include "components/topology/SolidCells.h"
#include "framework/core/Data.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

class MappableTopology : public Topology {
public:
    /// The highest element a container may hold.
    enum class Level { Point, Edge, Triangle, Quad, Tetrahedron, Hexahedron };
    virtual Level level() const = 0;

    /// What a topological mapping produces.
    struct Mapped {
        std::vector<Vec3> points;
        std::vector<Triangle> triangles;
        std::vector<Tetrahedron> tetrahedra;
        std::vector<Prism> prisms; ///< only a container that is SolidCells (MeshTopology) takes these
    };
    /// Called by the mapping `from` (in this container's node) during its
    /// init. Throws ComponentError if the scene already wrote elements here
    /// or another mapping filled it.
    void receive(const Component& from, Mapped mapped);

protected:
    /// The fields a mapping fills (points and every element list).
    virtual std::vector<const BaseData*> elementFields() const = 0;
    virtual void store(Mapped mapped) = 0;
    /// Initialises first the mappings of this node that write into this
    /// container, so that it is full before any user reads it.
    void requireMappingsInNode(InitContext& ctx);

private:
    std::string filledBy_; ///< path of the mapping that filled this container, if any
};

} // namespace flexgraph
