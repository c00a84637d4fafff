#pragma once
/// SOFA's `method` of its linear tetrahedra (TetrahedronFEMForceField,
/// TetrahedralCorotationalFEMForceField, FastTetrahedralCorotationalForceField)
/// and the energy flexgraph evaluates for each:
///   small (Fast: none, linear)  SmallStrainElastic: linear elasticity;
///   polar (Fast: polar2 too)    CorotatedElastic, R = polar(F), det F > 0 required;
///   svd                         CorotatedElastic with the signed SVD: inverted elements allowed;
///   large (Fast: qr)            the polar energy. SOFA's large takes R from a
///                               Gram-Schmidt frame of the edges and no energy;
///                               docs/architecture.md ("Linear tetrahedra") says how the two differ.

#include <string>
#include <vector>

namespace flexgraph::fem {

enum class LinearTetrahedronMethod { Small, Polar, Svd, Large };

/// The SOFA component whose tag, method names and default a variant takes.
enum class LinearTetrahedronDialect { TetrahedronFEM, TetrahedralCorotational, FastTetrahedralCorotational };

struct LinearTetrahedronVocabulary {
    std::string defaultMethod;
    std::vector<std::string> methods;
    std::string help;
};

inline LinearTetrahedronVocabulary vocabulary(LinearTetrahedronDialect d) {
    const std::string common =
        "small: linear elasticity W = mu |eps|^2 + lambda/2 tr^2(eps), eps = sym(F - I) (not rotation invariant); "
        "polar: the exact corotated energy W = mu |F - R|^2 + lambda/2 tr^2(R^T F - I), R = polar rotation of F, "
        "whose gradient is SOFA's corotated force; an inverted element (det F <= 0) has infinite energy";
    const std::string large = "; large: evaluated as polar (SOFA's large takes R from a Gram-Schmidt frame of the "
                              "element's edges and has no energy: the two forces agree to first order in the strain; "
                              "docs/architecture.md)";
    switch (d) {
    case LinearTetrahedronDialect::TetrahedronFEM:
        return {"large",
                {"small", "large", "polar", "svd"},
                common + "; svd: the same energy with the signed SVD, finite for inverted elements" + large +
                    ". SOFA's default: large"};
    case LinearTetrahedronDialect::TetrahedralCorotational:
        return {"large", {"small", "large", "polar"}, common + large + ". SOFA's default: large"};
    case LinearTetrahedronDialect::FastTetrahedralCorotational:
        return {"qr",
                {"qr", "large", "polar", "polar2", "none", "linear", "small"},
                "none, linear, small: linear elasticity; polar, polar2: " + common.substr(common.find("the exact")) +
                    "; qr, large: evaluated as polar (SOFA's qr takes R from a Gram-Schmidt frame of the edges; "
                    "docs/architecture.md). SOFA's default: qr"};
    }
    return {};
}

inline LinearTetrahedronMethod methodNamed(const std::string& m) {
    if (m == "small" || m == "none" || m == "linear")
        return LinearTetrahedronMethod::Small;
    if (m == "polar" || m == "polar2")
        return LinearTetrahedronMethod::Polar;
    if (m == "svd")
        return LinearTetrahedronMethod::Svd;
    return LinearTetrahedronMethod::Large; // large, qr: the field's rule admits nothing else
}

} // namespace flexgraph::fem
