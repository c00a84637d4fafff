#include "components/controller/HandController.h"

#include "components/controller/HandForceLogger.h"
#include "components/controller/RotationalSpring.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/IndexCheck.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/mechanics/StateComponent.h"
#include "framework/mechanics/SystemBuilder.h"

namespace flexgraph {

namespace {

Rule<std::vector<double>> onePerAxis() {
    return {"1 or 3 values, each > 0", [](const std::vector<double>& v) {
                if (v.size() != 1 && v.size() != 3)
                    return std::string("give 1 value (all axes) or 3 (x y z), got ") + std::to_string(v.size());
                for (double x : v)
                    if (!(x > 0))
                        return std::string("every stiffness must be > 0");
                return std::string();
            }};
}

Vec3 perAxis(const std::vector<double>& v) {
    return v.size() == 1 ? Vec3::Constant(v[0]) : Vec3(v[0], v[1], v[2]);
}

/// See HandController.h.
template <class Types>
class HandControllerOf final : public HandController {
public:
    Data<std::vector<double>> d_stiffness{this,
                                          "stiffness",
                                          {},
                                          "K, the hand's stiffness along the world axes (N/m): one value or 'kx "
                                          "ky kz'; the paper uses 3e10",
                                          onePerAxis()};
    Data<std::vector<double>> d_angularStiffness{this,
                                                 "angularStiffness",
                                                 {},
                                                 "Rigid3d: stiffness of the orientation about the world axes "
                                                 "(N m/rad), one value or three; required on Rigid3d",
                                                 onePerAxis()};
    Data<unsigned> d_index{this, "index", 0, "the hand's point (frame) in its state; needed when it has several"};
    Data<std::string> d_label{this, "label", "", "the hand's name in force logs; default: the node's name"};
    Link<Trajectory> l_trajectory{this, "trajectory", "the reference x_ref(t); default: the one in context",
                                  "Trajectory"};
    Link<MechanicalState> l_state{this, "mstate", "the hand's state; default: the one in this node or an ancestor",
                                  "MechanicalState"};
    Link<HandForceLogger> l_logger{this, "logger",
                                   "where the feedback force is logged; default: a HandForceLogger in this node "
                                   "or an ancestor, if any",
                                   "HandForceLogger"};

    void init(InitContext& ctx) override {
        state_ = &resolveState<Types>(ctx, *this, l_state);
        trajectory_ = &resolveDependency(ctx, *this, l_trajectory, "trajectory");
        if (trajectory_->kind() != Types::kind)
            throw ComponentError("the trajectory " + trajectory_->path() + " is " + kindName(trajectory_->kind()) +
                                 " but this controller is " + Types::name);
        checkIndex();
        if (!d_stiffness.isSet())
            throw ComponentError("set stiffness (N/m), e.g. stiffness=\"3e10\" as in the paper");
        stiffness_ = perAxis(d_stiffness.value());
        if constexpr (Types::kind == StateKind::Rigid3) {
            if (!d_angularStiffness.isSet())
                throw ComponentError("set angularStiffness (N m/rad) for a Rigid3d hand");
            angular_ = perAxis(d_angularStiffness.value());
        } else if (d_angularStiffness.isSet()) {
            throw ComponentError("angularStiffness applies to Rigid3d hands; this hand is Vec3d");
        }
        label_ = d_label.value().empty() ? node()->name() : d_label.value();
        positions_.assign(static_cast<std::size_t>(state_->coordCount()), 0.0);
        setTime(0.0);
        attachToLogger(ctx);
    }

    void compileInto(SystemBuilder& b) override {
        ForceField::compileInto(b);
        b.addTimeDependent(*this);
    }

    void setTime(double t) override { reference_ = trajectory_->evaluate(t).pose; }

    double energy(const Configuration& q) const override {
        const auto [dx, psi] = offset(q.get<Types>(state_->layout(), index_), reference_);
        double e = 0.5 * dx.dot(stiffness_.cwiseProduct(dx));
        if constexpr (Types::kind == StateKind::Rigid3)
            e += rotational_spring::energy(psi, angular_);
        return e;
    }

