#include "components/topology/TopologicalMapping.h"

#include "framework/core/Node.h"
#include "framework/core/PathResolver.h"

namespace flexgraph {

bool TopologicalMapping::writesInto(const MappableTopology& container) const {
    if (l_output.empty())
        return false;
    std::string why;
    return paths::findObject(*node(), l_output.path(), why) == &container;
}

const Topology& TopologicalMapping::resolveInput(InitContext& ctx) const {
    if (l_input.empty())
        throw ComponentError("set input, the topology to map from (e.g. input=\"@../\" or input=\"@../grid\")");
    Topology* input = dynamic_cast<Topology*>(l_input.get());
    if (input == nullptr) {
        const auto* from = dynamic_cast<const Node*>(l_input.get());
        if (from == nullptr)
            throw ComponentError("input=\"@" + l_input.path() + "\" names " + l_input.get()->path() +
                                 ", which is neither a topology nor a node");
        std::string names;
        int count = 0;
        for (const auto& c : from->components())
            if (auto* t = dynamic_cast<Topology*>(c.get())) {
                input = t;
                names += (count++ ? ", " : "") + c->name();
            }
        if (count != 1)
            throw ComponentError("input=\"@" + l_input.path() + "\" names node " + from->path() + ", which holds " +
                                 (count == 0 ? std::string("no topology") : "several topologies (" + names + ")") +
                                 "; name the topology itself");
    }
    if (input == l_output.get())
        throw ComponentError("input and output are the same topology");
    ctx.require(*input);
    return *input;
}

MappableTopology& TopologicalMapping::resolveOutput() const {
    MappableTopology* out = l_output.get();
    if (out == nullptr)
        throw ComponentError("set output, the topology container to fill (e.g. output=\"@Container\")");
    if (out->node() != node())
        throw ComponentError("output " + out->path() + " must be in this mapping's node " + node()->path() +
                             ", so that it is filled before the components using it read it");
    return *out;
}

} // namespace flexgraph
