/// BoxConstraint<Vec3d | Rigid3d>: fixes the points whose rest positions lie
/// in one or more axis-aligned boxes. SOFA has no such component: its scenes
/// use <BoxConstraint box="..."/>, an XML macro (examples/Objects/BoxConstraint.xml)
/// that SOFA expands into a BoxROI and a FixedConstraint on its indices, in a
/// child node of the same name. This is that pair as one component, with the
/// macro's field: the points BoxROI would select at rest, fixed as
/// FixedProjectiveConstraint fixes them (all their DOFs). The macro's file is
/// not in the copy of SOFA's examples these scenes are measured against.

#include <array>

#include "components/constraint/FixPoints.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/mechanics/ProjectiveConstraint.h"
#include "framework/mechanics/StateComponent.h"

namespace flexgraph {

namespace {

using Box = std::array<double, 6>;

template <class Types>
class BoxConstraint final : public ProjectiveConstraint {
public:
    Data<std::vector<Box>> d_box{this, "box", {}, "boxes 'xmin ymin zmin xmax ymax zmax' (m): their points are fixed"};
    Data<bool> d_fixAll{this, "fixAll", false, "fix every point (the macro's FixedConstraint field)"};
    Data<std::string> d_boxRoi{this, "box_roi", "",
                               "the macro's name for its BoxROI; no effect here (noted): this component selects the "
                               "points itself"};
    Data<std::vector<Index>> d_indices{this, "indices", {}, "the points fixed", {}, BaseData::Kind::Output};
    Link<MechanicalState> l_state{this, "mstate", "the state; default: the one in this node or an ancestor",
                                  "MechanicalState"};

    void init(InitContext& ctx) override {
        state_ = &resolveState<Types>(ctx, *this, l_state);
        if (d_box.value().empty())
            throw ComponentError("no box given: set box=\"xmin ymin zmin xmax ymax zmax\"");
        std::vector<Box> boxes = d_box.value();
        for (Box& b : boxes) // as BoxROI: a box's corners in either order
            for (int k = 0; k < 3; ++k)
                if (b[k] > b[k + 3])
                    std::swap(b[k], b[k + 3]);
        const std::vector<Vec3> rest = state_->restCenters();
        std::vector<Index> inside;
        for (std::size_t i = 0; i < rest.size(); ++i)
            for (const Box& b : boxes) {
                const Vec3& p = rest[i];
                if (p.x() >= b[0] && p.y() >= b[1] && p.z() >= b[2] && p.x() <= b[3] && p.y() <= b[4] &&
                    p.z() <= b[5]) {
                    inside.push_back(static_cast<Index>(i));
                    break;
                }
            }
        if (d_boxRoi.isSet())
            ctx.diagnostics().notice(location(), path(),
                                     "box_roi has no effect: it names the macro's BoxROI, which this component "
                                     "replaces");
        if (inside.empty() && !d_fixAll.value())
            ctx.diagnostics().notice(location(), path(),
                                     "no point of " + state_->path() + " lies in the box: nothing is fixed");
        d_indices.setValue(std::move(inside));
    }

    void declareDofs(DofMap& map) override { fixWholePoints<Types>(map, *state_, d_indices.value(), d_fixAll.value()); }

    std::vector<const MechanicalState*> states() const override { return {state_}; }

private:
    const MechanicalState* state_ = nullptr;
};

const bool registered = registerForStateTypes<BoxConstraint>(
    {.tag = "BoxConstraint",
     .description = "Fixes the points whose rest positions lie in axis-aligned boxes (SOFA's BoxConstraint macro: "
                    "a BoxROI and a FixedConstraint)"});

} // namespace
} // namespace flexgraph
