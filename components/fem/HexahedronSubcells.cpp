#include "components/fem/HexahedronSubcells.h"

namespace flexgraph::fem::hex {

Mat8 subCellInterpolation(int level, const std::array<int, 3>& cell) {
    const double width = 2.0 / double(1 << level); // natural size of the sub-cell
    Mat8 p;
    for (int b = 0; b < 8; ++b) {
        const Vec3 s = cornerSign(b);
        Vec3 xi;
        for (int k = 0; k < 3; ++k)
            xi[k] = -1 + width * (cell[k] + (s[k] + 1) / 2);
        p.row(b) = shapeValues(xi).transpose();
    }
    return p;
}

void addCondensed(const Mat24& fine, const Mat8& interpolation, double weight, Mat24& coarse) {
    Mat24 p = Mat24::Zero();
    for (int b = 0; b < 8; ++b)
        for (int a = 0; a < 8; ++a)
            p.block<3, 3>(3 * b, 3 * a).diagonal().setConstant(interpolation(b, a));
    coarse.noalias() += weight * (p.transpose() * fine * p);
}

void addCondensed(const Mat8& fine, const Mat8& interpolation, double weight, Mat8& coarse) {
    coarse.noalias() += weight * (interpolation.transpose() * fine * interpolation);
}

} // namespace flexgraph::fem::hex
