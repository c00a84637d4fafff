#pragma once
/// SOFA's HexahedronFEMForceFieldAndMass<Vec3d> (and, with requireAxisAlignedBoxes,
/// HexahedralFEMForceFieldAndMass): HexahedronFEMForceField's corotated
/// element together with the element's mass, as one component of the scene.
///
/// Per hexahedron: the stiffness K (N/m) of HexahedronFEMForceField and the
/// consistent mass M_ab = rho * integral of N_a N_b dV (kg, HexahedronMass.h;
/// `density` rho in kg/m^3). On a SparseGridTopology K is scaled by the
/// cell's stiffness coefficient and M by its mass coefficient, as SOFA scales
/// them (SparseGridTopology.h: 0.5 on boundary cells with fillWeighted; a
/// region's coefficients on SparseGridMultipleTopology). The mass matrix is M (x) I3, or with lumpedMass its row sums
/// m_a = rho * integral of N_a dV on the diagonal; the kinetic energy is
/// 1/2 v^T M v of the matrix in use. Gravity g (the node's) has the potential
/// E = -g . sum_a m_a x_a, which is the weight M (1 (x) g) of either form.
///
/// In the compiled system this component is the mass (inertia and gravity,
/// an external load) and files its elasticity, E = sum 1/2 u^T K u (an
/// internal force field, CorotatedHexahedron.h), as a second part reported
/// under its own path, so that the static solver's load stepping scales the
/// weight only.
///
/// What differs from SOFA: SOFA's element mass matrix puts rho V (4/3)^3 / 8
/// in every one of its 64 entries per direction (its closed-form integral
/// takes both corners' signs from the first corner and counts the volume 8
/// times), which is not the trilinear element's mass; its gravity is rho V / 8
/// per corner, the row sums here on boxes. flexgraph uses the consistent mass
/// above, whose total is rho V.

#include <string>
#include <vector>

#include "components/fem/HexahedronFEMFields.h"
#include "components/fem/HexahedronMass.h"
#include "components/mass/LumpedPointMass.h"

namespace flexgraph {

class HexahedronFEMForceFieldAndMass : public fem::hex::HexahedronFEMFields<Mass> {
public:
    Data<double> d_density{this, "density", 0.0, "mass density (kg/m^3), required", rules::positive<double>()};
    Data<bool> d_lumpedMass{this, "lumpedMass", false,
                            "lump each row of the consistent mass matrix on its diagonal (a diagonal mass)"};

    void init(InitContext& ctx) override;
    void compileInto(SystemBuilder& builder) override;

    double energy(const Configuration& q) const override;
    void addForce(const Configuration& q, DofVector& f) const override;
    void addStiffness(const Configuration&, MatrixAccumulator&, double) const override {}
    void addMassMatrix(const Configuration& q, MatrixAccumulator& M, double scale) const override;
    double kineticEnergy(const Configuration& q, const DofVector& v) const override;

    /// The elasticity part, as compiled into the system.
    const ForceField& elasticity() const { return elasticity_; }
    /// Per point, the row sums of the mass matrix (kg): what gravity weighs.
    const std::vector<double>& pointMasses() const { return points_.mass; }

protected:
    /// Hexahedron e's stiffness (N/m) and consistent mass (kg, per direction)
    /// on p0, its centred rest corners in its rest frame.
    virtual void elementMatrices(std::size_t e, const fem::hex::Nodes& p0, fem::hex::Mat24& stiffness,
                                 fem::hex::Mat8& mass) const;
    /// Called in init once the topology is known, before the elements are built.
    virtual void prepare(InitContext& ctx, const Topology& topology);

    double youngModulus(std::size_t e) const { return perElement(d_youngModulus, e, elementCount_); }
    double poissonRatio(std::size_t e) const { return perElement(d_poissonRatio, e, elementCount_); }
    double density() const { return density_; }
    /// The sparse grid's stiffness coefficient of hexahedron e (1 on other topologies).
    double stiffnessCoefficient(std::size_t e) const { return stiffness_.empty() ? 1.0 : stiffness_[e]; }
    /// The sparse grid's mass coefficient of hexahedron e (1 on other topologies).
    double massCoefficient(std::size_t e) const { return mass_.empty() ? 1.0 : mass_[e]; }

private:
    /// The elastic energy of the elements: the internal force field this component files.
    class Elasticity final : public ForceField {
    public:
        explicit Elasticity(const HexahedronFEMForceFieldAndMass& owner)
            : owner_(owner) {}
        double energy(const Configuration& q) const override { return owner_.elements_.energy(q); }
        void addForce(const Configuration& q, DofVector& f) const override { owner_.elements_.energyAndForce(q, f); }
        double energyAndForce(const Configuration& q, DofVector& f) const override {
            return owner_.elements_.energyAndForce(q, f);
        }
        void addStiffness(const Configuration& q, MatrixAccumulator& K, double scale) const override {
            owner_.elements_.addStiffness(q, K, scale);
        }
        std::string explainInvalid(const Configuration& q) const override { return owner_.explainElements(q); }
        std::vector<const MechanicalState*> states() const override { return owner_.states(); }
        std::string path() const override { return owner_.path(); }

    private:
        const HexahedronFEMForceFieldAndMass& owner_;
    };

    void buildMasses();

    Elasticity elasticity_{*this};
    std::size_t elementCount_ = 0;
    std::vector<double> stiffness_, mass_; ///< per hexahedron, on a sparse grid: its coefficients
    std::vector<fem::hex::Mat8> masses_;   ///< per hexahedron, consistent (kg)
    LumpedPointMass points_;               ///< row sums per point, and gravity
    double density_ = 0;
    bool lumped_ = false; ///< lumpedMass, copied: evaluation reads no Data
};

} // namespace flexgraph
