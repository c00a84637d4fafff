#pragma once
/// The base of SOFA's topological mappings: a component that builds the
/// elements of an `output` topology container from an `input` topology, once,
/// at init (flexgraph topologies do not change during a run). SOFA writes
/// input="@../" (a node: its one topology) or input="@../grid", and
/// output="@Container", a mesh container in the mapping's own node (any of
/// SOFA's: a *SetTopologyContainer or a MeshTopology).

#include "components/topology/MappableTopology.h"
#include "framework/core/Component.h"
#include "framework/core/Data.h"

namespace flexgraph {

class TopologicalMapping : public Component {
public:
    Link<Base> l_input{this, "input",
                       "the input topology, or a node holding exactly one topology (SOFA writes input=\"@../\"); "
                       "required",
                       "topology or node"};
    Link<MappableTopology> l_output{this, "output",
                                    "the output mesh container (a *SetTopologyContainer or a MeshTopology), in this "
                                    "mapping's node; required",
                                    "mesh container (a *SetTopologyContainer or a MeshTopology)"};

    /// Whether `output` names `container` (resolved from the path as written,
    /// so the container can ask before this mapping is initialised).
    bool writesInto(const MappableTopology& container) const;

protected:
    /// The input topology, initialised; throws ComponentError naming what is wrong.
    const Topology& resolveInput(InitContext& ctx) const;
    /// The output container, checked to be in this node (not initialised:
    /// it initialises after this mapping, which fills it).
    MappableTopology& resolveOutput() const;
};

} // namespace flexgraph
