#pragma once
/// The placement SOFA's visual models apply to their vertices once, at init
/// (VisualModelImpl::init): scale first, then rotation, then translation,
///
///     x' = R (s * x) + t,   R = Rz(rz) Ry(ry) Rx(rx)
///
/// (Euler angles in degrees about the fixed x, then y, then z axes: SOFA's
/// Quat::createQuaterFromEuler, ZYX order; the same convention as
/// MechanicalObject's `rotation`). Fields `translation` (m), `rotation`
/// (degrees), `scale3d`, and the old spellings SOFA's parse() still reads:
/// `dx dy dz` (translation's components), `rx ry rz` (rotation's), `scale`
/// (all three scale factors), `sx sy sz` (scale3d's). Writing a vector and one
/// of its old spellings together is an error (SOFA lets the old spelling win
/// silently).
///
/// Only what the scene writes counts: a field that follows a loader through
/// src="@loader" (loaders have their own translation and scale3d, already
/// applied to the points they give) is not applied again, as SOFA's loaders
/// mark theirs not to be linked.

#include "framework/core/Base.h"
#include "framework/core/Data.h"
#include "framework/math/Types.h"

namespace flexgraph {

class VisualPlacement {
public:
    explicit VisualPlacement(Base* owner);

    Data<Vec3> d_translation;
    Data<Vec3> d_rotation;
    Data<Vec3> d_scale3d;
    Data<double> d_dx, d_dy, d_dz, d_rx, d_ry, d_rz;
    /// A list, as the loaders' `scale` is, so that src="@loader" can pair them: one number.
    Data<std::vector<double>> d_scale;
    Data<double> d_sx, d_sy, d_sz;

    /// Reads the fields written; throws ComponentError on a vector written with its old spelling,
    /// or a zero scale factor.
    void init();
    /// True when the scene wrote any of the fields.
    bool given() const { return given_; }

    Vec3 apply(const Vec3& p) const { return rotation_ * p.cwiseProduct(scale_) + translation_; }
    /// A normal carried by the placement (inverse transpose: R (n / s)), unit length.
    Vec3 applyToNormal(const Vec3& n) const { return (rotation_ * n.cwiseQuotient(scale_)).normalized(); }

    const Vec3& scale() const { return scale_; }
    const Quat& rotation() const { return rotation_; }
    const Vec3& translation() const { return translation_; }

private:
    Vec3 vectorOf(const Data<Vec3>& vector, const Data<double>& x, const Data<double>& y, const Data<double>& z,
                  const Vec3& unset);

    bool given_ = false;
    Vec3 scale_ = Vec3::Ones();
    Quat rotation_ = Quat::Identity();
    Vec3 translation_ = Vec3::Zero();
};

} // namespace flexgraph
