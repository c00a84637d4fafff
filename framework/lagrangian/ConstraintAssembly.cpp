#include "framework/lagrangian/ConstraintAssembly.h"

#include <new>

#include "framework/core/Error.h"
#include "framework/core/Text.h"
#include "framework/lagrangian/ConstraintCorrection.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/solvers/OdeSolver.h"

namespace flexgraph {

ConstraintAssembly::ConstraintAssembly(const CompiledScene& scene) {
    for (const auto& system : scene.systems) {
        const int index = static_cast<int>(parts_.size());
        parts_.push_back({});
        parts_.back().system = system.get();
        for (const MechanicalState* s : system->states)
            partOf_[s] = index;
        for (const Mapping* m : system->mappedSpace().mappings())
            if (const MechanicalState* s = m->outputState())
                partOf_[s] = index;
    }
    rowBuffers_.resize(parts_.size());
}

void ConstraintAssembly::assemble(ConstraintProblem& problem, double h) {
    if (problem.rowCount() > maxConstraintRows) {
        const Component& c = *problem.blocks().front().owner;
        const double megabytes = 8.0 * problem.rowCount() * problem.rowCount() / (1 << 20);
        throw SceneError(c.location(), c.path(),
                         std::to_string(problem.rowCount()) + " constraint rows this step, above the " +
                             std::to_string(maxConstraintRows) + " whose compliance W fits in 512 MiB (it would take " +
                             text::formatDouble(megabytes) + " MiB); lower the contacts' alarm distance");
    }
    for (Part& part : parts_)
        part.touched = false;
    for (const ConstraintEntry& e : problem.entries()) {
        const auto it = partOf_.find(e.state);
        if (it == partOf_.end())
            continue;
        Part& part = parts_[static_cast<std::size_t>(it->second)];
        if (part.touched)
            continue;
        if (part.system->corrections.empty()) {
            const ConstraintBlock* block = nullptr;
            for (const ConstraintBlock& b : problem.blocks())
                if (e.row >= b.firstRow && e.row < b.firstRow + b.size)
                    block = &b;
            throw SceneError(block->owner->location(), block->owner->path(),
                             "constrains " + e.state->path() + ", whose solver " + part.system->solver->path() +
                                 " has no constraint correction; add one to its node "
                                 "(<UncoupledConstraintCorrection/> or <LinearSolverConstraintCorrection/>)");
        }
        part.touched = true;
        part.system->gather(part.q, part.v);
    }
    buildRows(problem);
    requireCoverage(problem);
    prepareCorrections(h);
    assembleCompliance(problem);
}

void ConstraintAssembly::scatter(const ConstraintEntry& e, Part& part, DofVector& dense) const {
    const MechanicalSystem& system = *part.system;
    if (!system.mappedSpace().isMapped(*e.state)) {
        dense[e.state->layout().dofOffset + e.dof] += e.value;
        return;
    }
    // A mapped entry waits in the extended force vector for the row's one pull-back.
    const MappedSpace& space = system.mappedSpace();
    MappedSpace::Workspace& ws = space.workspace();
    if (!part.pullBackPending) {
        space.clearForces(space.allMappings(), ws);
        part.pullBackPending = true;
    }
    ws.f[e.state->layout().dofOffset + e.dof] += e.value;
}

void ConstraintAssembly::finishRow(Part& part, DofVector& dense) const {
    if (part.pullBackPending) {
        // J^T of the row's mapped entries, through the whole chain at q_free.
        const MappedSpace& space = part.system->mappedSpace();
        MappedSpace::Workspace& ws = space.workspace();
        space.pullBack(space.allMappings(), ws);
        dense += ws.f.head(part.system->dofCount());
        part.pullBackPending = false;
    }
    // The dense row becomes sparse, and is cleared.
    for (int i = 0; i < dense.size(); ++i)
        if (dense[i] != 0) {
            part.h.back().emplace_back(i, dense[i]);
            dense[i] = 0;
        }
}

void ConstraintAssembly::buildRows(const ConstraintProblem& problem) {
    for (std::size_t p = 0; p < parts_.size(); ++p) {
        Part& part = parts_[p];
        part.rows.clear();
        part.h.clear();
        part.pullBackPending = false;
        if (!part.touched)
            continue;
        rowBuffers_[p].setZero(part.system->dofCount());
        const MappedSpace& space = part.system->mappedSpace();
        if (!space.empty()) // the mappings' Jacobians at q_free, once for every row
            space.extend(part.q, space.allMappings(), space.workspace());
    }
    // Entries row by row (a constraint writes each row's entries together).
    const std::vector<ConstraintEntry>& entries = problem.entries();
    std::size_t e = 0;
    while (e < entries.size()) {
        const int row = entries[e].row;
        std::size_t end = e;
        while (end < entries.size() && entries[end].row == row)
            ++end;
        for (; e < end; ++e) {
            const auto it = partOf_.find(entries[e].state);
            if (it == partOf_.end())
                continue;
            Part& part = parts_[static_cast<std::size_t>(it->second)];
            if (part.rows.empty() || part.rows.back() != row) {
                part.rows.push_back(row);
                part.h.emplace_back();
            }
            scatter(entries[e], part, rowBuffers_[static_cast<std::size_t>(it->second)]);
        }
        for (std::size_t p = 0; p < parts_.size(); ++p)
            if (!parts_[p].rows.empty() && parts_[p].rows.back() == row && parts_[p].h.back().empty())
                finishRow(parts_[p], rowBuffers_[p]);
    }
}

void ConstraintAssembly::requireCoverage(const ConstraintProblem& problem) const {
    for (const Part& part : parts_) {
        if (!part.touched || part.system->corrections.front()->coveredState() == nullptr)
            continue;
        for (std::size_t i = 0; i < part.rows.size(); ++i)
            for (const auto& [dof, value] : part.h[i]) {
                const MechanicalState* s = part.system->stateOfDof(dof);
                bool covered = false;
                for (const ConstraintCorrection* c : part.system->corrections)
                    covered = covered || c->coveredState() == s;
                if (covered)
                    continue;
                const ConstraintBlock* block = nullptr;
                for (const ConstraintBlock& b : problem.blocks())
                    if (part.rows[i] >= b.firstRow && part.rows[i] < b.firstRow + b.size)
                        block = &b;
                throw SceneError(block->owner->location(), block->owner->path(),
                                 "moves " + s->path() +
                                     ", which no constraint correction covers; add one to its "
                                     "node (<UncoupledConstraintCorrection/>)");
            }
    }
}

void ConstraintAssembly::prepareCorrections(double h) {
    for (Part& part : parts_)
        if (part.touched)
            for (ConstraintCorrection* c : part.system->corrections)
                c->prepare(*part.system, part.q, h);
}

void ConstraintAssembly::applyCompliance(Part& part, DofVector& dq, DofVector* dv, double h) {
    dq.setZero(part.system->dofCount());
    if (dv != nullptr)
        dv->setZero(part.system->dofCount());
    for (ConstraintCorrection* c : part.system->corrections) {
        if (dv == nullptr && part.system->corrections.size() == 1) {
            c->addCompliance(part.force, dq);
            return;
        }
        part.single.setZero(part.system->dofCount());
        c->addCompliance(part.force, part.single);
        dq += part.single;
        if (dv != nullptr)
            *dv += c->velocityFactor(h) * part.single;
    }
}

void ConstraintAssembly::assembleCompliance(ConstraintProblem& problem) {
    const int m = problem.rowCount();
    Eigen::MatrixXd& w = problem.compliance();
    try {
        w.setZero(m, m);
    } catch (const std::bad_alloc&) {
        const Component& c = *problem.blocks().front().owner;
        throw SceneError(c.location(), c.path(),
                         "out of memory for the compliance W of " + std::to_string(m) + " constraint rows (" +
                             text::formatDouble(8.0 * m * m / (1 << 20)) + " MiB)");
    }
    for (Part& part : parts_) {
        if (!part.touched)
            continue;
        MechanicalSystem& system = *part.system;
        const int n = system.dofCount();
        for (std::size_t i = 0; i < part.rows.size(); ++i) {
            // column = P C P^T H_i^T: the motion that a unit multiplier of row i causes.
            part.force.setZero(n);
            for (const auto& [dof, value] : part.h[i])
                part.force[dof] += value;
            system.reduce(part.q, part.force);
            applyCompliance(part, part.column, nullptr, 0);
            system.expand(part.q, part.column);
            for (std::size_t j = 0; j < part.rows.size(); ++j) {
                double sum = 0;
                for (const auto& [dof, value] : part.h[j])
                    sum += value * part.column[dof];
                w(part.rows[j], part.rows[i]) += sum;
            }
            for (const ConstraintCorrection* c : system.corrections)
                w(part.rows[i], part.rows[i]) += c->regularization();
        }
    }
    // Symmetric up to round-off; make it exactly so for the solvers (in place: W may be large).
    for (int i = 0; i < m; ++i)
        for (int j = 0; j < i; ++j)
            w(i, j) = w(j, i) = 0.5 * (w(i, j) + w(j, i));
}

void ConstraintAssembly::recordStepStart() {
    for (Part& part : parts_)
        part.system->gather(part.start, part.startVelocity);
}

void ConstraintAssembly::requireVelocityIntegration(Part& part, double h) {
    MechanicalSystem& system = *part.system;
    system.retract(part.start, part.v, h, part.corrected);
    system.difference(part.q, part.corrected, part.column);
    const double stepLength = h * part.v.lpNorm<Eigen::Infinity>();
    const double mismatch = part.column.lpNorm<Eigen::Infinity>();
    if (mismatch <= 1e-9 * (1.0 + stepLength))
        return;
    throw SceneError(system.solver->location(), system.solver->path(),
                     "solveVelocityConstraintFirst integrates the positions from the corrected velocities, "
                     "q = q0 + h v, as SOFA does, but this solver's free motion is not q0 + h v_free (off by " +
                         text::formatDouble(mismatch) +
                         "): use an EulerImplicitSolver, or solve at the position level");
}

void ConstraintAssembly::correct(const ConstraintProblem& problem, double h, Level level) {
    const Eigen::VectorXd& lambda = problem.lambda();
    for (Part& part : parts_) {
        if (!part.touched)
            continue;
        MechanicalSystem& system = *part.system;
        if (level == Level::velocity)
            requireVelocityIntegration(part, h);
        part.force.setZero(system.dofCount());
        for (std::size_t i = 0; i < part.rows.size(); ++i)
            for (const auto& [dof, value] : part.h[i])
                part.force[dof] += value * lambda[part.rows[i]];
        system.reduce(part.q, part.force);
        applyCompliance(part, part.dq, &part.dv, h);
        system.expand(part.q, part.dq);
        system.expand(part.q, part.dv);
        part.v += part.dv;
        if (level == Level::position) {
            system.zeroFixed(part.v);
            system.retract(part.q, part.dq, 1.0, part.corrected);
        } else { // SOFA's: x = x0 + h v; dv is zero on the fixed DOFs, which keep their free motion
            system.retract(part.start, part.v, h, part.corrected);
        }
        part.q.q.swap(part.corrected.q);
        system.publish(part.q, part.v);
    }
}

} // namespace flexgraph
