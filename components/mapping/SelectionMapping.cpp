#include "components/mapping/SelectionMapping.h"

#include <algorithm>

#include "framework/mechanics/IndexCheck.h"

namespace flexgraph {

bool SelectionMapping::initialOutput(InitContext& ctx, StateKind kind, std::vector<double>& coords) {
    MechanicalState* in = inputForSizing(ctx);
    if (in == nullptr || !supports(in->kind(), kind))
        return false;
    const std::vector<Index> selection = select(*in, nullptr);
    // A frame's centre is its first coordinates.
    const int per = coordSize(in->kind()), taken = coordSize(kind);
    std::vector<double> rest(static_cast<std::size_t>(in->coordCount()));
    in->writeRestPositions(rest.data());
    coords.clear();
    for (Index i : selection) {
        requireIndexBelow(i, static_cast<std::size_t>(in->size()), in->path(), "selected point");
        coords.insert(coords.end(), rest.begin() + per * i, rest.begin() + per * i + taken);
    }
    return true;
}

void SelectionMapping::initMapping(InitContext&) {
    flags_.check(*this);
    inKind_ = input().kind();
    outKind_ = output().mappedKind();
    const std::vector<double> rest = outputRest();
    selection_ = select(input(), &rest);
    for (Index i : selection_)
        requireIndexBelow(i, static_cast<std::size_t>(input().size()), input().path(), "selected point");
    if (static_cast<int>(selection_.size()) != output().mappedSize())
        throw ComponentError("maps " + std::to_string(selection_.size()) + " points but the output " +
                             output().mappedComponent().path() + " has " + std::to_string(output().mappedSize()));
}

void SelectionMapping::apply(Configuration& q) const {
    const int per = coordSize(inKind_), taken = coordSize(outKind_);
    const double* in = q.q.data() + input().layout().coordOffset;
    double* out = q.q.data() + outputLayout().coordOffset;
    for (std::size_t k = 0; k < selection_.size(); ++k)
        std::copy(in + per * selection_[k], in + per * selection_[k] + taken, out + taken * k);
}

void SelectionMapping::jacobianPattern(std::vector<int>& rowBegin, std::vector<int>& inputDof) const {
    // A centre moves with its frame's translational DOFs, first in the frame's.
    const int per = dofSize(inKind_), taken = dofSize(outKind_);
    rowBegin.clear();
    inputDof.clear();
    for (std::size_t k = 0; k < selection_.size(); ++k)
        for (int c = 0; c < taken; ++c) {
            rowBegin.push_back(static_cast<int>(inputDof.size()));
            inputDof.push_back(per * static_cast<int>(selection_[k]) + c);
        }
    rowBegin.push_back(static_cast<int>(inputDof.size()));
}

void SelectionMapping::jacobianValues(const Configuration&, double* values) const {
    std::fill(values, values + selection_.size() * static_cast<std::size_t>(dofSize(outKind_)), 1.0);
}

} // namespace flexgraph
