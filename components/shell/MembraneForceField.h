#pragma once
/// The triangle membrane shared by SOFA's TriangularFEMForceField and
/// TriangleFEMForceField: linear triangles in 3-D, each with its plane
/// elasticity and reference volume V = area x thickness, and one of
///   large  the corotated membrane (CorotatedMembrane.h): E = sum V W(F) with
///          the polar rotation, rotation invariant;
///   small  linear plane-stress elasticity (LinearMembrane.h): quadratic in x,
///          invariant under translations only.
/// Force -dE/dx and stiffness d2E/dx2 are exact: per element f_a = -V P g_a
/// and K = V B^T A B (RestTriangle.h). With `large`, a triangle whose current
/// corners are collinear has no polar rotation; the energy is then infinite
/// (invalidEnergy), so line searches back off, and explainInvalid names it.
///
/// How this relates to SOFA's force (docs/verification.md, "Membranes"): SOFA's
/// `large` takes its rotation from the current edge x1 - x0 (a QR frame) and
/// its strain from the current shape's strain-displacement matrix; its force
/// has no energy, and its stiffness leaves out the rotation's derivative. It
/// agrees with this element to first order in the strain: the same linear
/// stiffness at rest, forces that differ by a relative O(strain).

#include <vector>

#include "components/shell/PlaneElasticity.h"
#include "components/shell/RestTriangle.h"
#include "framework/mechanics/ForceField.h"

namespace flexgraph {

class MechanicalState;

namespace shell {

enum class MembraneMethod { Large, Small };

struct MembraneElement {
    RestTriangle rest;
    PlaneElasticity elasticity;
    double volume = 0;                ///< V = area x thickness (m^3, or m^2 with unit thickness)
    Mat6 smallTangent = Mat6::Zero(); ///< `small`: the constant A
};

class MembraneForceField : public ForceField {
public:
    double energy(const Configuration& q) const override;
    void addForce(const Configuration& q, DofVector& f) const override;
    void addStiffness(const Configuration& q, MatrixAccumulator& K, double scale) const override;
    double energyAndForce(const Configuration& q, DofVector& f) const override;
    void addForceAndStiffness(const Configuration& q, DofVector& f, MatrixAccumulator& K, double scale) const override;
    std::string explainInvalid(const Configuration& q) const override;
    std::vector<const MechanicalState*> states() const override { return {state_}; }

protected:
    /// Builds the elements from triangles at the rest points; `young` and
    /// `poisson` hold one value, or one per triangle. Throws ComponentError
    /// (naming the triangle) on a bad value or a degenerate triangle.
    void build(const MechanicalState& state, const std::vector<Triangle>& triangles, const std::vector<Vec3>& rest,
               const std::vector<double>& young, const std::vector<double>& poisson, double thickness, bool planeStrain,
               MembraneMethod method);

private:
    Mat32 deformation(const Configuration& q, const MembraneElement& el) const;
    /// W, P and (when `tangent` is not null) A of element el at F; false when
    /// `large` finds the current triangle flat.
    bool evaluate(const MembraneElement& el, const Mat32& F, double* w, Mat32* P, Mat6* tangent) const;
    void scatterForce(const MembraneElement& el, const Mat32& P, DofVector& f) const;
    void scatterStiffness(const MembraneElement& el, const Mat6& A, MatrixAccumulator& K, double scale) const;
    int dof(Index node) const;

    const MechanicalState* state_ = nullptr;
    std::vector<MembraneElement> elements_;
    MembraneMethod method_ = MembraneMethod::Large;
};

} // namespace shell
} // namespace flexgraph
