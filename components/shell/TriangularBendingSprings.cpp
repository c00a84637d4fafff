/// TriangularBendingSprings<Vec3d> (SOFA's tag and fields): for each edge shared
/// by exactly two triangles, a linear spring between the two vertices opposite
/// it, with the rest length their distance in the rest shape (SOFA's
/// definition; boundary edges, with one triangle, and non-manifold ones, with
/// more than two, get none, as in SOFA). Physics: SpringNetwork.h, E = 1/2 k
/// (d - L)^2 per spring with its exact Hessian, damping k_d along the spring
/// integrated implicitly (SOFA applies it explicitly), as SpringForceField.
///
/// A spring across a flat fold has no linear bending stiffness: folding the
/// two triangles by an angle theta shortens it by O(theta^2), so its energy
/// grows like theta^4 (docs/verification.md, "Membranes and bending springs").

#include <map>
#include <utility>

#include "components/spring/SpringNetwork.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/mechanics/StateComponent.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

namespace {

class TriangularBendingSprings final : public SpringNetworkForceField {
public:
    Data<double> d_stiffness{this, "stiffness", 100000.0, "stiffness of every spring (N/m); SOFA's default 1e5",
                             rules::nonNegative<double>()};
    Data<double> d_damping{this, "damping", 1.0,
                           "damping along every spring (N s/m), implicit (SOFA: explicit); SOFA's default 1",
                           rules::nonNegative<double>()};
    Link<MechanicalState> l_state{this, "mstate", "the state; default: the one in this node or an ancestor",
                                  "MechanicalState"};
    Link<Topology> l_topology{this, "topology", "the triangles; default: the topology in this node or an ancestor",
                              "Topology"};

    void init(InitContext& ctx) override {
        state_ = &resolveState<Vec3Types>(ctx, *this, l_state);
        const Topology& topology = resolveDependency(ctx, *this, l_topology, "topology");
        const std::vector<Triangle>& triangles = topology.triangles();
        if (triangles.empty())
            throw ComponentError(topology.path() + " has no triangles");
        const std::vector<Vec3> rest = state_->restCenters();
        // Each edge (sorted corners) with the triangles around it and their corner opposite it.
        std::map<std::pair<Index, Index>, std::vector<std::pair<std::size_t, Index>>> around;
        for (std::size_t t = 0; t < triangles.size(); ++t) {
            const Triangle& tri = triangles[t];
            for (int k = 0; k < 3; ++k) {
                if (tri[k] >= rest.size())
                    throw ComponentError("triangle " + std::to_string(t) + " uses point " + std::to_string(tri[k]) +
                                         ", but " + state_->path() + " has " + std::to_string(rest.size()));
                const Index a = tri[(k + 1) % 3], b = tri[(k + 2) % 3];
                around[{std::min(a, b), std::max(a, b)}].push_back({t, tri[k]});
            }
        }
        springs_.clear();
        for (const auto& [edge, sides] : around) {
            if (sides.size() != 2)
                continue;
            const Index m1 = sides[0].second, m2 = sides[1].second;
            const double length = (rest[m2] - rest[m1]).norm();
            if (!(length > 0))
                throw ComponentError("triangles " + std::to_string(sides[0].first) + " and " +
                                     std::to_string(sides[1].first) + " share the edge " + std::to_string(edge.first) +
                                     " " + std::to_string(edge.second) + " and the opposite corner " +
                                     std::to_string(m1) + " at rest: a spring there has no length");
            springs_.push_back({m1, m2, d_stiffness.value(), d_damping.value(), length, false});
        }
        if (springs_.empty())
            throw ComponentError(topology.path() + " has no edge shared by two triangles: no bending spring");
    }

    void compileInto(SystemBuilder& builder) override {
        network_.set(&state_->layout(), &state_->layout(), springs_, 3);
        SpringNetworkForceField::compileInto(builder);
    }

    std::vector<const MechanicalState*> states() const override { return {state_}; }

private:
    const MechanicalState* state_ = nullptr;
    std::vector<SpringNetwork::Spring> springs_;
};

const bool registered = registerComponent<TriangularBendingSprings>(
    {.tag = "TriangularBendingSprings",
     .description = "A spring across every edge shared by two triangles, between their opposite corners (SOFA's "
                    "bending springs)",
     .templateName = "Vec3d",
     .templateAliases = {"Vec3f"}});

} // namespace
} // namespace flexgraph
