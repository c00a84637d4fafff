#pragma once
/// The elements of one kind that an element-FEM force field
/// (LinearSmallStrainFEMForceField, CorotationalFEMForceField) sums:
/// E(q) = sum_e E_e(x_e), each E_e a CorotatedElement on the stiffness of its
/// IsoparametricElement. ElementSet is the kind-independent face the
/// component calls; makeElementSet builds the one for a kind.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "framework/linalg/MatrixAccumulator.h"
#include "framework/mechanics/Configuration.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/topology/Topology.h"

namespace flexgraph::fem::element {

enum class ElementKind { Tetrahedron, Pyramid, Prism, Hexahedron };

/// SOFA's template name of the kind ("Tetrahedron", ...).
const char* kindName(ElementKind kind);
/// Its plural in messages ("tetrahedra", ...).
const char* kindPlural(ElementKind kind);

/// How the rotation of an element is taken (SOFA's rotationMethod).
/// Edges: SOFA's "hexahedron" (hexahedra: the averaged x and y edges) and
/// "triangle" (tetrahedra: edges 0-1 and 0-2), Gram-Schmidt frames.
enum class RotationFit { None, Rigid, Affine, Edges };

struct ElementMaterial {
    /// Young's modulus (Pa) and Poisson's ratio of element e.
    std::function<double(std::size_t)> youngModulus, poissonRatio;
};

class ElementSet {
public:
    virtual ~ElementSet() = default;
    virtual std::size_t size() const = 0;
    virtual double energy(const Configuration& q) const = 0;
    /// E and f -= dE/dq; +infinity (f unspecified) where an element's rotation is undefined.
    virtual double energyAndForce(const Configuration& q, DofVector& f) const = 0;
    virtual void addStiffness(const Configuration& q, MatrixAccumulator& K, double scale) const = 0;
    /// "prism 3 (nodes ...): ..." for the first element of infinite energy, else "".
    virtual std::string explainInvalid(const Configuration& q) const = 0;
    /// The elements' rest volume (m^3).
    virtual double volume() const = 0;
};

/// The elements of `kind` in `topology` on `state`'s rest positions. Throws
/// ComponentError for an empty list, an index out of range or an invalid
/// rest shape, each naming the element.
std::unique_ptr<ElementSet> makeElementSet(ElementKind kind, const Topology& topology, const MechanicalState& state,
                                           const ElementMaterial& material, RotationFit fit);

/// The number of elements of `kind` in `topology`.
std::size_t elementCount(ElementKind kind, const Topology& topology);

} // namespace flexgraph::fem::element
