/// UncoupledConstraintCorrection<Vec3d | Rigid3d>: SOFA's diagonal
/// compliance. Each point (frame) moves by its own compliance times the
/// constraint force on it, as if the points were not connected:
///     dq_i = s C_i f_i
/// with C_i the point's compliance c_i (m/N per unit s) or, on a rigid
/// frame, diag(c_t) and the symmetric 3x3 rotation compliance. With the
/// integration factors (SOFA's default) s = h^2 and the velocity change is
/// dq / h, so that C = M^-1 is a backward-Euler step of free points; without
/// them s = correctionPositionFactor and dv = (correctionVelocityFactor /
/// correctionPositionFactor) dq / h. SOFA's own factors would there correct
/// the velocity by C f, unscaled by the step: velocities that disagree with
/// the corrected positions by a factor h, so that a body resting on the
/// floor keeps a falling velocity. flexgraph keeps them consistent.
/// A rigid frame without a given compliance takes the inverse of its
/// 6x6 mass block, SOFA's 1/m and I^-1. The corrected positions do not
/// depend on the scale of C on one body; only W and lambda do.

#include "framework/core/ObjectFactory.h"
#include "framework/core/Text.h"
#include "framework/lagrangian/ConstraintCorrection.h"
#include "framework/mechanics/StateComponent.h"
#include "framework/solvers/OdeSolver.h"

namespace flexgraph {

namespace {

/// The 6x6 diagonal blocks of a mass matrix on one state's frames.
class FrameMassBlocks final : public MatrixAccumulator {
public:
    FrameMassBlocks(int firstDof, int frames)
        : first_(firstDof)
        , blocks_(static_cast<std::size_t>(frames), Eigen::Matrix<double, 6, 6>::Zero()) {}
    void add(int row, int col, double value) override {
        const int r = row - first_, c = col - first_;
        // The lower triangle, mirrored: masses may add one or both halves.
        if (r < c || c < 0 || r / 6 != c / 6 || r / 6 >= static_cast<int>(blocks_.size()))
            return;
        auto& b = blocks_[static_cast<std::size_t>(r / 6)];
        b(r % 6, c % 6) += value;
        if (r != c)
            b(c % 6, r % 6) += value;
    }
    const std::vector<Eigen::Matrix<double, 6, 6>>& blocks() const { return blocks_; }

private:
    int first_;
    std::vector<Eigen::Matrix<double, 6, 6>> blocks_;
};

template <class Types>
class UncoupledConstraintCorrection final : public ConstraintCorrection {
public:
    static constexpr bool rigid = Types::kind == StateKind::Rigid3;

    Data<std::vector<double>> d_compliance{
        this,
        "compliance",
        {},
        rigid ? "compliance of every frame (7 values: translation, then the rotation's symmetric 3x3 upper "
                "triangle); default: the inverse of the frame's mass (1/m, I^-1)"
              : "compliance of each point (one value per point, or one for all; m/N per unit scale); "
                "default: defaultCompliance"};
    Data<double> d_defaultCompliance{this, "defaultCompliance", 1e-5,
                                     "compliance of every point (of a rigid frame's translation) when "
                                     "'compliance' is empty",
                                     rules::positive<double>()};
    Data<bool> d_integrationFactors{this, "useOdeSolverIntegrationFactors", true,
                                    "scale the compliance by the step, h^2 (else by correctionPositionFactor); the "
                                    "velocities change by dq / h either way (times the factors' ratio)"};
    Data<double> d_positionFactor{this, "correctionPositionFactor", 1.0, "without integration factors: dq = this * C f",
                                  rules::positive<double>()};
    Data<double> d_velocityFactor{this, "correctionVelocityFactor", 1.0,
                                  "without integration factors: dv = this / correctionPositionFactor * dq / h",
                                  rules::nonNegative<double>()};
    Data<bool> d_verbose{this, "verbose", false, "SOFA dumps the constraint matrix; flexgraph does not"};
    Link<MechanicalState> l_state{this, "mstate", "the state; default: the one in this node or an ancestor",
                                  "MechanicalState"};

    UncoupledConstraintCorrection() { addAlias(d_integrationFactors, "useIntegrationSchemeIntegrationFactors"); }

