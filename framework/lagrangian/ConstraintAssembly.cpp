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

void ConstraintAssembly::assemble(ConstraintProblem& problem, double h, ComplianceForm form) {
    if (form == ComplianceForm::dense && problem.rowCount() > maxConstraintRows) {
        const Component& c = *problem.blocks().front().owner;
        const double megabytes = 8.0 * problem.rowCount() * problem.rowCount() / (1 << 20);
        throw SceneError(c.location(), c.path(),
                         std::to_string(problem.rowCount()) + " constraint rows this step, above the " +
                             std::to_string(maxConstraintRows) + " whose compliance W fits in 512 MiB (it would take " +
                             text::formatDouble(megabytes) +
                             " MiB); lower the contacts' alarm distance, or use a Gauss-Seidel solver, which "
                             "solves without forming W");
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
    problem.setUnbuilt(form == ComplianceForm::unbuilt);
    if (form == ComplianceForm::unbuilt) {
        assembleColumns(problem);
    } else {
        problem.columns() = {}; // a last unbuilt step's memory
        assembleCompliance(problem);
    }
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
    const std::vector<ConstraintEntry>& entries = problem.entries();
    entryPart_.resize(entries.size());
    for (std::size_t e = 0; e < entries.size(); ++e) {
        const auto it = partOf_.find(entries[e].state);
        entryPart_[e] = it == partOf_.end() ? -1 : it->second;
    }
    // Part by part: a thread's mapped-space workspace holds one system's
    // Jacobians at a time (binding it to another resets them), so each
    // system's rows are pulled back while its workspace holds its own.
    for (std::size_t p = 0; p < parts_.size(); ++p) {
        Part& part = parts_[p];
        part.rows.clear();
        part.h.clear();
        part.pullBackPending = false;
        if (!part.touched)
            continue;
        DofVector& dense = rowBuffers_[p];
        dense.setZero(part.system->dofCount());
        const MappedSpace& space = part.system->mappedSpace();
        if (!space.empty()) // the mappings' Jacobians at q_free, once for every row
            space.extend(part.q, space.allMappings(), space.workspace());
        // Entries row by row (a constraint writes each row's entries together).
        std::size_t e = 0;
        while (e < entries.size()) {
            const int row = entries[e].row;
            for (; e < entries.size() && entries[e].row == row; ++e) {
                if (entryPart_[e] != static_cast<int>(p))
                    continue;
                if (part.rows.empty() || part.rows.back() != row) {
                    part.rows.push_back(row);
                    part.h.emplace_back();
                }
                scatter(entries[e], part, dense);
            }
            if (!part.rows.empty() && part.rows.back() == row && part.h.back().empty())
                finishRow(part, dense);
        }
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

void ConstraintAssembly::complianceColumn(Part& part, std::size_t i) {
    MechanicalSystem& system = *part.system;
    part.force.setZero(system.dofCount());
    for (const auto& [dof, value] : part.h[i])
        part.force[dof] += value;
    system.reduce(part.q, part.force);
    applyCompliance(part, part.column, nullptr, 0);
    system.expand(part.q, part.column);
}

void ConstraintAssembly::assembleColumns(ConstraintProblem& problem) {
    const int m = problem.rowCount();
    ComplianceColumns& cc = problem.columns();
    problem.compliance().resize(0, 0);
    double bytes = 0;
    int systems = 0;
    for (Part& part : parts_) {
        part.columnSystem = part.touched ? systems++ : -1;
        if (part.touched)
            bytes += 8.0 * part.system->dofCount() * static_cast<double>(part.rows.size());
    }
    const Component& owner = *problem.blocks().front().owner;
    const std::string size = std::to_string(m) + " constraint rows (" + text::formatDouble(bytes / (1 << 20)) + " MiB)";
    if (bytes > maxColumnBytes)
        throw SceneError(owner.location(), owner.path(),
                         "the compliance columns C H^T of " + size +
                             " exceed 512 MiB; lower the contacts' alarm distance");
    try {
        cc.systems.resize(static_cast<std::size_t>(systems));
        cc.diagonal.setZero(m);
        std::vector<int> count(static_cast<std::size_t>(m) + 1, 0);
        for (Part& part : parts_) {
            if (!part.touched)
                continue;
            ComplianceColumns::System& out = cc.systems[static_cast<std::size_t>(part.columnSystem)];
            out.rows = part.rows;
            out.h = part.h;
            out.columns.resize(part.system->dofCount(), static_cast<Eigen::Index>(part.rows.size()));
            out.dq.setZero(part.system->dofCount());
            for (std::size_t i = 0; i < part.rows.size(); ++i) {
                complianceColumn(part, i);
                out.columns.col(static_cast<Eigen::Index>(i)) = part.column;
                for (const ConstraintCorrection* c : part.system->corrections)
                    cc.diagonal[part.rows[i]] += c->regularization();
                ++count[static_cast<std::size_t>(part.rows[i]) + 1];
            }
        }
        // Each row's slots, in the systems' order.
        for (int r = 0; r < m; ++r)
            count[static_cast<std::size_t>(r) + 1] += count[static_cast<std::size_t>(r)];
        cc.slotStart = count;
        cc.slots.resize(static_cast<std::size_t>(count.back()));
        for (int s = 0; s < systems; ++s) {
            const ComplianceColumns::System& sys = cc.systems[static_cast<std::size_t>(s)];
            for (std::size_t i = 0; i < sys.rows.size(); ++i)
                cc.slots[static_cast<std::size_t>(count[static_cast<std::size_t>(sys.rows[i])]++)] = {
                    s, static_cast<int>(i)};
        }
    } catch (const std::bad_alloc&) {
        throw SceneError(owner.location(), owner.path(), "out of memory for the compliance columns of " + size);
    }
}

bool ConstraintAssembly::usesColumns(const ConstraintProblem& problem, const Part& part, double h) const {
    if (!problem.unbuilt())
        return false;
    for (const ConstraintCorrection* c : part.system->corrections)
        if (c->velocityFactor(h) != part.system->corrections.front()->velocityFactor(h))
            return false;
    return true;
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
        const MechanicalSystem& system = *part.system;
        for (std::size_t i = 0; i < part.rows.size(); ++i) {
            complianceColumn(part, i);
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
        if (usesColumns(problem, part, h)) {
            // The solver kept dq = sum_i c_i lambda_i; one velocity factor turns it into dv.
            part.dq = problem.columns().systems[static_cast<std::size_t>(part.columnSystem)].dq;
            part.dv = system.corrections.front()->velocityFactor(h) * part.dq;
        } else {
            part.force.setZero(system.dofCount());
            for (std::size_t i = 0; i < part.rows.size(); ++i)
                for (const auto& [dof, value] : part.h[i])
                    part.force[dof] += value * lambda[part.rows[i]];
            system.reduce(part.q, part.force);
            applyCompliance(part, part.dq, &part.dv, h);
            system.expand(part.q, part.dq);
            system.expand(part.q, part.dv);
        }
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
