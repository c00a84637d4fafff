#pragma once
/// The systems' side of a FreeMotionAnimationLoop step: carries the rows of
/// a ConstraintProblem from the constraints' states to the independent DOFs
/// of the systems that animate them (through the mappings' Jacobians J^T,
/// at the free configuration), builds W = sum_s H_s C_s H_s^T with each
/// system's ConstraintCorrection, and after the solve moves each system by
/// dq_s = C_s H_s^T lambda and its velocities by velocityFactor dq_s.
/// At the velocity level (SOFA's solveVelocityConstraintFirst) it corrects
/// the velocities only, v = v_free + dv, and integrates the positions from
/// the step's start, q = q_0 (+) h v, as SOFA does.
///
/// Unbuilt (ComplianceForm::unbuilt) it keeps each system's columns
/// C_s H_i^T instead of W (ConstraintProblem::columns), and the correction
/// is the dq_s that the solver accumulated.
///
/// Entries on states that no ODE solver animates (obstacles) are dropped:
/// such a body does not move.

#include <unordered_map>
#include <utility>
#include <vector>

#include "framework/lagrangian/ConstraintProblem.h"
#include "framework/lagrangian/ConstraintSolver.h"
#include "framework/mechanics/SystemBuilder.h"

namespace flexgraph {

class ConstraintAssembly {
public:
    /// The most rows a step may have with W formed: W is dense, 8 m^2 bytes (512 MiB here).
    static constexpr int maxConstraintRows = 1 << 13;
    /// The most memory of the unbuilt form's columns, 8 sum_s n_s m_s bytes (512 MiB, as W's).
    static constexpr double maxColumnBytes = 512.0 * (1 << 20);

    explicit ConstraintAssembly(const CompiledScene& scene);

    /// H_s, the corrections' preparation and W, at the states' free
    /// positions (the systems' published values). Throws SceneError when a
    /// constrained system has no constraint correction, or it fails.
    void assemble(ConstraintProblem& problem, double h, ComplianceForm form = ComplianceForm::dense);
    /// The level at which the multipliers correct the free motion.
    enum class Level { position, velocity };

    /// Keeps every system's configuration at the step's start, before its
    /// free motion: the velocity level integrates from it.
    void recordStepStart();
    /// Applies lambda and publishes the corrected systems. The velocity
    /// level throws SceneError for a system whose free motion is not
    /// q_free = q_0 (+) h v_free (a static or multi-step scheme), which its
    /// integration from q_0 would undo.
    void correct(const ConstraintProblem& problem, double h, Level level);

private:
    using SparseRow = std::vector<std::pair<int, double>>; ///< (independent DOF, coefficient)

    struct Part {
        MechanicalSystem* system = nullptr;
        Configuration q;                         ///< the free configuration
        Configuration corrected;                 ///< q after the correction
        Configuration start;                     ///< q at the step's start (velocity level)
        DofVector startVelocity;                 ///< v at the step's start (unused)
        DofVector v;                             ///< the free velocities
        std::vector<int> rows;                   ///< the problem's rows on this system, ascending
        std::vector<SparseRow> h;                ///< each one's coefficients
        DofVector force, dq, dv, column, single; ///< work vectors (dofCount)
        bool touched = false;
        bool pullBackPending = false; ///< the row has mapped entries waiting in the workspace
        int columnSystem = -1;        ///< its index in the problem's columns (unbuilt)
    };

    /// Adds `e` to the row being built: on an independent DOF at once, on a
    /// mapped one into the mappings' workspace.
    void scatter(const ConstraintEntry& e, Part& part, DofVector& dense) const;
    /// Pulls the row's mapped entries back (one J^T pass) and stores the row sparse.
    void finishRow(Part& part, DofVector& dense) const;
    void buildRows(const ConstraintProblem& problem);
    /// Every DOF a row moves is covered by a correction of its system.
    void requireCoverage(const ConstraintProblem& problem) const;
    void prepareCorrections(double h);
    /// dq = sum of the corrections' C part.force and, if asked, dv = sum of
    /// their velocity factors times their parts.
    void applyCompliance(Part& part, DofVector& dq, DofVector* dv, double h);
    void assembleCompliance(ConstraintProblem& problem);
    /// The unbuilt form: each system's columns, rows and H; the rows' slots.
    void assembleColumns(ConstraintProblem& problem);
    /// c = P C P^T H_i^T into part.column: the motion a unit multiplier of row i causes.
    void complianceColumn(Part& part, std::size_t i);
    /// Whether `part`'s correction is the unbuilt dq (one velocity factor for all its corrections).
    bool usesColumns(const ConstraintProblem& problem, const Part& part, double h) const;
    /// Throws unless part.q = part.start (+) h part.v, to round-off.
    void requireVelocityIntegration(Part& part, double h);

    std::vector<Part> parts_;
    std::unordered_map<const MechanicalState*, int> partOf_; ///< every solved state (mapped ones too)
    std::vector<DofVector> rowBuffers_;                      ///< one dense row per part, reused
    std::vector<int> entryPart_;                             ///< each entry's part (-1: none), reused
};

} // namespace flexgraph
