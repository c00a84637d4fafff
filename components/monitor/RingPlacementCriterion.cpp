/// RingPlacementCriterion: the paper's Section III success test for placing
/// an O-ring on a cylinder, judged on the ring's final centre line.
///
/// The ring is seated when
///   1. every centre-line node lies below the cylinder's top face by at least
///      the ring's cross-section radius: depth_i = (t - p_i) . a - r >= 0,
///      with t the centre of the top face and a the unit axis;
///   2. the ring encircles the axis: the winding number of the closed polygon
///      of the nodes (in state order) around the axis is +1 or -1;
///   3. the ring is still on the cylinder: every node lies above the bottom
///      face, (p_i - b) . a >= 0 with b the centre of the bottom face (a ring
///      that slid off the free end would otherwise meet 1 and 2).
/// Reported margins (m): min depth_i, min height above the bottom face, and
/// the smallest distance of a node
/// from the axis minus the cylinder radius (the radial clearance, negative
/// when the centre line is inside the cylinder's radius; for information).

#include <cmath>
#include <numbers>

#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/io/ResultReporter.h"
#include "framework/mechanics/MechanicalState.h"

namespace flexgraph {

namespace {

class RingPlacementCriterion final : public Component, public ResultReporter {
public:
    Link<MechanicalState> l_state{this, "mstate",
                                  "the ring's state (nodes in order around the ring); default: the one in "
                                  "this node or an ancestor",
                                  "MechanicalState"};
    Data<Vec3> d_center{this, "cylinderCenter", Vec3::Zero(), "centre of the cylinder, midway between its caps (m)"};
    Data<Vec3> d_axis{this, "cylinderAxis", Vec3(0, 0, 1), "the cylinder's axis, pointing to its top face"};
    Data<double> d_height{this, "cylinderHeight", 0.0, "the cylinder's height (m)", rules::positive<double>()};
    Data<double> d_radius{this, "cylinderRadius", 0.0, "the cylinder's radius (m)", rules::positive<double>()};
    Data<double> d_crossSection{this, "crossSectionRadius", 0.0,
                                "the ring's cross-section radius (m): how far below the top face a node must be",
                                rules::nonNegative<double>()};

    void init(InitContext& ctx) override {
        state_ = &resolveDependency(ctx, *this, l_state, "mechanical state");
        if (state_->size() < 3)
            throw ComponentError("a ring needs at least 3 nodes; " + state_->path() + " has " +
                                 std::to_string(state_->size()));
        if (d_axis.value().norm() == 0)
            throw ComponentError("cylinderAxis is zero");
        if (!d_height.isSet() || !d_radius.isSet())
            throw ComponentError("set cylinderHeight and cylinderRadius (or link them to the obstacle's fields)");
    }

    nlohmann::ordered_json result() const override {
        const Measures m = measure();
        return {{"seated", m.seated()},
                {"belowTopMargin", m.belowTop},
                {"windingNumber", m.winding},
                {"aboveBottomMargin", m.aboveBottom},
                {"radialClearance", m.radialClearance},
                {"lowestNode", m.lowestDepth}};
    }
    std::optional<bool> success() const override { return measure().seated(); }

private:
    struct Measures {
        double belowTop = 0;        ///< min over nodes of depth below the top face minus r (m)
        double lowestDepth = 0;     ///< max depth below the top face (m), for information
        double aboveBottom = 0;     ///< min over nodes of height above the bottom face (m)
        double radialClearance = 0; ///< min distance from the axis minus the cylinder radius (m)
        double winding = 0;         ///< turns of the ring around the axis
        bool seated() const { return belowTop >= 0 && aboveBottom >= 0 && std::abs(std::lround(winding)) == 1; }
    };

    Measures measure() const {
        const std::vector<Vec3> nodes = state_->centers();
        const Vec3 a = d_axis.value().normalized();
        const Vec3 top = d_center.value() + 0.5 * d_height.value() * a;
        // A basis (u, w) of the plane normal to the axis, for the angles.
        const Vec3 u = a.unitOrthogonal(), w = a.cross(u);
        Measures m;
        m.belowTop = m.aboveBottom = m.radialClearance = std::numeric_limits<double>::infinity();
        m.lowestDepth = -std::numeric_limits<double>::infinity();
        double turned = 0;
        for (std::size_t i = 0; i < nodes.size(); ++i) {
            const double depth = (top - nodes[i]).dot(a);
            m.belowTop = std::min(m.belowTop, depth - d_crossSection.value());
            m.lowestDepth = std::max(m.lowestDepth, depth);
            m.aboveBottom = std::min(m.aboveBottom, d_height.value() - depth);
            const Vec3 radial = nodes[i] - d_center.value() - (nodes[i] - d_center.value()).dot(a) * a;
            m.radialClearance = std::min(m.radialClearance, radial.norm() - d_radius.value());
            const Vec3& next = nodes[(i + 1) % nodes.size()];
            turned += angleSwept(nodes[i] - d_center.value(), next - d_center.value(), u, w);
        }
        m.winding = turned / (2 * std::numbers::pi);
        return m;
    }

    /// The signed angle from p to q seen along the axis, in (-pi, pi].
    static double angleSwept(const Vec3& p, const Vec3& q, const Vec3& u, const Vec3& w) {
        const double from = std::atan2(p.dot(w), p.dot(u));
        const double to = std::atan2(q.dot(w), q.dot(u));
        double d = to - from;
        if (d > std::numbers::pi)
            d -= 2 * std::numbers::pi;
        if (d <= -std::numbers::pi)
            d += 2 * std::numbers::pi;
        return d;
    }

    const MechanicalState* state_ = nullptr;
};

const bool registered = registerComponent<RingPlacementCriterion>(
    {.tag = "RingPlacementCriterion",
     .description = "Success test of the paper's O-ring task: every node below the cylinder's top face by the "
                    "cross-section radius, above the bottom face, and the ring around the axis (winding number 1); "
                    "reports margins in summary.json"});

} // namespace
} // namespace flexgraph
