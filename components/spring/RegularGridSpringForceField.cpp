/// RegularGridSpringForceField (SOFA's tag and fields): springs along a
/// RegularGridTopology, built as SOFA builds them: a spring on every grid
/// line between neighbouring nodes (lines), both diagonals of every face
/// (quads), and the four body diagonals of every cell (cubes). A spring's
/// rest length L is its length in the grid, its stiffness the family's value
/// divided by L (so the value given is in N), likewise damping. `stiffness`
/// and `damping` set the three families (SOFA's aliases); a family's own
/// field overrides them. A family whose stiffness and damping are both 0 has
/// no springs. Physics: SpringNetwork.h (energy, exact Hessian, damping
/// along each spring).

#include <array>

#include "components/spring/SpringNetwork.h"
#include "components/topology/RegularGridTopology.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/ForceField.h"
#include "framework/mechanics/MechanicalState.h"

namespace flexgraph {

namespace {

/// Node offsets (dx, dy, dz) in {0, 1}: a spring from (i, j, k) + from to (i, j, k) + to.
struct GridPair {
    std::array<Index, 3> from, to;
};

// SOFA's families: lines along x, y, z; both diagonals of the xy, xz and yz
// faces; the four diagonals of a cell.
const std::array<GridPair, 3> lines = {{{{0, 0, 0}, {1, 0, 0}}, {{0, 0, 0}, {0, 1, 0}}, {{0, 0, 0}, {0, 0, 1}}}};
const std::array<GridPair, 6> faceDiagonals = {{{{0, 0, 0}, {1, 1, 0}},
                                                {{1, 0, 0}, {0, 1, 0}},
                                                {{0, 0, 0}, {1, 0, 1}},
                                                {{1, 0, 0}, {0, 0, 1}},
                                                {{0, 0, 0}, {0, 1, 1}},
                                                {{0, 1, 0}, {0, 0, 1}}}};
const std::array<GridPair, 4> cellDiagonals = {
    {{{0, 0, 0}, {1, 1, 1}}, {{1, 0, 0}, {0, 1, 1}}, {{0, 1, 0}, {1, 0, 1}}, {{0, 0, 1}, {1, 1, 0}}}};

class RegularGridSpringForceField final : public SpringNetworkForceField {
public:
    Data<double> d_stiffness{this, "stiffness", 100.0,
                             "stiffness of every family (N; per spring: / rest length), SOFA's default 100",
                             rules::nonNegative<double>()};
    Data<double> d_damping{this, "damping", 5.0,
                           "damping of every family (N s; per spring: / rest length), SOFA's default 5",
                           rules::nonNegative<double>()};
    Data<double> d_linesStiffness{this, "linesStiffness", 0.0, "stiffness of the grid lines (N); default: stiffness",
                                  rules::nonNegative<double>()};
    Data<double> d_linesDamping{this, "linesDamping", 0.0, "damping of the grid lines (N s); default: damping",
                                rules::nonNegative<double>()};
    Data<double> d_quadsStiffness{this, "quadsStiffness", 0.0,
                                  "stiffness of the face diagonals (N); default: stiffness",
                                  rules::nonNegative<double>()};
    Data<double> d_quadsDamping{this, "quadsDamping", 0.0, "damping of the face diagonals (N s); default: damping",
                                rules::nonNegative<double>()};
    Data<double> d_cubesStiffness{this, "cubesStiffness", 0.0,
                                  "stiffness of the cell diagonals (N); default: stiffness",
                                  rules::nonNegative<double>()};
    Data<double> d_cubesDamping{this, "cubesDamping", 0.0, "damping of the cell diagonals (N s); default: damping",
                                rules::nonNegative<double>()};
    Link<MechanicalState> l_state{this, "mstate", "the state; default: the one in this node or an ancestor",
                                  "MechanicalState"};
    Link<RegularGridTopology> l_topology{this, "topology",
                                         "the grid; default: the RegularGridTopology in this node or an ancestor",
                                         "RegularGridTopology"};

    void init(InitContext& ctx) override {
        state_ = &resolveDependency(ctx, *this, l_state, "mechanical state");
        grid_ = &resolveDependency(ctx, *this, l_topology, "RegularGridTopology");
        if (!isPointKind(state_->kind()))
            throw ComponentError("springs join points (Vec1d, Vec2d, Vec3d); " + state_->path() + " is " +
                                 state_->templateName());
        if (static_cast<int>(grid_->points().size()) != state_->size())
            throw ComponentError("the grid " + grid_->path() + " has " + std::to_string(grid_->points().size()) +
                                 " nodes but " + state_->path() + " has " + std::to_string(state_->size()) +
                                 " points: the springs join the grid's nodes");
        springs_.clear();
        addFamily(lines, d_linesStiffness, d_linesDamping);
        addFamily(faceDiagonals, d_quadsStiffness, d_quadsDamping);
        addFamily(cellDiagonals, d_cubesStiffness, d_cubesDamping);
        if (springs_.empty())
            throw ComponentError("no springs: every family has zero stiffness and damping, or the grid " +
                                 grid_->path() + " has a single node");
    }

    void compileInto(SystemBuilder& builder) override {
        network_.set(&state_->layout(), &state_->layout(), springs_, dofSize(state_->kind()));
        SpringNetworkForceField::compileInto(builder);
    }

    std::vector<const MechanicalState*> states() const override { return {state_}; }

private:
    /// The family's own value if written, else the shared one.
    static double valueFor(const Data<double>& own, const Data<double>& shared) {
        return own.isSet() ? own.value() : shared.value();
    }

    /// A spring for each pair of the family in every cell where both nodes exist.
    template <std::size_t N>
    void addFamily(const std::array<GridPair, N>& pairs, const Data<double>& stiffness, const Data<double>& damping) {
        const double ks = valueFor(stiffness, d_stiffness), kd = valueFor(damping, d_damping);
        if (ks == 0 && kd == 0)
            return;
        const std::array<Index, 3>& n = grid_->nodesPerAxis();
        const std::vector<Vec3>& x = grid_->points();
        for (const GridPair& p : pairs) {
            std::array<Index, 3> span{};
            for (int a = 0; a < 3; ++a)
                span[a] = std::max(p.from[a], p.to[a]);
            if (span[0] >= n[0] || span[1] >= n[1] || span[2] >= n[2])
                continue; // the grid is flat on an axis this pair crosses
            for (Index k = 0; k + span[2] < n[2]; ++k)
                for (Index j = 0; j + span[1] < n[1]; ++j)
                    for (Index i = 0; i + span[0] < n[0]; ++i) {
                        const Index a = grid_->node(i + p.from[0], j + p.from[1], k + p.from[2]);
                        const Index b = grid_->node(i + p.to[0], j + p.to[1], k + p.to[2]);
                        const double length = (x[b] - x[a]).norm();
                        springs_.push_back({a, b, ks / length, kd / length, length, false});
                    }
        }
    }

    const MechanicalState* state_ = nullptr;
    const RegularGridTopology* grid_ = nullptr;
    std::vector<SpringNetwork::Spring> springs_;
};

const bool registered = registerComponent<RegularGridSpringForceField>(
    {.tag = "RegularGridSpringForceField",
     .description = "Springs along a RegularGridTopology's lines, face diagonals and cell diagonals (SOFA's)",
     .templateName = "Vec3d",
     .templateAliases = {"Vec1d", "Vec2d"}});

} // namespace
} // namespace flexgraph
