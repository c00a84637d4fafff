/// EulerExplicitSolver (SOFA's tag and fields): explicit time integration.
/// Each step computes the acceleration from M a = f(x_n, v_n), then
///   symplectic (default):  v_n+1 = v_n + dt a,  x_n+1 = x_n + dt v_n+1
///   forward Euler:         x_n+1 = x_n + dt v_n,  v_n+1 = v_n + dt a
/// (x + dt v is the retraction: rotations of Rigid3 frames are updated by
/// exp(dt w)). f holds every force field's force, gravity, the gyroscopic
/// torque and the force fields' own viscous damping -C v; mapped states add
/// J^T f and mapped masses J^T M J, as everywhere else.
///
/// The acceleration is solved on the free DOFs, P^T M P a = P^T f (the DOF
/// map, DofMap.h): fixed DOFs do not move, and slaves (a grasp, a prescribed
/// movement) follow their constraint at t + dt, with the velocity of their
/// motion over the step, (x_n+1 - x_n) / dt. A mass that couples DOFs only
/// within each point or frame (lumped masses, rigid inertia, masses mapped
/// rigidly onto one frame) is inverted node by node (NodeBlockMass.h); any
/// other (a consistent mass) needs the linear solver of the node, as in SOFA,
/// and without one the scene is refused. The
/// solver is only stable for dt below about 2 / omega_max, which it cannot
/// check: a step that goes non-finite fails the run (Simulation).

#include <algorithm>
#include <cmath>
#include <span>

#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/core/Text.h"
#include "framework/linalg/SparseAssembler.h"
#include "framework/solvers/LinearSolver.h"
#include "framework/solvers/NodeBlockMass.h"
#include "framework/solvers/OdeSolver.h"

namespace flexgraph {

namespace {

class EulerExplicitSolver final : public OdeSolver {
public:
    Data<bool> d_symplectic{this, "symplectic", true,
                            "true: semi-implicit (symplectic) Euler, v updated first and x with the new v; "
                            "false: forward Euler, x updated with the old v"};
    Link<LinearSolver> l_linearSolver{this, "linearSolver",
                                      "linear solver for M a = f when the mass is not diagonal; default: the "
                                      "one in this node or the nearest ancestor, if any",
                                      "LinearSolver"};

    void init(InitContext& ctx) override {
        symplectic_ = d_symplectic.value();
        linearSolver_ = l_linearSolver.get();
        if (linearSolver_ == nullptr)
            linearSolver_ = findInContext<LinearSolver>(*node(), "linear solver");
        if (linearSolver_ != nullptr)
            ctx.require(*linearSolver_);
    }

    void setup(MechanicalSystem& system) override {
        system_ = &system;
        const int n = system.dofCount();
        noneFixed_.assign(static_cast<std::size_t>(n), 0);
        blocks_.setup(system);
        f_.setZero(n);
        system.gather(q_, v_);
        // The mass at the start decides whether a linear solver is needed;
        // the check is repeated each step (a rigid frame's world inertia turns).
        assembleMass(q_);
        const std::string problem = massProblem();
        if (!problem.empty())
            throw SceneError(location(), path(), problem);
    }

    StepReport solve(double t, double dt) override {
        StepReport report;
        system_->gather(q_, v_);
        system_->setTime(t);
        system_->zeroFixed(v_);
        if (!acceleration(report))
            return report;
        if (symplectic_) {
            v_ += dt * a_;
            system_->retract(q_, v_, dt, q1_);
        } else {
            system_->retract(q_, v_, dt, q1_);
            v_ += dt * a_;
        }
        system_->setTime(t + dt);
        followConstraints(dt);
        q_.q.swap(q1_.q);
        system_->publish(q_, v_);
        return report;
    }

private:
    /// a_ from M a = f at (q_, v_), on the free DOFs; false (with the
    /// failure in the report) when the mass cannot be inverted.
    bool acceleration(StepReport& report) {
        const int n = system_->dofCount();
        f_.setZero(n);
        system_->addForce(q_, f_);
        system_->addInertialForce(q_, v_, f_);
        if (system_->hasDamping()) {
            damping_.configure(n, noneFixed_);
            damping_.begin();
            system_->addDamping(q_, damping_, 1.0);
            damping_.finish();
            damping_.multiply(v_, product_);
            f_ -= product_;
        }
        system_->reduce(q_, f_); // linearises the constraints at q_ too
        assembleMass(q_);
        if (blocks_.isBlockDiagonal(mass_.matrix())) {
            if (const int dof = blocks_.solve(mass_.matrix(), f_, a_); dof >= 0) {
                report.converged = false;
                report.failure = noMass(dof);
                return false;
            }
        } else if (!solveWithLinearSolver(report)) {
            return false;
        }
        system_->expand(q_, a_);
        return true;
    }

