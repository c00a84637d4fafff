#include "components/shell/BendingSprings.h"

#include <set>

#include "framework/core/Node.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/mechanics/StateComponent.h"
#include "framework/topology/Topology.h"

namespace flexgraph::shell {

namespace {

/// Adds the springs between two elements on `edge` (`first` listed before `later`).
void addPair(const std::pair<Index, Index>& edge, const EdgeSide& first, const EdgeSide& later,
             const std::vector<Vec3>& rest, double stiffness, double damping, const BendingSpringRule& rule,
             const std::string& elements, std::set<std::pair<Index, Index>>& made,
             std::vector<SpringNetwork::Spring>& springs) {
    const std::pair<Index, Index> ends[2] = {{first.nearFirst, later.nearFirst}, {first.nearSecond, later.nearSecond}};
    for (int k = 0; k < (rule.throughBothEnds ? 2 : 1); ++k) {
        const auto [from, to] = ends[k];
        if (from == to && rule.skipSamePoint)
            continue;
        if (rule.distinctPairs && !made.insert({std::min(from, to), std::max(from, to)}).second)
            continue;
        const double length = (rest[to] - rest[from]).norm();
        if (!(length > 0))
            throw ComponentError(elements + " " + std::to_string(first.element) + " and " +
                                 std::to_string(later.element) + " around the edge " + std::to_string(edge.first) +
                                 " " + std::to_string(edge.second) +
                                 " give a spring of zero rest length between points " + std::to_string(from) + " and " +
                                 std::to_string(to));
        springs.push_back({from, to, stiffness, damping, length, false});
    }
}

} // namespace

std::vector<SpringNetwork::Spring> bendingSprings(const SidesOfEdges& sides, const std::vector<Vec3>& rest,
                                                  double stiffness, double damping, const BendingSpringRule& rule,
                                                  const std::string& elements) {
    std::vector<SpringNetwork::Spring> springs;
    std::set<std::pair<Index, Index>> made;
    for (const auto& [edge, around] : sides) {
        if (rule.onlyEdgesWithTwo && around.size() != 2)
            continue;
        for (std::size_t later = 1; later < around.size(); ++later)
            addPair(edge, around[0], around[later], rest, stiffness, damping, rule, elements, made, springs);
    }
    return springs;
}

BendingSpringsForceField::BendingSpringsForceField(double defaultStiffness, double defaultDamping,
                                                   const std::string& elements)
    : elements_(elements)
    , d_stiffness{this, "stiffness", defaultStiffness,
                  "stiffness of every spring (N/m); SOFA's default " + text::formatDouble(defaultStiffness),
                  rules::nonNegative<double>()}
    , d_damping{this, "damping", defaultDamping,
                "damping along every spring (N s/m), implicit (SOFA: explicit); SOFA's default " +
                    text::formatDouble(defaultDamping),
                rules::nonNegative<double>()}
    , l_state{this, "mstate", "the state; default: the one in this node or an ancestor", "MechanicalState"}
    , l_topology{this, "topology", "the " + elements + "; default: the topology in this node or an ancestor",
                 "Topology"} {
}

void BendingSpringsForceField::init(InitContext& ctx) {
    state_ = &resolveState<Vec3Types>(ctx, *this, l_state);
    const Topology& topology = resolveDependency(ctx, *this, l_topology, "topology");
    springs_ = buildSprings(topology, *state_);
    if (springs_.empty())
        throw ComponentError(topology.path() + " has no edge shared by two " + elements_ + ": no bending spring");
}

void BendingSpringsForceField::compileInto(SystemBuilder& builder) {
    network_.set(&state_->layout(), &state_->layout(), springs_, 3);
    SpringNetworkForceField::compileInto(builder);
}

std::vector<const MechanicalState*> BendingSpringsForceField::states() const {
    return {state_};
}

} // namespace flexgraph::shell
