/// BeamTubeModel: a beam (Rigid3d frames joined by the topology's edges,
/// e.g. the paper's O-ring) drawn as a tube of its real cross-section
/// `radius` (m) swept along the centre line through the frames' origins. The
/// cross-section turns with the frames: its reference axis at each node is
/// the frame's local y axis (else z when y runs along the line), so a stripe
/// (`stripeColor`) drawn along that axis shows the twist. Chains of edges are
/// followed in order; a chain that returns to its start is a closed tube.
/// With colorField (ScalarColoring.h) the tube shows a scalar per frame or
/// per edge (averaged to the frames by rest length), e.g. the beam's
/// elementEnergyDensity (J/m) when its BeamFEMForceField uses every line.

#include <algorithm>
#include <map>

#include "components/visual/ScalarColoring.h"
#include "components/visual/VisualColor.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/IndexCheck.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/render/Primitives.h"
#include "framework/render/VisualModel.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

namespace {

/// One chain of nodes along the edges; closed when it is a loop.
struct Chain {
    std::vector<Index> nodes;
    bool closed = false;
};

/// Splits edges into chains; throws when a node has more than two edges (a branching beam).
std::vector<Chain> chainsOf(const std::vector<Edge>& edges) {
    std::map<Index, std::vector<Index>> next;
    for (const Edge& e : edges) {
        next[e[0]].push_back(e[1]);
        next[e[1]].push_back(e[0]);
    }
    for (const auto& [node, around] : next)
        if (around.size() > 2)
            throw ComponentError("node " + std::to_string(node) + " has " + std::to_string(around.size()) +
                                 " edges: a tube follows chains of edges, without branches");
    std::map<Index, bool> seen;
    std::vector<Chain> chains;
    auto walk = [&](Index start) {
        Chain c;
        Index current = start;
        while (true) {
            c.nodes.push_back(current);
            seen[current] = true;
            const std::vector<Index>& around = next[current];
            const auto unseen = std::find_if(around.begin(), around.end(), [&](Index n) { return !seen[n]; });
            if (unseen == around.end()) {
                c.closed = c.nodes.size() > 2 && std::find(around.begin(), around.end(), start) != around.end();
                break;
            }
            current = *unseen;
        }
        chains.push_back(std::move(c));
    };
    for (const auto& [node, around] : next) // open chains first, from their ends
        if (around.size() == 1 && !seen[node])
            walk(node);
    for (const auto& [node, around] : next)
        if (!seen[node])
            walk(node);
    return chains;
}

class BeamTubeModel final : public VisualModel {
public:
    Data<double> d_radius{this, "radius", 0.0, "cross-section radius (m), e.g. radius=\"@beam.radius\"",
                          rules::positive<double>()};
    Data<std::string> d_color{this, "color", "0.12 0.12 0.14", "tube colour (name or 'r g b [a]')", colorRule()};
    Data<std::string> d_stripeColor{this, "stripeColor", "0.95 0.55 0.1",
                                    "colour of the stripe along each frame's section axis (shows twist)", colorRule()};
    Data<bool> d_stripe{this, "stripe", true, "draw the twist stripe"};
    Data<int> d_segments{this, "segments", 20, "vertices around the cross-section", rules::inRange(3, 256)};
    Link<MechanicalState> l_state{this, "mstate", "the beam's Rigid3d frames; default: the state in context",
                                  "MechanicalState"};
    Link<Topology> l_topology{this, "topology", "topology whose edges join the frames; default: the one in context",
                              "Topology"};
    ScalarColoring coloring_{this, "edge", "edges"};

    void init(InitContext& ctx) override {
        if (!d_radius.isSet())
            throw ComponentError("set radius (m), the beam's cross-section radius, e.g. radius=\"@beam.radius\"");
        state_ = &resolveDependency(ctx, *this, l_state, "mechanical state");
        if (state_->kind() != StateKind::Rigid3)
            throw ComponentError("the state '" + state_->path() + "' holds points; a beam tube needs Rigid3d frames");
        const Topology& topology = resolveDependency(ctx, *this, l_topology, "topology");
        if (topology.edges().empty())
            throw ComponentError("the topology '" + topology.path() + "' has no edges");
        for (const Edge& e : topology.edges())
            requireIndicesIn(e, *state_, "edge node", "frames");
        chains_ = chainsOf(topology.edges());
        q_.resize(static_cast<std::size_t>(state_->coordCount()));
        initColoring(topology);
    }

    void draw(RenderScene& scene) const override {
        state_->writePositions(q_.data());
        TubeStyle style;
        style.radius = d_radius.value();
        style.segments = d_segments.value();
        style.color = colorOf(d_color);
        style.stripe = colorOf(d_stripeColor);
        style.stripeWidth = d_stripe.value() ? 0.35 : 0.0;
        const auto [values, range] = coloring_.prepare(scene);
        SurfaceMesh& mesh = scene.addMesh();
        for (const Chain& c : chains_) {
            std::vector<Vec3> centres, axes;
            for (Index i : c.nodes) {
                const double* f = &q_[7 * static_cast<std::size_t>(i)];
                const Quat r(f[6], f[3], f[4], f[5]); // stored x y z, w last
                centres.emplace_back(f[0], f[1], f[2]);
                axes.push_back(r.normalized() * Vec3::UnitY());
            }
            for (std::size_t k = 0; k < centres.size(); ++k) {
                // The local y axis along the line cannot orient the section: use z there.
                const std::size_t n = centres.size();
                const Vec3 t = centres[(k + 1) % n] - centres[(k + n - 1) % n];
                if (t.norm() > 0 && std::abs(axes[k].dot(t.normalized())) > 0.95) {
                    const double* f = &q_[7 * static_cast<std::size_t>(c.nodes[k])];
                    axes[k] = Quat(f[6], f[3], f[4], f[5]).normalized() * Vec3::UnitZ();
                }
            }
            style.closed = c.closed;
            style.nodeColors.clear();
            for (Index i : c.nodes)
                if (!values.empty())
                    style.nodeColors.push_back(coloring_.color(values[i], range));
            appendTube(mesh, centres, axes, style);
        }
    }

private:
    /// Per-edge fields are averaged to the frames by rest length.
    void initColoring(const Topology& topology) {
        std::vector<Index> ends;
        std::vector<double> lengths;
        if (coloring_.active()) {
            const std::vector<Vec3> rest = state_->restCenters();
            for (const Edge& e : topology.edges()) {
                ends.insert(ends.end(), e.begin(), e.end());
                lengths.push_back((rest[e[1]] - rest[e[0]]).norm());
            }
        }
        coloring_.init(state_->size(), ends, 2, lengths);
    }

    const MechanicalState* state_ = nullptr;
    std::vector<Chain> chains_;
    mutable std::vector<double> q_; ///< the frames' coordinates, x y z qx qy qz qw each
};

const bool registered = registerComponent<BeamTubeModel>(
    {.tag = "BeamTubeModel",
     .description = "Draws a beam's Rigid3d frames as a tube of its cross-section radius, twisting with the frames"});

} // namespace
} // namespace flexgraph
