#include "framework/mechanics/DofMap.h"

#include <atomic>
#include <stdexcept>
#include <string>

namespace flexgraph {

namespace {
std::atomic<std::uint64_t> nextStructureVersion{1};
}

void DofMap::reset(int dofCount) {
    const auto n = static_cast<std::size_t>(dofCount);
    roles_.assign(n, Role::Free);
    notFree_.assign(n, 0);
    ranges_.assign(n, Range{});
    terms_.clear();
    slaves_.clear();
    slaveCount_ = 0;
    freeCount_ = dofCount;
}

void DofMap::fix(int dof) {
    const auto d = static_cast<std::size_t>(dof);
    if (roles_[d] == Role::Slave)
        throw std::logic_error("DofMap: DOF " + std::to_string(dof) + " is both fixed and a slave");
    roles_[d] = Role::Fixed;
}

int DofMap::makeSlave(int dof, std::initializer_list<int> masters) {
    const auto d = static_cast<std::size_t>(dof);
    if (roles_[d] != Role::Free)
        throw std::logic_error("DofMap: DOF " + std::to_string(dof) + " is already fixed or a slave");
    roles_[d] = Role::Slave;
    const int first = static_cast<int>(terms_.size());
    for (int m : masters)
        terms_.push_back({m, 0.0});
    ranges_[d] = {first, static_cast<int>(terms_.size())};
    slaves_.push_back(dof);
    return first;
}

void DofMap::seal() {
    freeCount_ = 0;
    slaveCount_ = 0;
    for (std::size_t d = 0; d < roles_.size(); ++d) {
        notFree_[d] = roles_[d] != Role::Free;
        freeCount_ += roles_[d] == Role::Free;
        slaveCount_ += roles_[d] == Role::Slave;
    }
    for (const Term& t : terms_)
        if (roles_[static_cast<std::size_t>(t.master)] == Role::Slave)
            throw std::logic_error("DofMap: master DOF " + std::to_string(t.master) + " is itself a slave");
    structureVersion_ = nextStructureVersion++;
}

void DofMap::reduce(DofVector& g) const {
    for (int s : slaves_)
        for (const Term* t = termsBegin(s); t != termsEnd(s); ++t)
            g[t->master] += t->coefficient * g[s];
    zeroDependent(g);
}

void DofMap::expand(DofVector& dx) const {
    for (std::size_t d = 0; d < roles_.size(); ++d)
        if (roles_[d] == Role::Fixed)
            dx[static_cast<Eigen::Index>(d)] = 0.0;
    // Masters are free or fixed (seal checks), so their values are final here.
    for (int s : slaves_) {
        double sum = 0;
        for (const Term* t = termsBegin(s); t != termsEnd(s); ++t)
            sum += t->coefficient * dx[t->master];
        dx[s] = sum;
    }
}

void DofMap::zeroDependent(DofVector& v) const {
    for (std::size_t d = 0; d < roles_.size(); ++d)
        if (notFree_[d])
            v[static_cast<Eigen::Index>(d)] = 0.0;
}

} // namespace flexgraph
