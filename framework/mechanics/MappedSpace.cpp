#include "framework/mechanics/MappedSpace.h"

#include <algorithm>
#include <atomic>

#include "framework/core/Error.h"

namespace flexgraph {

namespace {

std::uint64_t nextVersion() {
    static std::atomic<std::uint64_t> counter{0};
    return ++counter;
}

} // namespace

void MappedSpace::compile(const std::vector<Mapping*>& mappings, const std::vector<MechanicalState*>& independent,
                          int coordCount, int dofCount) {
    order(mappings, independent);
    layOut(coordCount, dofCount);
    compilePatterns();
    version_ = nextVersion();
}

/// Parents first: a mapping is placed once its input is independent or placed.
void MappedSpace::order(const std::vector<Mapping*>& mappings, const std::vector<MechanicalState*>& independent) {
    std::unordered_map<const MechanicalState*, const Mapping*> writer;
    for (const Mapping* m : mappings) {
        if (!m->outputIsMechanical())
            continue;
        const auto [it, inserted] = writer.emplace(m->outputState(), m);
        if (!inserted)
            throw SceneError(m->location(), m->path(),
                             "maps into " + m->outputState()->path() + ", which " + it->second->path() +
                                 " already maps into: a state has one mapping");
    }
    const auto isIndependent = [&](const MechanicalState* s) {
        return std::find(independent.begin(), independent.end(), s) != independent.end();
    };
    const auto known = [&](const MechanicalState* s) {
        return isIndependent(s) || producer_.count(s) != 0;
    };
    mappings_.clear();
    producer_.clear();
    std::vector<Mapping*> pending = mappings;
    while (!pending.empty()) {
        const auto ready = std::find_if(pending.begin(), pending.end(), [&](const Mapping* m) {
            return std::all_of(m->inputs().begin(), m->inputs().end(), known);
        });
        if (ready == pending.end()) {
            const Mapping* m = pending.front();
            const MechanicalState* in = *std::find_if_not(m->inputs().begin(), m->inputs().end(), known);
            throw SceneError(m->location(), m->path(),
                             writer.count(in) ? "its input " + in->path() + " is mapped from its own output: a cycle"
                                              : "its input " + in->path() +
                                                    " is animated by another ODE solver (or none); put both under "
                                                    "one solver");
        }
        if ((*ready)->outputIsMechanical())
            producer_[(*ready)->outputState()] = static_cast<int>(mappings_.size());
        mappings_.push_back(*ready);
        pending.erase(ready);
    }
    all_.resize(mappings_.size());
    for (std::size_t i = 0; i < all_.size(); ++i)
        all_[i] = static_cast<int>(i);
}

/// Mechanical outputs after the independent DOFs, then visual ones.
void MappedSpace::layOut(int coordCount, int dofCount) {
    coordCount_ = coordCount;
    dofCount_ = dofCount;
    int coords = coordCount, dofs = dofCount;
    layoutOrder_.clear();
    const auto place = [&](std::size_t k) {
        Mapping* m = mappings_[k];
        layoutOrder_.push_back(static_cast<int>(k));
        MappingOutput& out = m->output();
        const StateLayout layout{coords, dofs, out.mappedSize()};
        m->setOutputLayout(layout);
        if (MechanicalState* s = m->outputState())
            s->setLayout(layout);
        coords += out.mappedSize() * coordSize(out.mappedKind());
        dofs += out.mappedSize() * dofSize(out.mappedKind());
    };
    // The two passes keep the dependency order within each kind; visual
    // outputs are never inputs.
    for (std::size_t k = 0; k < mappings_.size(); ++k)
        if (mappings_[k]->outputIsMechanical())
            place(k);
    mechanicalDofCount_ = dofs;
    for (std::size_t k = 0; k < mappings_.size(); ++k)
        if (!mappings_[k]->outputIsMechanical())
            place(k);
    extendedCoordCount_ = coords;
    extendedDofCount_ = dofs;
}

void MappedSpace::compilePatterns() {
    const int mappedDofs = extendedDofCount_ - dofCount_;
    rowBegin_.assign(static_cast<std::size_t>(mappedDofs) + 1, 0);
    blockRow_.assign(static_cast<std::size_t>(mappedDofs), 0);
    termColumn_.clear();
    constantValues_.clear();
    mappingTerms_.assign(mappings_.size(), {});
    std::vector<int> begin, columns;
    // In layout order, so that the rows follow the extended DOFs.
    for (const int index : layoutOrder_) {
        const auto k = static_cast<std::size_t>(index);
        const Mapping& m = *mappings_[k];
        m.jacobianPattern(begin, columns);
        const std::vector<int> columnBase = inputColumnBases(m);
        const StateLayout& out = m.outputLayout();
        const int outDofs = out.size * dofSize(m.output().mappedKind());
        if (static_cast<int>(begin.size()) != outDofs + 1)
            throw std::logic_error(m.path() + ": Jacobian pattern of the wrong size");
        mappingTerms_[k].firstTerm = static_cast<int>(termColumn_.size());
        for (int row = 0; row < outDofs; ++row) {
            const int dof = out.dofOffset + row;
            for (int t = begin[static_cast<std::size_t>(row)]; t < begin[static_cast<std::size_t>(row) + 1]; ++t)
                termColumn_.push_back(extendedColumn(m, columnBase, columns[static_cast<std::size_t>(t)]));
            rowBegin_[static_cast<std::size_t>(dof - dofCount_) + 1] = static_cast<int>(termColumn_.size());
            if (m.pointwiseLinear() && row % 3 == 0)
                blockRow_[static_cast<std::size_t>(dof - dofCount_)] = 1;
        }
        mappingTerms_[k].endTerm = static_cast<int>(termColumn_.size());
    }
    constantValues_.assign(termColumn_.size(), 0.0);
    Configuration rest; // constant Jacobians do not depend on the configuration
    for (std::size_t k = 0; k < mappings_.size(); ++k)
        if (mappings_[k]->constantJacobian())
            mappings_[k]->jacobianValues(rest, constantValues_.data() + mappingTerms_[k].firstTerm);
    markSelectionRows();
}

void MappedSpace::markSelectionRows() {
    selectionRow_.assign(blockRow_.size(), 0);
    for (std::size_t k = 0; k < mappings_.size(); ++k) {
        const Mapping& m = *mappings_[k];
        if (!m.constantJacobian())
            continue;
        const StateLayout& out = m.outputLayout();
        for (int d = out.dofOffset; d < out.dofOffset + out.size * dofSize(m.output().mappedKind()); ++d)
            selectionRow_[static_cast<std::size_t>(d - dofCount_)] =
                rowEnd(d) - rowBegin(d) == 1 && constantValues_[static_cast<std::size_t>(rowBegin(d))] == 1.0;
    }
}

int MappedSpace::selectedDof(int dof) const {
    while (dof >= dofCount_) {
        if (selectionRow_[static_cast<std::size_t>(dof - dofCount_)] == 0)
            return -1;
        dof = termColumn_[static_cast<std::size_t>(rowBegin(dof))];
    }
    return dof;
}

std::vector<int> MappedSpace::inputColumnBases(const Mapping& m) {
    std::vector<int> bases{0};
    for (const MechanicalState* in : m.inputs())
        bases.push_back(bases.back() + in->dofCount());
    return bases;
}

int MappedSpace::extendedColumn(const Mapping& m, const std::vector<int>& bases, int column) {
    const auto next = std::upper_bound(bases.begin(), bases.end(), column);
    if (column < 0 || next == bases.end())
        throw std::logic_error(m.path() + ": Jacobian column beyond its inputs' DOFs");
    const auto input = static_cast<std::size_t>(next - bases.begin() - 1);
    return m.inputs()[input]->layout().dofOffset + column - bases[input];
}

std::vector<const MechanicalState*> MappedSpace::independentRoots(const MechanicalState& s) const {
    std::vector<const MechanicalState*> roots;
    collectRoots(s, roots);
    return roots;
}

void MappedSpace::collectRoots(const MechanicalState& s, std::vector<const MechanicalState*>& roots) const {
    const auto it = producer_.find(&s);
    if (it == producer_.end()) {
        if (std::find(roots.begin(), roots.end(), &s) == roots.end())
            roots.push_back(&s);
        return;
    }
    for (const MechanicalState* in : mappings_[static_cast<std::size_t>(it->second)]->inputs())
        collectRoots(*in, roots);
}

std::vector<int> MappedSpace::chainOf(const std::vector<const MechanicalState*>& states) const {
    std::vector<int> chain;
    std::vector<const MechanicalState*> pending(states.begin(), states.end());
    while (!pending.empty()) {
        const MechanicalState* s = pending.back();
        pending.pop_back();
        const auto it = producer_.find(s);
        if (it == producer_.end() || std::find(chain.begin(), chain.end(), it->second) != chain.end())
            continue;
        chain.push_back(it->second);
        for (const MechanicalState* in : mappings_[static_cast<std::size_t>(it->second)]->inputs())
            pending.push_back(in);
    }
    std::sort(chain.begin(), chain.end());
    return chain;
}

MappedSpace::Workspace& MappedSpace::workspace() const {
    thread_local Workspace ws;
    if (ws.boundTo != this || ws.version != version_) {
        ws.q.q.assign(static_cast<std::size_t>(extendedCoordCount_), 0.0);
        ws.v.setZero(extendedDofCount_);
        ws.f.setZero(extendedDofCount_);
        ws.jacobian = constantValues_;
        ws.boundTo = this;
        ws.version = version_;
    }
    return ws;
}

void MappedSpace::refreshJacobian(int mapping, Workspace& ws) const {
    const Mapping& m = *mappings_[static_cast<std::size_t>(mapping)];
    if (!m.constantJacobian())
        m.jacobianValues(ws.q, ws.jacobian.data() + mappingTerms_[static_cast<std::size_t>(mapping)].firstTerm);
}

void MappedSpace::extend(const Configuration& q, const std::vector<int>& chain, Workspace& ws) const {
    std::copy(q.q.begin(), q.q.begin() + coordCount_, ws.q.q.begin());
    for (int k : chain) {
        mappings_[static_cast<std::size_t>(k)]->apply(ws.q);
        refreshJacobian(k, ws);
    }
}

void MappedSpace::clearForces(const std::vector<int>& chain, Workspace& ws) const {
    ws.f.head(dofCount_).setZero();
    for (int k : chain) {
        const StateLayout& out = mappings_[static_cast<std::size_t>(k)]->outputLayout();
        ws.f.segment(out.dofOffset, out.size * dofSize(mappings_[static_cast<std::size_t>(k)]->output().mappedKind()))
            .setZero();
    }
}

void MappedSpace::pullBack(const std::vector<int>& chain, Workspace& ws, MatrixAccumulator* redirect,
                           double scale) const {
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
        const Mapping& m = *mappings_[static_cast<std::size_t>(*it)];
        if (redirect != nullptr && m.hasGeometricStiffness())
            m.addGeometricStiffness(ws.q, ws.f, *redirect, scale);
        const StateLayout& out = m.outputLayout();
        const int outDofs = out.size * dofSize(m.output().mappedKind());
        for (int d = out.dofOffset; d < out.dofOffset + outDofs; ++d) {
            const double fd = ws.f[d];
            if (fd == 0.0)
                continue;
            for (int t = rowBegin(d); t < rowEnd(d); ++t)
                ws.f[termColumn_[static_cast<std::size_t>(t)]] += ws.jacobian[static_cast<std::size_t>(t)] * fd;
        }
    }
}

