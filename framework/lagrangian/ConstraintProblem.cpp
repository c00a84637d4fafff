#include "framework/lagrangian/ConstraintProblem.h"

#include "framework/mechanics/MechanicalState.h"

namespace flexgraph {

void ConstraintProblem::clear() {
    blocks_.clear();
    entries_.clear();
    violation_.clear();
}

int ConstraintProblem::addBlock(ConstraintLaw law, int size, double mu, const Component& owner) {
    const int first = rowCount();
    blocks_.push_back({first, size, law, mu, &owner});
    violation_.resize(violation_.size() + static_cast<std::size_t>(size), 0.0);
    return first;
}

void ConstraintProblem::addEntry(int row, const MechanicalState& state, int dof, double value) {
    if (value != 0)
        entries_.push_back({row, &state, dof, value});
}

void ConstraintProblem::addPointEntry(int row, const MechanicalState& state, Index point, const Vec3& direction) {
    const int first = dofSize(state.kind()) * static_cast<int>(point);
    for (int k = 0; k < spatialSize(state.kind()); ++k)
        addEntry(row, state, first + k, direction[k]);
}

} // namespace flexgraph