    /// M = P^T M P at q (eliminated DOFs keep a unit diagonal).
    void assembleMass(const Configuration& q) {
        system_->linearizeConstraints(q);
        mass_.configure(system_->dofMap());
        mass_.begin();
        system_->addMassMatrix(q, mass_, 1.0);
        mass_.finish();
        a_.setZero(system_->dofCount());
    }

    std::string noMass(int dof) const {
        return "no mass on " + system_->describeDof(dof) +
               ": explicit integration divides by the mass of every free DOF";
    }

    /// Why the assembled mass cannot be used, "" if it can.
    std::string massProblem() {
        if (blocks_.isBlockDiagonal(mass_.matrix())) {
            const int dof = blocks_.solve(mass_.matrix(), f_, a_); // f_ = 0: only the blocks are checked
            return dof < 0 ? std::string() : noMass(dof);
        }
        if (linearSolver_ != nullptr)
            return {};
        return "the mass matrix is not diagonal (it couples DOFs of different points, as a consistent mass "
               "such as MeshMatrixMass does): add a linear solver (SparseLDLSolver, CholmodSolver, "
               "CGLinearSolver) to node " +
               node()->path() + " or set linearSolver, or use a lumped mass (UniformMass, DiagonalMass)";
    }

    /// a_ = M^-1 f_ with the linear solver, factorising only when M changed.
    bool solveWithLinearSolver(StepReport& report) {
        if (linearSolver_ == nullptr) {
            report.converged = false;
            report.failure = massProblem();
            return false;
        }
        const SparseMatrix& m = mass_.matrix();
        const auto values = std::span<const double>(m.valuePtr(), static_cast<std::size_t>(m.nonZeros()));
        const bool same = factored_ && factoredPattern_ == mass_.patternVersion() &&
                          std::equal(values.begin(), values.end(), factoredValues_.begin(), factoredValues_.end());
        if (!same) {
            const LinearSolver::Status s = linearSolver_->factorize(m, mass_.patternVersion());
            if (s != LinearSolver::Status::Ok)
                return fail(report, s, "factorising the mass matrix");
            factoredValues_.assign(values.begin(), values.end());
            factoredPattern_ = mass_.patternVersion();
            factored_ = true;
        }
        const LinearSolver::Status s = linearSolver_->solve(f_, a_);
        ++report.linearSolves;
        if (s != LinearSolver::Status::Ok)
            return fail(report, s, "solving M a = f");
        return true;
    }

    bool fail(StepReport& report, LinearSolver::Status s, const char* what) {
        report.converged = false;
        report.failure = std::string(what) + " with " + linearSolver_->path() + " failed (" + toString(s) +
                         "): " + linearSolver_->lastMessage();
        factored_ = false;
        return false;
    }

    /// Puts the slave DOFs of q1_ on their constraints at the new time and
    /// gives them the velocity of that motion; fixed DOFs end at rest.
    void followConstraints(double dt) {
        if (system_->dofMap().hasSlaves()) {
            system_->enforceConstraints(q1_);
            system_->difference(q1_, q_, motion_);
            const DofMap& map = system_->dofMap();
            for (int d = 0; d < map.size(); ++d)
                if (map.role(d) == DofMap::Role::Slave)
                    v_[d] = motion_[d] / dt;
        }
        system_->zeroFixed(v_);
    }

    MechanicalSystem* system_ = nullptr;
    LinearSolver* linearSolver_ = nullptr;
    bool symplectic_ = true;
    Configuration q_, q1_;
    DofVector v_, a_, f_, product_, motion_;
    SparseAssembler mass_, damping_;
    NodeBlockMass blocks_; ///< the direct inverse of masses that couple DOFs within nodes only
    std::vector<std::uint8_t> noneFixed_;
    std::vector<double> factoredValues_; ///< the mass values of the last factorisation
    std::uint64_t factoredPattern_ = 0;
    bool factored_ = false;
};

const bool registered = registerComponent<EulerExplicitSolver>(
    {.tag = "EulerExplicitSolver",
     .description = "Explicit Euler: symplectic (semi-implicit, SOFA's default) or forward; a lumped mass is "
                    "divided directly, a consistent one solved with the node's linear solver",
     .aliases = {"EulerSolver"}});

} // namespace
} // namespace flexgraph
