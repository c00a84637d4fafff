#pragma once
/// The corotated hexahedra (CorotatedHexahedron.h) of one force field on one
/// Vec3d state, and their sums: E = sum of the elements' energies, its
/// gradient and Hessian assembled node by node. What HexahedronFEMForceField
/// and SOFA's hexahedron *FEMForceFieldAndMass components share.

#include <string>
#include <vector>

#include "components/fem/CorotatedHexahedron.h"
#include "framework/linalg/MatrixAccumulator.h"
#include "framework/mechanics/Configuration.h"
#include "framework/topology/Topology.h"

namespace flexgraph {
class MechanicalState;
}

namespace flexgraph::fem::hex {

class HexahedronElementSet {
public:
    struct Element {
        Hexahedron nodes;
        CorotatedHexahedron model;
    };

    void reset(const MechanicalState& state, std::size_t count);
    void add(const Hexahedron& nodes, const CorotatedHexahedron& model) { elements_.push_back({nodes, model}); }
    const std::vector<Element>& elements() const { return elements_; }

    double energy(const Configuration& q) const;
    /// E, and f -= dE/dx; infinite (f unspecified) where an element has no frame.
    double energyAndForce(const Configuration& q, DofVector& f) const;
    void addStiffness(const Configuration& q, MatrixAccumulator& K, double scale) const;
    /// The first element with no frame at q, or -1.
    long firstUndefined(const Configuration& q) const;

    Nodes corners(const Configuration& q, const Element& el) const;

private:
    int dof(Index node) const;

    const MechanicalState* state_ = nullptr;
    std::vector<Element> elements_;
};

/// "3 4 9 10 ...": the corners of h, for messages.
std::string cornerList(const Hexahedron& h);

/// The rest corners of hexahedron e from the state's rest points; throws
/// ComponentError if a corner is not a point of the state or the element is
/// inverted or degenerate.
Nodes checkedRestCorners(std::size_t e, const Hexahedron& h, const std::vector<Vec3>& rest,
                         const std::string& statePath);

} // namespace flexgraph::fem::hex
