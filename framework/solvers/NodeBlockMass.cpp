#include "framework/solvers/NodeBlockMass.h"

#include <Eigen/Cholesky>

namespace flexgraph {

namespace {
constexpr int maxNodeDofs = 6;
using Block = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, maxNodeDofs, maxNodeDofs>;
using BlockVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, maxNodeDofs, 1>;
} // namespace

void NodeBlockMass::setup(const MechanicalSystem& system) {
    nodeOfDof_.assign(static_cast<std::size_t>(system.dofCount()), -1);
    nodeStart_.clear();
    for (const MechanicalState* s : system.states) {
        const int width = dofSize(s->kind());
        for (int i = 0; i < s->size(); ++i) {
            const int first = s->layout().dofOffset + width * i;
            for (int k = 0; k < width; ++k)
                nodeOfDof_[static_cast<std::size_t>(first + k)] = static_cast<int>(nodeStart_.size());
            nodeStart_.push_back(first);
        }
    }
    nodeStart_.push_back(system.dofCount());
}

bool NodeBlockMass::isBlockDiagonal(const SparseMatrix& m) const {
    for (int col = 0; col < m.outerSize(); ++col)
        for (SparseMatrix::InnerIterator it(m, col); it; ++it)
            if (it.value() != 0.0 &&
                nodeOfDof_[static_cast<std::size_t>(it.row())] != nodeOfDof_[static_cast<std::size_t>(col)])
                return false;
    return true;
}

int NodeBlockMass::solve(const SparseMatrix& m, const DofVector& f, DofVector& a) const {
    for (std::size_t k = 0; k + 1 < nodeStart_.size(); ++k) {
        const int start = nodeStart_[k], n = nodeStart_[k + 1] - start;
        Block block = Block::Zero(n, n);
        bool diagonal = true;
        for (int c = 0; c < n; ++c)
            for (SparseMatrix::InnerIterator it(m, start + c); it; ++it) {
                const int r = static_cast<int>(it.row()) - start; // rows >= the column: the lower triangle
                block(r, c) = block(c, r) = it.value();
                diagonal = diagonal && (r == c || it.value() == 0.0);
            }
        if (diagonal) {
            for (int c = 0; c < n; ++c) {
                if (!(block(c, c) > 0))
                    return start + c;
                a[start + c] = f[start + c] / block(c, c);
            }
            continue;
        }
        const Eigen::LLT<Block> llt(block);
        if (llt.info() != Eigen::Success)
            return start;
        const BlockVector x = llt.solve(f.segment(start, n));
        a.segment(start, n) = x;
    }
    return -1;
}

} // namespace flexgraph
