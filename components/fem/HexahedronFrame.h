#pragma once
/// The corotated frame of a hexahedron, as SOFA's HexahedronFEMForceField
/// takes it, with its first and second derivatives (for an exact Hessian).
///
/// The frame is a function of the averaged edge matrix M = x W (3 x 3): its
/// columns are the means of the four edges along each natural axis, W = S / 4
/// with S (8 x 3) the corners' signs (HexahedronShape.h). Q (columns: the
/// frame's axes in the world; SOFA's rotation is Q^T) is
///   large  Gram-Schmidt of M's first two columns: q0 = m0 / |m0|,
///          q2 = m0 x m1 / |m0 x m1|, q1 = q2 x q0 (SOFA's computeRotationLarge);
///   polar  the rotation of the polar decomposition M = Q S, S symmetric
///          positive definite (SOFA's computeRotationPolar).
/// Derivatives are taken with respect to the 9 entries of M, column-major
/// (m = row + 3 col), by exact second-order forward differentiation (Eigen's
/// AutoDiff, nested); the polar rotation's, through the implicit condition
/// skew(Q^T M) = 0 (see HexahedronFrame.cpp).

#include <array>

#include "components/fem/HexahedronShape.h"
#include "framework/math/Types.h"

namespace flexgraph::fem::hex {

enum class FrameMethod { Large, Polar };

/// W (8 x 3): M = x W for corners x.
const Eigen::Matrix<double, 8, 3>& edgeWeights();

inline Mat3 edgeMatrix(const Nodes& x) {
    return x * edgeWeights();
}

/// Whether the frame is defined at M: large needs m0 and m0 x m1 clear of
/// zero (relative to |m0| |m1|), polar needs det M > 0 (beyond that the
/// nearest rotation jumps).
bool frameDefined(FrameMethod method, const Mat3& edges);

/// The frame and, with the larger structs, its derivatives dQ/dM_m and
/// d2Q/dM_m dM_n (d2Q[m + 9 n]). The frame must be defined at M.
Mat3 frame(FrameMethod method, const Mat3& edges);

struct FrameDerivatives {
    Mat3 q;
    std::array<Mat3, 9> d;
};
void frame(FrameMethod method, const Mat3& edges, FrameDerivatives& out);

struct FrameSecondDerivatives {
    Mat3 q;
    std::array<Mat3, 9> d;
    std::array<Mat3, 81> dd;
};
void frame(FrameMethod method, const Mat3& edges, FrameSecondDerivatives& out);

} // namespace flexgraph::fem::hex
