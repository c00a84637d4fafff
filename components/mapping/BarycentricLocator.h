#pragma once
/// Places points in a mesh at rest: for each point, the element holding it
/// and its weights, p = sum_j w_j x_j (BarycentricMapping's setup).
///
/// Volumes (tetrahedra; hexahedra, trilinear, SOFA's corner order) hold a
/// point when its coordinates are all in [0, 1]; surfaces (triangles; quads,
/// bilinear) take the point's projection on the element. A point that no
/// element holds goes to the nearest one (SOFA's rule), with the element's
/// coordinates extended beyond it, so the weights still reproduce the point
/// (volumes) or its projection on the element's plane (surfaces).
/// "Nearest" is the largest coordinate excess over [0, 1] for volumes and
/// the distance to the element for surfaces; ties go to the first element.
/// A uniform grid of the elements' boxes finds the candidates.

#include <array>
#include <vector>

#include "framework/math/Types.h"

namespace flexgraph {

struct BarycentricWeights {
    int count = 0; ///< 3, 4 or 8 nodes
    std::array<Index, 8> nodes{};
    std::array<double, 8> weights{};
};

class BarycentricLocator {
public:
    enum class ElementKind { Tetrahedron, Hexahedron, Triangle, Quad };

    /// `elements` holds `nodesPerElement` node indices per element (4, 8, 3 or 4).
    BarycentricLocator(const std::vector<Vec3>& restPoints, ElementKind kind, std::vector<Index> elements);

    BarycentricWeights locate(const Vec3& p) const;

private:
    struct Candidate {
        double excess; ///< 0 inside (volumes); distance (surfaces)
        BarycentricWeights weights;
    };
    Candidate evaluate(std::size_t element, const Vec3& p) const;
    Candidate tetrahedron(const Index* n, const Vec3& p) const;
    Candidate hexahedron(const Index* n, const Vec3& p) const;
    Candidate triangle(const Index* n, const Vec3& p) const;
    Candidate quad(const Index* n, const Vec3& p) const;
    bool isVolume() const { return kind_ == ElementKind::Tetrahedron || kind_ == ElementKind::Hexahedron; }
    void buildGrid();
    int cellOf(const Vec3& p) const;

    const std::vector<Vec3>& points_;
    ElementKind kind_;
    int perElement_;
    std::vector<Index> elements_;

    // The grid: cells of the elements' boxes (inflated by margin_ for surfaces).
    Vec3 lower_ = Vec3::Zero(), cellSize_ = Vec3::Ones();
    std::array<int, 3> cells_{1, 1, 1};
    double margin_ = 0;
    std::vector<int> cellBegin_;
    std::vector<int> cellElements_;
};

} // namespace flexgraph
