#pragma once
/// Where force fields write stiffness, mass and damping contributions. Indices
/// are global DOF indices. Contributions are symmetric: a component adds both
/// (i, j) and (j, i); sparse storage keeps one triangle.

#include "framework/math/Types.h"

namespace flexgraph {

class MatrixAccumulator {
public:
    virtual ~MatrixAccumulator() = default;
    virtual void add(int row, int col, double value) = 0;

    /// A 3x3 block at (row, col), e.g. one node pair of a Vec3 force field.
    virtual void addBlock(int row, int col, const Mat3& block) {
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                add(row + r, col + c, block(r, c));
    }
    /// The same 3x3 block on the diagonal of (row, row) and scaled copies at
    /// (row, col), (col, row) and (col, col): the pattern of a two-node
    /// interaction such as a spring, [B -B; -B B] when sign = -1.
    void addPairBlock(int row, int col, const Mat3& block, double sign = -1.0) {
        addBlock(row, row, block);
        addBlock(col, col, block);
        addBlock(row, col, sign * block);
        addBlock(col, row, sign * block);
    }
};

/// A dense matrix that keeps every contribution: for tests and small problems.
class DenseAccumulator final : public MatrixAccumulator {
public:
    explicit DenseAccumulator(int n)
        : matrix(Eigen::MatrixXd::Zero(n, n)) {}
    void add(int row, int col, double value) override { matrix(row, col) += value; }
    Eigen::MatrixXd matrix;
};

} // namespace flexgraph
