/// GraspPointsModel: the points of an object that a hand holds, drawn as
/// spheres at the state's current positions, in `activeColor` while the
/// grasp holds and `releasedColor` otherwise. Link it to a GraspConstraint's
/// fields: indices="@leftGrasp.indices" active="@leftGrasp.active".

#include "components/visual/VisualColor.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/IndexCheck.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/render/VisualModel.h"

namespace flexgraph {

namespace {

class GraspPointsModel final : public VisualModel {
public:
    Data<std::vector<Index>> d_indices{this, "indices", {}, "the held points, e.g. \"@leftGrasp.indices\""};
    Data<bool> d_active{this, "active", true, "whether the grasp holds, e.g. \"@leftGrasp.active\""};
    Data<double> d_radius{this, "radius", 2.5e-3, "sphere radius (m)", rules::positive<double>()};
    Data<std::string> d_activeColor{this, "activeColor", "0.85 0.1 0.08", "colour while held", colorRule()};
    Data<std::string> d_releasedColor{this, "releasedColor", "0.6 0.6 0.6", "colour once released", colorRule()};
    Link<MechanicalState> l_state{this, "mstate", "the object's state; default: the one in context", "MechanicalState"};

    void init(InitContext& ctx) override {
        state_ = &resolveDependency(ctx, *this, l_state, "mechanical state");
        if (d_indices.value().empty())
            throw ComponentError("no indices: link them to the grasp, indices=\"@grasp.indices\"");
        requireIndicesIn(d_indices.value(), *state_);
    }

    void draw(RenderScene& scene) const override {
        const std::vector<Vec3> points = state_->centers();
        const RenderColor color = colorOf(d_active.value() ? d_activeColor : d_releasedColor);
        for (Index i : d_indices.value())
            scene.addPoint(points[i], d_radius.value(), color);
    }

private:
    const MechanicalState* state_ = nullptr;
};

const bool registered = registerComponent<GraspPointsModel>(
    {.tag = "GraspPointsModel", .description = "Draws the points a grasp holds, coloured by whether it holds"});

} // namespace
} // namespace flexgraph