    void addForce(const Configuration& q, DofVector& f) const override {
        const Vec6 g = gradient(q.get<Types>(state_->layout(), index_), reference_);
        const int d = dofIndex<Types>(state_->layout(), index_);
        f.segment<3>(d) -= g.head<3>();
        if constexpr (Types::kind == StateKind::Rigid3)
            f.segment<3>(d + 3) -= g.tail<3>();
    }

    void addStiffness(const Configuration& q, MatrixAccumulator& K, double scale) const override {
        const int d = dofIndex<Types>(state_->layout(), index_);
        K.addBlock(d, d, Mat3((scale * stiffness_).asDiagonal()));
        if constexpr (Types::kind == StateKind::Rigid3) {
            const Vec3 psi = offset(q.get<Types>(state_->layout(), index_), reference_).second;
            K.addBlock(d + 3, d + 3, scale * rotational_spring::hessian(psi, angular_));
        }
    }

    std::vector<const MechanicalState*> states() const override { return {state_}; }

    StateKind kind() const override { return Types::kind; }
    const std::string& label() const override { return label_; }

    Trajectory& trajectory() const override { return *trajectory_; }
    Vec3 linearStiffness() const override { return stiffness_; }
    int translationDof() const override { return dofIndex<Types>(state_->layout(), index_); }

    Vec6 feedback(double t) const override {
        state_->writePositions(positions_.data());
        const auto x = Types::read(positions_.data() + Types::coordSize * index_);
        return gradient(x, trajectory_->evaluate(t).pose);
    }

private:
    void checkIndex() {
        requireIndexIn(d_index.value(), *state_);
        if (state_->size() > 1 && !d_index.isSet())
            throw ComponentError(state_->path() + " has " + std::to_string(state_->size()) +
                                 " points; set index to the hand's point");
        index_ = static_cast<Index>(d_index.value());
    }

    void attachToLogger(InitContext& ctx) {
        HandForceLogger* logger = l_logger.get();
        if (logger == nullptr)
            logger = findInContext<HandForceLogger>(*node(), "force logger");
        if (logger == nullptr)
            return;
        ctx.require(*logger);
        logger->attach(*this);
    }

    /// x - x_ref and, on frames, psi = log(R R_ref^T).
    static std::pair<Vec3, Vec3> offset(const typename Types::Coord& x, const Rigid3& ref) {
        if constexpr (Types::kind == StateKind::Rigid3)
            return {x.center - ref.center, rotation::logMap(x.orientation * ref.orientation.conjugate())};
        else
            return {x - ref.center, Vec3::Zero()};
    }

    /// dE/dx: the feedback K (x - x_ref), and on frames the moment dE/dw.
    Vec6 gradient(const typename Types::Coord& x, const Rigid3& ref) const {
        const auto [dx, psi] = offset(x, ref);
        Vec6 g = Vec6::Zero();
        g.head<3>() = stiffness_.cwiseProduct(dx);
        if constexpr (Types::kind == StateKind::Rigid3)
            g.tail<3>() = rotational_spring::gradient(psi, angular_);
        return g;
    }

    const MechanicalState* state_ = nullptr;
    Trajectory* trajectory_ = nullptr;
    Index index_ = 0;
    Vec3 stiffness_ = Vec3::Zero(), angular_ = Vec3::Zero();
    std::string label_;
    Rigid3 reference_;
    mutable std::vector<double> positions_; ///< the state's published positions, for feedback()
};

const bool registered = registerForStateTypes<HandControllerOf>(
    {.tag = "HandController",
     .description = "Force-controlled hand (Eq. (2) of the paper): a stiff spring f = K (x - x_ref(t)) pulling "
                    "the hand's state to a Trajectory"});

} // namespace
} // namespace flexgraph