void MappedSpace::pushVelocities(const DofVector& v, const std::vector<int>& chain, Workspace& ws) const {
    ws.v.head(dofCount_) = v.head(dofCount_);
    for (int k : chain) {
        const Mapping& m = *mappings_[static_cast<std::size_t>(k)];
        const StateLayout& out = m.outputLayout();
        const int outDofs = out.size * dofSize(m.output().mappedKind());
        for (int d = out.dofOffset; d < out.dofOffset + outDofs; ++d) {
            double sum = 0;
            for (int t = rowBegin(d); t < rowEnd(d); ++t)
                sum += ws.jacobian[static_cast<std::size_t>(t)] * ws.v[termColumn_[static_cast<std::size_t>(t)]];
            ws.v[d] = sum;
        }
    }
}

void MappedSpace::publish(const Configuration& q, const DofVector& v) const {
    if (mappings_.empty())
        return;
    Workspace& ws = workspace();
    extend(q, all_, ws);
    pushVelocities(v, all_, ws);
    for (Mapping* m : mappings_) {
        const StateLayout& out = m->outputLayout();
        m->output().readMapped(ws.q.q.data() + out.coordOffset);
        m->output().readMappedVelocities(ws.v.data() + out.dofOffset);
    }
}

void MappedSpace::Redirect::add(int row, int col, double value) {
    const int base = space_.dofCount_;
    if (row >= base) {
        for (int t = space_.rowBegin(row); t < space_.rowEnd(row); ++t)
            add(space_.termColumn_[static_cast<std::size_t>(t)], col, values_[t] * value);
        return;
    }
    if (col >= base) {
        for (int t = space_.rowBegin(col); t < space_.rowEnd(col); ++t)
            add(row, space_.termColumn_[static_cast<std::size_t>(t)], values_[t] * value);
        return;
    }
    target_.add(row, col, value);
}

void MappedSpace::Redirect::addBlock(int row, int col, const Mat3& block) {
    const int base = space_.dofCount_;
    const auto blockRow = [&](int dof) {
        return space_.blockRow_[static_cast<std::size_t>(dof - base)] != 0;
    };
    if (row >= base) {
        if (!blockRow(row)) {
            MatrixAccumulator::addBlock(row, col, block);
            return;
        }
        // Output point = sum_j w_j parent point j: the x row's terms name the parents' x DOFs.
        for (int t = space_.rowBegin(row); t < space_.rowEnd(row); ++t)
            addBlock(space_.termColumn_[static_cast<std::size_t>(t)], col, values_[t] * block);
        return;
    }
    if (col >= base) {
        if (!blockRow(col)) {
            MatrixAccumulator::addBlock(row, col, block);
            return;
        }
        for (int t = space_.rowBegin(col); t < space_.rowEnd(col); ++t)
            addBlock(row, space_.termColumn_[static_cast<std::size_t>(t)], values_[t] * block);
        return;
    }
    target_.addBlock(row, col, block);
}

} // namespace flexgraph
