/// PrecomputedConstraintCorrection: SOFA's compliance computed once. At the
/// first constrained step, C0 = A0^-1, A0 the ODE solver's step matrix at
/// the rest configuration with that step's h and integration factors
/// (M/h^2 + C_d/h + K(q_rest) for backward Euler, N/m), is formed column by
/// column with the ODE solver's own factor, kept dense (dofs x free dofs),
/// and reused every step: dq = C0 f. SOFA does the same with one implicit
/// Euler step per column at init (its .comp file is that dense matrix). A
/// dense C0 rather than a kept factor: the ODE solver's factor is its own
/// and refreshed every step, and with C0 each W column costs n nnz(f)
/// multiply-adds with no solve; memory 8 n n_free bytes, refused above
/// 512 MiB (use LinearSolverConstraintCorrection there). With an iterative
/// linear solver the columns are as accurate as its tolerance (SOFA
/// tightens CGLinearSolver's to 1e-20 for this); with a direct one, to
/// round-off. SOFA computes it at init from the initial positions (in its
/// scenes the rest ones) and the scene's dt; flexgraph at the first
/// constrained step, from the rest positions and that step's h.
///
/// C0 is the exact compliance of a linear elastic body; for a body far from
/// its rest configuration (a corotational FEM turned over) it is the rest
/// one, not the current one. SOFA's `rotations` turns C0 by the FEM's
/// per-node rotations; flexgraph's FEM force fields give none, so it is
/// refused. SOFA writes the computed matrix to a .comp file in its data path
/// (or `fileDir`) and reads it back (`fileCompliance`, unless `recompute`):
/// a scene must not write outside its output folder, so flexgraph computes
/// C0 every run, writes no file (it says so, once) and refuses
/// `fileCompliance` and `fileDir`.

#include "framework/core/Messages.h"
#include "framework/core/ObjectFactory.h"
#include "framework/core/Text.h"
#include "framework/lagrangian/ConstraintCorrection.h"
#include "framework/solvers/OdeSolver.h"

namespace flexgraph {

namespace {

Rule<bool> mustBeFalse(const char* why) {
    return {"must be 0", [why](const bool& v) {
                return v ? std::string(why) : std::string();
            }};
}

Rule<std::string> mustBeEmpty(const char* why) {
    return {"must be empty", [why](const std::string& v) {
                return v.empty() ? std::string() : std::string(why);
            }};
}

class PrecomputedConstraintCorrection final : public ConstraintCorrection {
public:
    /// The most entries C0 may have: 512 MiB of doubles.
    static constexpr double maxEntries = double(1 << 26);

    Data<bool> d_rotations{this, "rotations", false,
                           "SOFA turns the compliance by the FEM's per-node rotations (not supported)",
                           mustBeFalse("rotations is not supported: flexgraph's FEM force fields give no per-node "
                                       "rotations; use LinearSolverConstraintCorrection for large rotations")};
    Data<bool> d_restDeformations{this, "restDeformations", false,
                                  "SOFA reads it only under rotations (refused here); no effect"};
    Data<bool> d_recompute{this, "recompute", false,
                           "SOFA's: do not read the compliance file; flexgraph always computes the compliance"};
    Data<std::string> d_file{this, "fileCompliance", "", "SOFA's precomputed compliance file (not supported)",
                             mustBeEmpty("fileCompliance is not supported: flexgraph computes the compliance at "
                                         "the first constrained step and reads no .comp file")};
    Data<std::string> d_fileDir{this, "fileDir", "", "SOFA's folder to save the compliance in (not supported)",
                                mustBeEmpty("fileDir is not supported: a scene writes nothing outside its output "
                                            "folder, and flexgraph saves no .comp file")};
    Data<double> d_frameScale{this, "debugViewFrameScale", 1.0, "display only: SOFA's drawn frames' size"};

    PrecomputedConstraintCorrection() { addAlias(d_file, "filePrefix"); }

    void prepare(MechanicalSystem& system, const Configuration&, double h) override {
        if (system_ == &system)
            return;
        system_ = &system;
        precompute(system, h);
    }

    void addCompliance(const DofVector& f, DofVector& dq) override {
        for (int j = 0; j < f.size(); ++j) {
            const int column = columnOf_[static_cast<std::size_t>(j)];
            if (f[j] != 0 && column >= 0)
                dq.noalias() += f[j] * compliance_.col(column);
        }
    }

private:
    void precompute(MechanicalSystem& system, double h) {
        const int n = system.dofCount();
        const double entries = double(n) * system.freeDofCount();
        if (entries > maxEntries)
            throw SceneError(location(), path(),
                             "the dense compliance of " + std::to_string(n) + " DOFs (" +
                                 std::to_string(system.freeDofCount()) + " free) would take " +
                                 text::formatDouble(8 * entries / (1 << 20)) +
                                 " MiB, above 512 MiB; use <LinearSolverConstraintCorrection/>");
        Configuration rest;
        system.restConfiguration(rest);
        const std::string why = system.solver->factorizeStepMatrix(rest);
        if (!why.empty())
            throw SceneError(location(), path(),
                             "cannot factorise the step matrix of " + system.solver->path() + " at rest: " + why);
        const std::vector<std::uint8_t>& notFree = system.fixedDofs();
        columnOf_.assign(static_cast<std::size_t>(n), -1);
        compliance_.resize(n, system.freeDofCount());
        DofVector unit = DofVector::Zero(n), column;
        int next = 0;
        for (int j = 0; j < n; ++j) {
            if (notFree[static_cast<std::size_t>(j)] != 0)
                continue;
            unit[j] = 1;
            if (!system.solver->solveStepMatrix(unit, column))
                throw SceneError(location(), path(),
                                 "the solve with the step matrix of " + system.solver->path() + " failed at rest");
            unit[j] = 0;
            columnOf_[static_cast<std::size_t>(j)] = next;
            compliance_.col(next++) = column;
        }
        messages::emit({Severity::Notice, location(), path(),
                        "compliance computed at rest for h = " + text::formatDouble(h) + " s (" + std::to_string(n) +
                            " x " + std::to_string(next) + "); no .comp file is written"});
    }

    const MechanicalSystem* system_ = nullptr;
    Eigen::MatrixXd compliance_; ///< C0's columns of the free DOFs (m/N)
    std::vector<int> columnOf_;  ///< each DOF's column, -1 when not free
};

const bool registered = registerComponent<PrecomputedConstraintCorrection>(
    {.tag = "PrecomputedConstraintCorrection",
     .description = "Lagrangian constraint correction with the compliance of the rest configuration, computed "
                    "once"});

} // namespace
} // namespace flexgraph
