#pragma once
/// Inverts a mass matrix that couples DOFs only within each node (the 1 to 3
/// DOFs of a point, the 6 of a rigid frame): a lumped point mass, a rigid
/// body's inertia, a mass on points mapped rigidly to one frame (J^T M J).
/// Each node's block is divided directly when it is diagonal, else factorised
/// by a dense Cholesky of at most 6 x 6 on the stack: no allocation. SOFA's
/// explicit solver inverts such masses without a linear solver too.

#include <vector>

#include "framework/linalg/SparseAssembler.h"
#include "framework/mechanics/MechanicalSystem.h"

namespace flexgraph {

class NodeBlockMass {
public:
    /// The node of every DOF of the system's states.
    void setup(const MechanicalSystem& system);
    /// Whether every non-zero entry of the lower triangle couples two DOFs of one node.
    bool isBlockDiagonal(const SparseMatrix& lowerM) const;
    /// a = M^-1 f node by node; the first DOF of a node whose block is not
    /// positive definite (a free DOF without mass), or -1.
    int solve(const SparseMatrix& lowerM, const DofVector& f, DofVector& a) const;

private:
    std::vector<int> nodeOfDof_; ///< per DOF: its node
    std::vector<int> nodeStart_; ///< node k's DOFs are nodeStart_[k] .. nodeStart_[k + 1] - 1
};

} // namespace flexgraph
