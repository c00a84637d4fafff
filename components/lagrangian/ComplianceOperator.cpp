#include "components/lagrangian/ComplianceOperator.h"

namespace flexgraph {

ComplianceOperator::ComplianceOperator(ConstraintProblem& problem)
    : problem_(problem)
    , lambda_(problem.lambda()) {
    if (!problem.unbuilt())
        return;
    diagonal_.resize(problem.rowCount());
    for (int i = 0; i < problem.rowCount(); ++i)
        diagonal_[i] = entry(i, i);
}

double ComplianceOperator::entry(int i, int j) const {
    if (!problem_.unbuilt())
        return problem_.compliance()(i, j);
    const ComplianceColumns& cc = problem_.columns();
    double sum = i == j ? cc.diagonal[i] : 0.0;
    for (int a = cc.slotStart[static_cast<std::size_t>(i)]; a < cc.slotStart[static_cast<std::size_t>(i) + 1]; ++a)
        for (int b = cc.slotStart[static_cast<std::size_t>(j)]; b < cc.slotStart[static_cast<std::size_t>(j) + 1];
             ++b) {
            const ComplianceColumns::Slot& si = cc.slots[static_cast<std::size_t>(a)];
            const ComplianceColumns::Slot& sj = cc.slots[static_cast<std::size_t>(b)];
            if (si.system != sj.system)
                continue; // the systems' compliances do not couple
            const ComplianceColumns::System& s = cc.systems[static_cast<std::size_t>(si.system)];
            const auto column = s.columns.col(sj.column);
            for (const auto& [dof, value] : s.h[static_cast<std::size_t>(si.column)])
                sum += value * column[dof];
        }
    return sum;
}

Eigen::MatrixXd ComplianceOperator::block(int first, int size) const {
    Eigen::MatrixXd w(size, size);
    for (int i = 0; i < size; ++i)
        for (int j = 0; j < size; ++j)
            w(i, j) = entry(first + i, first + j);
    if (problem_.unbuilt()) // as the dense W is made symmetric
        w = (0.5 * (w + w.transpose())).eval();
    return w;
}

void ComplianceOperator::regularize(double epsilon) {
    if (problem_.unbuilt()) {
        problem_.columns().diagonal.array() += epsilon;
        diagonal_.array() += epsilon;
    } else
        problem_.compliance().diagonal().array() += epsilon;
}

void ComplianceOperator::synchronize() {
    if (!problem_.unbuilt())
        return;
    for (ComplianceColumns::System& s : problem_.columns().systems) {
        Eigen::VectorXd local(static_cast<Eigen::Index>(s.rows.size()));
        for (std::size_t i = 0; i < s.rows.size(); ++i)
            local[static_cast<Eigen::Index>(i)] = lambda_[s.rows[i]];
        s.dq.noalias() = s.columns * local;
    }
}

double ComplianceOperator::unbuiltResidual(int row) const {
    const ComplianceColumns& cc = problem_.columns();
    double r = problem_.violation()[static_cast<std::size_t>(row)] + cc.diagonal[row] * lambda_[row];
    for (int a = cc.slotStart[static_cast<std::size_t>(row)]; a < cc.slotStart[static_cast<std::size_t>(row) + 1];
         ++a) {
        const ComplianceColumns::Slot& slot = cc.slots[static_cast<std::size_t>(a)];
        const ComplianceColumns::System& s = cc.systems[static_cast<std::size_t>(slot.system)];
        for (const auto& [dof, value] : s.h[static_cast<std::size_t>(slot.column)])
            r += value * s.dq[dof];
    }
    return r;
}

void ComplianceOperator::unbuiltChange(int row, double d) {
    ComplianceColumns& cc = problem_.columns();
    for (int a = cc.slotStart[static_cast<std::size_t>(row)]; a < cc.slotStart[static_cast<std::size_t>(row) + 1];
         ++a) {
        const ComplianceColumns::Slot& slot = cc.slots[static_cast<std::size_t>(a)];
        ComplianceColumns::System& s = cc.systems[static_cast<std::size_t>(slot.system)];
        s.dq.noalias() += d * s.columns.col(slot.column);
    }
}

} // namespace flexgraph
