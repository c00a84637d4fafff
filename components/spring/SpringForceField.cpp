/// SpringForceField (alias StiffSpringForceField): linear springs between
/// points of one state, or of two states (object1, object2), given as SOFA's
/// "i j ks kd L" list or as index lists with shared stiffness and damping.
/// Physics: SpringNetwork.h. The states hold points of one kind: Vec3d, or
/// SOFA's 1-D and 2-D points (the template names the kind; the states decide).

#include "components/spring/SpringNetwork.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/ForceField.h"
#include "framework/mechanics/IndexCheck.h"
#include "framework/mechanics/MechanicalState.h"

namespace flexgraph {

namespace {

class SpringForceField final : public SpringNetworkForceField {
public:
    Data<std::vector<LinearSpring>> d_springs{this,
                                              "spring",
                                              {},
                                              "springs as 'i j ks kd L' (indices in object1 and object2, "
                                              "stiffness N/m, damping N s/m, rest length m)"};
    Data<std::vector<Index>> d_indices1{this, "springsIndices1", {}, "first end of each spring, in object1"};
    Data<std::vector<Index>> d_indices2{this, "springsIndices2", {}, "second end of each spring, in object2"};
    Data<std::vector<double>> d_lengths{this,
                                        "lengths",
                                        {},
                                        "rest length of each spring (m); one value is shared; default: the "
                                        "distance at rest",
                                        rules::allNonNegative<double>()};
    Data<double> d_stiffness{this, "stiffness", 100.0, "stiffness of springs given by indices (N/m)",
                             rules::nonNegative<double>()};
    Data<double> d_damping{this, "damping", 5.0, "damping of springs given by indices (N s/m)",
                           rules::nonNegative<double>()};
    Data<bool> d_elongationOnly{this, "elongationOnly", false, "springs resist stretching only"};
    Link<MechanicalState> l_object1{this, "object1", "state of the first ends; default: this node's",
                                    "MechanicalState"};
    Link<MechanicalState> l_object2{this, "object2", "state of the second ends; default: object1", "MechanicalState"};

    SpringForceField() {
        addAlias(d_indices1, "indices1");
        addAlias(d_indices2, "indices2");
        addAlias(d_lengths, "length");
    }

    void init(InitContext& ctx) override {
        first_ = &resolveDependency(ctx, *this, l_object1, "mechanical state");
        second_ = l_object2.get() != nullptr ? l_object2.get() : first_;
        ctx.require(*second_);
        for (const MechanicalState* s : {first_, second_})
            if (!isPointKind(s->kind()))
                throw ComponentError("springs join points (Vec1d, Vec2d, Vec3d); " + s->path() + " is " +
                                     s->templateName());
        if (first_->kind() != second_->kind())
            throw ComponentError("springs join points of one kind; " + first_->path() + " is " +
                                 first_->templateName() + " but " + second_->path() + " is " + second_->templateName());
        const bool fromList = d_springs.isSet();
        if (fromList && (d_indices1.isSet() || d_indices2.isSet()))
            throw ComponentError("give springs either as 'spring' or as indices1/indices2, not both");
        springs_ = fromList ? d_springs.value() : fromIndices();
        for (const LinearSpring& s : springs_) {
            checkIndex(*first_, s.a);
            checkIndex(*second_, s.b);
            if (first_ == second_ && s.a == s.b)
                throw ComponentError("spring " + std::to_string(s.a) + "-" + std::to_string(s.b) +
                                     " joins a point to itself");
        }
    }

    void compileInto(SystemBuilder& builder) override {
        std::vector<SpringNetwork::Spring> springs;
        for (const LinearSpring& s : springs_)
            springs.push_back({s.a, s.b, s.stiffness, s.damping, s.restLength, d_elongationOnly.value()});
        network_.set(&first_->layout(), &second_->layout(), std::move(springs), dofSize(first_->kind()));
        SpringNetworkForceField::compileInto(builder);
    }

    std::vector<const MechanicalState*> states() const override {
        if (first_ == second_)
            return {first_};
        return {first_, second_};
    }

private:
    std::vector<LinearSpring> fromIndices() const {
        const auto& i1 = d_indices1.value();
        const auto& i2 = d_indices2.value();
        if (i1.size() != i2.size())
            throw ComponentError("indices1 has " + std::to_string(i1.size()) + " values but indices2 has " +
                                 std::to_string(i2.size()));
        const auto& lengths = d_lengths.value();
        if (lengths.size() > 1 && lengths.size() != i1.size())
            throw ComponentError(std::to_string(lengths.size()) + " lengths for " + std::to_string(i1.size()) +
                                 " springs");
        const std::vector<Vec3> restA = first_->restCenters(), restB = second_->restCenters();
        std::vector<LinearSpring> out;
        for (std::size_t k = 0; k < i1.size(); ++k) {
            checkIndex(*first_, i1[k]);
            checkIndex(*second_, i2[k]);
            const double length = lengths.empty()       ? (restB[i2[k]] - restA[i1[k]]).norm()
                                  : lengths.size() == 1 ? lengths[0]
                                                        : lengths[k];
            out.push_back({i1[k], i2[k], d_stiffness.value(), d_damping.value(), length});
        }
        return out;
    }

    static void checkIndex(const MechanicalState& s, Index i) { requireIndexIn(i, s, "spring index"); }

    MechanicalState* first_ = nullptr;
    MechanicalState* second_ = nullptr;
    std::vector<LinearSpring> springs_;
};

const bool registered = registerComponent<SpringForceField>(
    {.tag = "SpringForceField",
     .description = "Linear springs between points of one or two states (implicit damping)",
     .templateName = "Vec3d",
     .aliases = {"StiffSpringForceField"},
     .templateAliases = {"Vec1d", "Vec2d"}});

} // namespace
} // namespace flexgraph