    void init(InitContext& ctx) override {
        state_ = &resolveState<Types>(ctx, *this, l_state);
        const std::vector<double>& c = d_compliance.value();
        if (rigid && !c.empty() && c.size() != 7)
            throw ComponentError("compliance of a rigid frame takes 7 values (translation, then the rotation's "
                                 "upper triangle), not " +
                                 std::to_string(c.size()));
        if (!rigid && c.size() > 1 && c.size() != static_cast<std::size_t>(state_->size()))
            throw ComponentError("compliance has " + std::to_string(c.size()) + " values for " +
                                 std::to_string(state_->size()) + " points of " + state_->path() +
                                 "; give one per point, or one for all");
        for (double v : c)
            if (!(v > 0) && !rigid)
                throw ComponentError("a compliance must be > 0, not " + text::formatDouble(v));
    }

    void prepare(MechanicalSystem& system, const Configuration& qFree, double h) override {
        if (system.mappedSpace().isMapped(*state_))
            throw SceneError(location(), path(),
                             state_->path() + " is a mapping's output; put the correction on the state the "
                                              "ODE solver animates");
        scale_ = d_integrationFactors.value() ? h * h : d_positionFactor.value();
        if constexpr (rigid)
            frameCompliance(system, qFree);
    }

    const MechanicalState* coveredState() const override { return state_; }

    void addCompliance(const DofVector& f, DofVector& dq) override {
        const int first = state_->layout().dofOffset;
        const std::vector<double>& c = d_compliance.value();
        for (int i = 0; i < state_->size(); ++i) {
            if constexpr (rigid) {
                const auto fi = f.template segment<6>(first + 6 * i);
                dq.template segment<6>(first + 6 * i) += scale_ * (frames_[static_cast<std::size_t>(i)] * fi);
            } else {
                const double ci = c.empty() ? d_defaultCompliance.value() : c[c.size() == 1 ? 0 : i];
                const int n = Types::dofSize;
                dq.segment(first + n * i, n) += scale_ * ci * f.segment(first + n * i, n);
            }
        }
    }

    double velocityFactor(double h) const override {
        return d_integrationFactors.value() ? 1.0 / h : d_velocityFactor.value() / d_positionFactor.value() / h;
    }

private:
    /// Each frame's 6x6 compliance: the given one, or its mass block's inverse.
    void frameCompliance(MechanicalSystem& system, const Configuration& q) {
        const std::vector<double>& c = d_compliance.value();
        frames_.assign(static_cast<std::size_t>(state_->size()), Eigen::Matrix<double, 6, 6>::Zero());
        if (!c.empty()) {
            Eigen::Matrix3d rotation;
            rotation << c[1], c[2], c[3], c[2], c[4], c[5], c[3], c[5], c[6];
            for (auto& f : frames_) {
                f.topLeftCorner<3, 3>() = c[0] * Eigen::Matrix3d::Identity();
                f.bottomRightCorner<3, 3>() = rotation;
            }
            return;
        }
        FrameMassBlocks mass(state_->layout().dofOffset, state_->size());
        system.addMassMatrix(q, mass, 1.0);
        for (std::size_t i = 0; i < frames_.size(); ++i) {
            const Eigen::Matrix<double, 6, 6>& m = mass.blocks()[i];
            if (!(m.diagonal().minCoeff() > 0))
                throw SceneError(location(), path(),
                                 "frame " + std::to_string(i) + " of " + state_->path() +
                                     " has no mass to derive its compliance from; set 'compliance'");
            frames_[i] = m.inverse();
            if (d_defaultCompliance.isSet())
                frames_[i].topLeftCorner<3, 3>() = d_defaultCompliance.value() * Eigen::Matrix3d::Identity();
        }
    }

    const MechanicalState* state_ = nullptr;
    double scale_ = 1;
    std::vector<Eigen::Matrix<double, 6, 6>> frames_;
};

const bool registered = registerForStateTypes<UncoupledConstraintCorrection>(
    {.tag = "UncoupledConstraintCorrection",
     .description = "Lagrangian constraint correction with a diagonal compliance (SOFA's uncoupled one)"});

} // namespace
} // namespace flexgraph
