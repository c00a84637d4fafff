#include "components/fem/HexahedronFEMFields.h"

#include <algorithm>

namespace flexgraph::fem::hex {

Rule<std::vector<double>> positiveValues() {
    return {"each > 0", [](const std::vector<double>& v) {
                for (double x : v)
                    if (!(x > 0))
                        return "every value must be > 0, not " + printValue(x);
                return std::string();
            }};
}

Rule<std::vector<double>> poissonValues() {
    return {"each in (-1, 0.5)", [](const std::vector<double>& v) {
                for (double x : v)
                    if (!(x > -1 && x < 0.5))
                        return "every value must be in (-1, 0.5), not " + printValue(x) +
                               (x >= 0.5 ? ": 0.5 is incompressible, where the linear element has no stiffness to "
                                           "give (lambda is infinite)"
                                         : "");
                return std::string();
            }};
}

std::string notAnAxisAlignedBox(const Nodes& rest) {
    const Vec3 low = rest.col(0), size = rest.col(6) - rest.col(0);
    double misfit = 0;
    for (int a = 0; a < 8; ++a) {
        const Vec3 box = low + (cornerSign(a) + Vec3::Ones()).cwiseProduct(size) / 2;
        misfit = std::max(misfit, (rest.col(a) - box).cwiseAbs().maxCoeff());
    }
    if (misfit <= 1e-9 * size.cwiseAbs().maxCoeff() && size.minCoeff() > 0)
        return {};
    return "is not an axis-aligned box with edge 0-1 along +x, 0-3 along +y, 0-4 along +z";
}

} // namespace flexgraph::fem::hex
