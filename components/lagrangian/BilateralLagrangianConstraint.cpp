/// BilateralLagrangianConstraint<Vec3d | Rigid3d>: SOFA's attachment by
/// Lagrange multipliers. Point first_point[k] of object1 and point
/// second_point[k] of object2 are held together, solved with the other
/// constraints after the free motion (FreeMotionAnimationLoop):
///     x2 - x1 - rest_vector[k] = 0                     (3 rows, m)
/// and on rigid frames also the rotation
///     log(R2 R1^T) - theta0 = 0                        (3 rows, rad)
/// with theta0 the frames' initial relative rotation under
/// keepOrientationDifference, else 0. The rows are the world axes, with +1
/// on object2 and -1 on object1.

#include "components/lagrangian/SameRowsWarmStart.h"
#include "framework/core/ObjectFactory.h"
#include "framework/lagrangian/LagrangianConstraint.h"
#include "framework/math/Rotation.h"
#include "framework/mechanics/IndexCheck.h"
#include "framework/mechanics/StateComponent.h"
#include "framework/mechanics/SystemBuilder.h"

namespace flexgraph {

namespace {

template <class Types>
class BilateralLagrangianConstraint final : public Component, public LagrangianConstraint {
public:
    static constexpr bool rigid = Types::kind == StateKind::Rigid3;

    Link<MechanicalState> l_object1{this, "object1", "the first state; default: the one in this node or an ancestor",
                                    "MechanicalState"};
    Link<MechanicalState> l_object2{this, "object2", "the second state; default: the one in this node or an ancestor",
                                    "MechanicalState"};
    Data<std::vector<Index>> d_first{this, "first_point", {}, "the constrained points of object1"};
    Data<std::vector<Index>> d_second{this, "second_point", {}, "the points of object2 they are held to, pair by pair"};
    Data<std::vector<Vec3>> d_rest{
        this, "rest_vector", {}, "x2 - x1 to keep for each pair (m); default: 0 (the points coincide)"};
    Data<bool> d_activate{this, "activate", true, "whether the constraint acts"};
    Data<bool> d_keepOrientation{this, "keepOrientationDifference", false,
                                 "rigid frames keep their initial relative rotation (else they align)"};

    void init(InitContext& ctx) override {
        object1_ = &resolveState<Types>(ctx, *this, l_object1);
        object2_ = &resolveState<Types>(ctx, *this, l_object2);
        const auto& first = d_first.value();
        const auto& second = d_second.value();
        if (first.size() != second.size())
            throw ComponentError("first_point has " + std::to_string(first.size()) + " points and second_point " +
                                 std::to_string(second.size()) + "; they are pairs");
        if (!d_rest.value().empty() && d_rest.value().size() != first.size())
            throw ComponentError("rest_vector has " + std::to_string(d_rest.value().size()) + " vectors for " +
                                 std::to_string(first.size()) + " pairs");
        if (rigid && !d_rest.value().empty())
            throw ComponentError("rest_vector is supported on Vec3d points only");
        requireIndicesIn(first, *object1_);
        requireIndicesIn(second, *object2_);
        restRotations_.clear();
        if constexpr (rigid) {
            readFrames();
            for (std::size_t k = 0; k < first.size(); ++k)
                restRotations_.push_back(d_keepOrientation.value() ? relativeRotation(k) : Vec3::Zero());
        }
    }

    void compileInto(SystemBuilder& builder) override { builder.addLagrangianConstraint(*this); }

    void buildConstraints(ConstraintProblem& problem) override {
        warm_.begin(problem);
        if (!d_activate.value())
            return;
        readFrames();
        const auto& first = d_first.value();
        const auto& second = d_second.value();
        constexpr int n = Types::dofSize;
        for (std::size_t k = 0; k < first.size(); ++k) {
            const int row = problem.addBlock(ConstraintLaw::Bilateral, n, 0, *this);
            const Vec3 rest = d_rest.value().empty() ? Vec3::Zero() : d_rest.value()[k];
            const Vec3 gap = center(x2_, second[k]) - center(x1_, first[k]) - rest;
            for (int c = 0; c < n; ++c) {
                problem.addEntry(row + c, *object2_, n * static_cast<int>(second[k]) + c, 1.0);
                problem.addEntry(row + c, *object1_, n * static_cast<int>(first[k]) + c, -1.0);
            }
            for (int c = 0; c < 3; ++c)
                problem.setViolation(row + c, gap[c]);
            if constexpr (rigid) {
                const Vec3 turn = relativeRotation(k) - restRotations_[k];
                for (int c = 0; c < 3; ++c)
                    problem.setViolation(row + 3 + c, turn[c]);
            }
        }
        warm_.end(problem);
    }

    const Component& owner() const override { return *this; }

    void startFrom(ConstraintProblem& problem) const override { warm_.startFrom(problem); }
    void keepMultipliers(const ConstraintProblem& problem) override { warm_.keep(problem); }

private:
    static Vec3 center(const std::vector<double>& x, Index i) {
        return Vec3(x[Types::coordSize * i], x[Types::coordSize * i + 1], x[Types::coordSize * i + 2]);
    }
    void readFrames() {
        x1_.resize(static_cast<std::size_t>(object1_->coordCount()));
        x2_.resize(static_cast<std::size_t>(object2_->coordCount()));
        object1_->writePositions(x1_.data());
        object2_->writePositions(x2_.data());
    }
    /// log(R2 R1^T) of pair k, world frame (rad).
    Vec3 relativeRotation(std::size_t k) const {
        const Rigid3 a = Rigid3Types::read(x1_.data() + 7 * d_first.value()[k]);
        const Rigid3 b = Rigid3Types::read(x2_.data() + 7 * d_second.value()[k]);
        return rotation::logMap(b.orientation * a.orientation.conjugate());
    }

    const MechanicalState* object1_ = nullptr;
    const MechanicalState* object2_ = nullptr;
    std::vector<double> x1_, x2_;
    std::vector<Vec3> restRotations_;
    SameRowsWarmStart warm_;
};

const bool registered = registerForStateTypes<BilateralLagrangianConstraint>(
    {.tag = "BilateralLagrangianConstraint",
     .description = "Holds pairs of points (or frames) of two states together by Lagrange multipliers",
     .aliases = {"BilateralInteractionConstraint"}});

} // namespace
} // namespace flexgraph
