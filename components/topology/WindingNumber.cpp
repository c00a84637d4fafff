#include "components/topology/WindingNumber.h"

#include <cmath>
#include <numbers>

namespace flexgraph {

double windingNumber(const std::vector<Vec3>& points, const std::vector<Triangle>& triangles, const Vec3& p) {
    double solidAngles = 0;
    for (const Triangle& t : triangles) {
        // Van Oosterom and Strackee (1983): tan(Omega / 2) = a . (b x c) /
        // (|a||b||c| + (a.b)|c| + (b.c)|a| + (c.a)|b|), with atan2 for the quadrant.
        const Vec3 a = points[t[0]] - p, b = points[t[1]] - p, c = points[t[2]] - p;
        const double la = a.norm(), lb = b.norm(), lc = c.norm();
        const double numerator = a.dot(b.cross(c));
        const double denominator = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
        solidAngles += 2 * std::atan2(numerator, denominator);
    }
    return solidAngles / (4 * std::numbers::pi);
}

} // namespace flexgraph
