#pragma once
/// The physics shared by the spring force fields: a set of linear springs
/// between points of two states of one point kind (possibly the same state):
/// Vec3, or SOFA's 1-D and 2-D points (Vec1, Vec2), whose springs are the
/// same formulas on (x, 0, 0) and (x, y, 0), restricted to their DOFs.
///
/// A spring of stiffness ks (N/m) and rest length L (m) between x_a and x_b
/// stores E = 1/2 ks (d - L)^2 with d = |x_b - x_a|; with elongationOnly, only
/// while d > L. Its stiffness block is ks u u^T + ks (1 - L/d) (I - u u^T),
/// u = (x_b - x_a) / d. Its damping kd (N s/m) acts along the spring, C = kd
/// u u^T, and is integrated implicitly (SOFA applies it explicitly).

#include <vector>

#include "framework/core/ValueTraits.h"
#include "framework/linalg/MatrixAccumulator.h"
#include "framework/mechanics/Configuration.h"
#include "framework/mechanics/ForceField.h"

namespace flexgraph {

/// SOFA's LinearSpring text: "i j ks kd L".
struct LinearSpring {
    Index a = 0, b = 0;
    double stiffness = 0, damping = 0, restLength = 0;
    bool operator==(const LinearSpring&) const = default;
};

namespace detail {
template <>
struct Tuple<LinearSpring> {
    static constexpr int size = 5;
    static constexpr const char* name = "Spring (i j ks kd L)";
    static void set(LinearSpring& s, int k, std::string_view tok);
    static void print(const LinearSpring& s, std::string& out);
    static void finish(LinearSpring& s);
};
} // namespace detail

class SpringNetwork {
public:
    struct Spring {
        Index a, b;
        double stiffness, damping, restLength;
        bool elongationOnly;
    };

    /// `dimension`: the points' 1, 2 or 3 coordinates (Vec1, Vec2, Vec3).
    void set(const StateLayout* first, const StateLayout* second, std::vector<Spring> springs, int dimension = 3) {
        first_ = first;
        second_ = second;
        springs_ = std::move(springs);
        dimension_ = dimension;
    }
    const std::vector<Spring>& springs() const { return springs_; }

    double energy(const Configuration& q) const;
    void addForce(const Configuration& q, DofVector& f) const;
    void addStiffness(const Configuration& q, MatrixAccumulator& K, double scale) const;
    void addDamping(const Configuration& q, MatrixAccumulator& C, double scale) const;
    bool hasDamping() const;

private:
    /// Point i of a state in 3-D (0 past its dimension).
    Vec3 point(const Configuration& q, const StateLayout& l, Index i) const;
    int dof(const StateLayout& l, Index i) const { return l.dofOffset + dimension_ * static_cast<int>(i); }
    /// Adds a spring's 3x3 block [B -B; -B B], cut to the points' dimension.
    void addSpringBlock(MatrixAccumulator& K, const Spring& s, const Mat3& block) const;

    const StateLayout* first_ = nullptr;
    const StateLayout* second_ = nullptr;
    std::vector<Spring> springs_;
    int dimension_ = 3;
};

/// A force field whose energy is a SpringNetwork's; subclasses build the springs.
class SpringNetworkForceField : public ForceField {
public:
    double energy(const Configuration& q) const override { return network_.energy(q); }
    void addForce(const Configuration& q, DofVector& f) const override { network_.addForce(q, f); }
    void addStiffness(const Configuration& q, MatrixAccumulator& K, double scale) const override {
        network_.addStiffness(q, K, scale);
    }
    void addDamping(const Configuration& q, MatrixAccumulator& C, double scale) const override {
        network_.addDamping(q, C, scale);
    }
    bool hasDamping() const override { return network_.hasDamping(); }

protected:
    SpringNetwork network_;
};

} // namespace flexgraph
