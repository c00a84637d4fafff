#include "components/lagrangian/BlockLaws.h"

#include <cmath>

#include "components/lagrangian/ComplianceOperator.h"
#include "framework/core/Error.h"

namespace flexgraph {

namespace {

/// W_BB is treated as singular below this fraction of the problem's largest diagonal.
constexpr double singularFraction = 1e-14;

} // namespace

void BlockLaws::regularize(ConstraintProblem& problem, double epsilon, bool svd) {
    if (epsilon <= 0 || problem.rowCount() == 0)
        return;
    if (!svd) {
        ComplianceOperator(problem).regularize(epsilon);
        return;
    }
    if (problem.unbuilt())
        throw ComponentError("useSVDForRegularization needs W formed; the unbuilt solve cannot decompose it");
    Eigen::MatrixXd& w = problem.compliance();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(w);
    w = eigen.eigenvectors() * eigen.eigenvalues().cwiseMax(epsilon).asDiagonal() * eigen.eigenvectors().transpose();
}

void BlockLaws::factor(ConstraintProblem& problem) {
    const ComplianceOperator w(problem);
    double scale = 0;
    for (int i = 0; i < problem.rowCount(); ++i)
        scale = std::max(scale, std::abs(w.diagonal(i)));
    inverses_.resize(problem.blocks().size());
    firstDiagonal_.resize(problem.blocks().size());
    for (std::size_t b = 0; b < problem.blocks().size(); ++b) {
        const ConstraintBlock& block = problem.blocks()[b];
        // A contact's normal is solved alone; its tangents as a 2x2 block.
        const bool contact = block.law == ConstraintLaw::FrictionContact;
        const int first = contact ? block.firstRow + 1 : block.firstRow;
        const int size = contact ? 2 : block.size;
        firstDiagonal_[b] = w.diagonal(block.firstRow);
        const Eigen::MatrixXd wbb = w.block(first, size);
        const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(wbb);
        if (!(scale > 0) || eigen.eigenvalues().minCoeff() <= singularFraction * scale)
            inverses_[b].resize(0, 0);
        else if (contact)
            inverses_[b] = Eigen::MatrixXd::Identity(2, 2) / eigen.eigenvalues().maxCoeff();
        else
            inverses_[b] = eigen.eigenvectors() * eigen.eigenvalues().cwiseInverse().asDiagonal() *
                           eigen.eigenvectors().transpose();
    }
}

} // namespace flexgraph
