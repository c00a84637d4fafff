#include "components/topology/MappableTopology.h"

#include "components/topology/TopologicalMapping.h"
#include "framework/core/Node.h"

namespace flexgraph {

void MappableTopology::receive(const Component& from, Mapped mapped) {
    if (!filledBy_.empty())
        throw ComponentError(path() + " is already the output of " + filledBy_);
    for (const BaseData* f : elementFields()) {
        if (!f->isSet())
            continue;
        // SOFA's scenes often link the output's points to the input's
        // (position="@grid.position"): the same points, so nothing to refuse.
        if (f->name() == "position" && points() == mapped.points)
            continue;
        throw ComponentError(path() + " sets '" + f->name() + "'" +
                             (f->name() == "position" ? " to other points than the mapping's input" : "") +
                             ", but as the mapping's output its elements come from the mapping");
    }
    filledBy_ = from.path();
    store(std::move(mapped));
}

void MappableTopology::requireMappingsInNode(InitContext& ctx) {
    // A mapping writing into this container sits in its node (TopologicalMapping checks that).
    for (const auto& c : node()->components())
        if (auto* mapping = dynamic_cast<TopologicalMapping*>(c.get()); mapping && mapping->writesInto(*this))
            ctx.require(*mapping);
}

} // namespace flexgraph
