/// SOFA's TopologyModifier and GeometryAlgorithms companions
/// (TetrahedronSetTopologyModifier, TriangleSetGeometryAlgorithms, ...). In
/// SOFA they change a container's elements during a run (cutting, removing)
/// and answer geometric queries for it. flexgraph topologies are static and
/// its components compute their own geometry, so these have no work to do;
/// they are accepted so that SOFA scenes load, but they must sit next to a
/// container of their level or a MeshTopology (as SOFA requires), and a
/// notice says that they are inert.

#include "components/topology/MappableTopology.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"

namespace flexgraph {

namespace {

template <MappableTopology::Level L>
class TopologyCompanion final : public Component {
public:
    void init(InitContext& ctx) override {
        // A container of this level or above, or a MeshTopology (which holds
        // every level), as SOFA's companions work on either.
        const MappableTopology* container = nullptr;
        for (const auto& c : node()->components())
            if (auto* t = dynamic_cast<const MappableTopology*>(c.get()); t && t->level() >= L)
                container = t;
        if (container == nullptr)
            throw ComponentError("<" + tag() + "> needs a topology container of its kind in its node " +
                                 node()->path());
        ctx.diagnostics().notice(location(), path(),
                                 "<" + tag() +
                                     "> has nothing to do: flexgraph topologies do not change during a "
                                     "run (" +
                                     container->path() + " stays as initialised)");
    }
};

template <MappableTopology::Level L>
bool registerPair(const std::string& element) {
    const std::string what = " for a " + element +
                             "SetTopologyContainer: accepted for SOFA scenes, inert "
                             "(topologies are static)";
    return registerComponent<TopologyCompanion<L>>(
               {.tag = element + "SetTopologyModifier", .description = "SOFA's topology modifier" + what}) &&
           registerComponent<TopologyCompanion<L>>({.tag = element + "SetGeometryAlgorithms",
                                                    .description = "SOFA's geometry queries" + what,
                                                    .templateName = "Vec3d",
                                                    .templateAliases = {"Vec3f", "Rigid3d"}});
}

using L = MappableTopology::Level;
const bool registered = registerPair<L::Point>("Point") && registerPair<L::Edge>("Edge") &&
                        registerPair<L::Triangle>("Triangle") && registerPair<L::Quad>("Quad") &&
                        registerPair<L::Tetrahedron>("Tetrahedron") && registerPair<L::Hexahedron>("Hexahedron");

} // namespace
} // namespace flexgraph
