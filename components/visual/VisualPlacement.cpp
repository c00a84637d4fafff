#include "components/visual/VisualPlacement.h"

#include <numbers>

namespace flexgraph {

VisualPlacement::VisualPlacement(Base* owner)
    : d_translation{owner, "translation", Vec3::Zero(), "translation added to the vertices, last (m)"}
    , d_rotation{owner, "rotation", Vec3::Zero(),
                 "rotation of the vertices after scaling: Euler angles in degrees about the fixed x, then y, then z "
                 "axes, as in SOFA"}
    , d_scale3d{owner, "scale3d", Vec3::Ones(), "scale factors applied to the vertices first, per axis"}
    , d_dx{owner, "dx", 0.0, "SOFA's old spelling of translation's x (m)"}
    , d_dy{owner, "dy", 0.0, "SOFA's old spelling of translation's y (m)"}
    , d_dz{owner, "dz", 0.0, "SOFA's old spelling of translation's z (m)"}
    , d_rx{owner, "rx", 0.0, "SOFA's old spelling of rotation's x (degrees)"}
    , d_ry{owner, "ry", 0.0, "SOFA's old spelling of rotation's y (degrees)"}
    , d_rz{owner, "rz", 0.0, "SOFA's old spelling of rotation's z (degrees)"}
    , d_scale{owner,
              "scale",
              {},
              "SOFA's old spelling of a uniform scale3d: one number (or that number three times: SOFA reads the "
              "first)",
              {"one number, or three equal ones",
               [](const std::vector<double>& v) {
                   if (v.size() <= 1 || (v.size() == 3 && v[1] == v[0] && v[2] == v[0]))
                       return std::string();
                   return std::string("must be one number (a uniform scale); SOFA reads only the first of several: "
                                      "write scale3d for one factor per axis");
               }}}
    , d_sx{owner, "sx", 1.0, "SOFA's old spelling of scale3d's x"}
    , d_sy{owner, "sy", 1.0, "SOFA's old spelling of scale3d's y"}
    , d_sz{owner, "sz", 1.0, "SOFA's old spelling of scale3d's z"} {
}

Vec3 VisualPlacement::vectorOf(const Data<Vec3>& vector, const Data<double>& x, const Data<double>& y,
                               const Data<double>& z, const Vec3& unset) {
    const bool old = x.isSet() || y.isSet() || z.isSet();
    if (old && vector.isSet())
        throw ComponentError("'" + vector.name() + "' and its old spelling '" + x.name() + " " + y.name() + " " +
                             z.name() + "' are both written: give one");
    if (old) {
        given_ = true;
        // SOFA's parse(): a component not written takes the field's neutral value.
        return Vec3(x.isSet() ? x.value() : unset.x(), y.isSet() ? y.value() : unset.y(),
                    z.isSet() ? z.value() : unset.z());
    }
    // isSet(), not the value: a field following a loader through src is the loader's, already applied.
    if (vector.isSet()) {
        given_ = true;
        return vector.value();
    }
    return unset;
}

void VisualPlacement::init() {
    given_ = false;
    translation_ = vectorOf(d_translation, d_dx, d_dy, d_dz, Vec3::Zero());
    const Vec3 degrees = vectorOf(d_rotation, d_rx, d_ry, d_rz, Vec3::Zero());
    const bool uniform = d_scale.isSet() && !d_scale.value().empty();
    if (uniform && (d_scale3d.isSet() || d_sx.isSet() || d_sy.isSet() || d_sz.isSet()))
        throw ComponentError("'scale' (uniform) and 'scale3d' or 'sx sy sz' are both written: give one");
    scale_ = uniform ? Vec3::Constant(d_scale.value()[0]) : vectorOf(d_scale3d, d_sx, d_sy, d_sz, Vec3::Ones());
    given_ = given_ || uniform;
    for (int k = 0; k < 3; ++k)
        if (scale_[k] == 0)
            throw ComponentError("a scale factor is 0: the surface would be flat");
    const Vec3 r = degrees * (std::numbers::pi / 180.0);
    rotation_ = Quat(Eigen::AngleAxisd(r.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(r.y(), Vec3::UnitY()) *
                     Eigen::AngleAxisd(r.x(), Vec3::UnitX()));
}

} // namespace flexgraph
