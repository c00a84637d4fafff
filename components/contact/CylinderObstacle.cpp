/// CylinderObstacle: a fixed rigid cylinder with flat caps, given by its
/// centre (m), axis (any non-zero vector; normalised), radius (m) and height
/// (m, cap to cap). The paper's O-ring goes around one of diameter 50 mm.
///
/// Analytic distance, in the cylinder's frame (axis z): with rho the distance
/// to the axis and z the axial coordinate, the shape is the rectangle
/// [0, R] x [-H, H] of the (rho, z) half-plane (H = height / 2), and
/// phi = f(rho, z) is that rectangle's signed distance:
///   side  (rho > R, |z| <= H):  phi = rho - R
///   cap   (rho <= R, |z| > H):  phi = |z| - H
///   rim   (rho > R, |z| > H):   phi = |(rho - R, |z| - H)|
///   inside:                     phi = max(rho - R, |z| - H)
/// By the chain rule through rho(p) and z(p), grad phi = f_rho e_r + f_z e_z and
///   d2phi/dp2 = f_rr e_r e_r^T + f_rz (e_r e_z^T + e_z e_r^T) + f_zz e_z e_z^T
///               + f_rho (I - e_r e_r^T - e_z e_z^T) / rho,
/// the last term being the curvature of the side (1/R on the surface).
/// The same cylinder is also a Bullet btCylinderShapeZ (BulletShape.h).

#include <algorithm>
#include <cmath>

#include "components/contact/BulletShape.h"
#include "framework/core/ObjectFactory.h"

namespace flexgraph {

namespace {

Rule<Vec3> nonZero() {
    return {"non-zero", [](const Vec3& v) {
                return v.squaredNorm() > 0 ? std::string() : std::string("must be a non-zero vector");
            }};
}

class CylinderObstacle final : public Obstacle {
public:
    Data<Vec3> d_center{this, "center", Vec3::Zero(), "centre of the cylinder, midway between the caps (m)"};
    Data<Vec3> d_axis{this, "axis", Vec3::UnitZ(), "direction of the axis (normalised)", nonZero()};
    Data<double> d_radius{this, "radius", 0.025, "radius (m)", rules::positive<double>()};
    Data<double> d_height{this, "height", 0.1, "length along the axis, cap to cap (m)", rules::positive<double>()};

    void init(InitContext&) override {
        radius_ = d_radius.value();
        halfHeight_ = 0.5 * d_height.value();
        Rigid3 frame;
        frame.center = d_center.value();
        frame.orientation = Quat::FromTwoVectors(Vec3::UnitZ(), d_axis.value().normalized());
        setShapeFrame(frame);
        bullet_.makeCylinderZ(radius_, halfHeight_);
    }

    bool hasAnalytic() const override { return true; }

    ObstacleShape shape() const override {
        ObstacleShape s;
        s.kind = ObstacleShape::Kind::Cylinder;
        s.radius = radius_;
        s.halfHeight = halfHeight_;
        return s;
    }

protected:
    bool analyticClosest(const Vec3& p, double range, SurfacePoint& out, bool withCurvature) const override;
    bool bulletClosest(const Vec3& p, double range, SurfacePoint& out) const override {
        return bullet_.closest(p, range, out);
    }

private:
    double radius_ = 0, halfHeight_ = 0;
    BulletConvexShape bullet_;
};

/// phi = f(rho, z) and its first and second partial derivatives.
struct PlanarDistance {
    double phi = 0, fr = 0, fz = 0, frr = 0, frz = 0, fzz = 0;
};

PlanarDistance rectangleDistance(double rho, double z, double radius, double halfHeight) {
    const double qr = rho - radius, qz = std::abs(z) - halfHeight, sz = z >= 0 ? 1.0 : -1.0;
    PlanarDistance f;
    if (qr > 0 && qz > 0) { // rim: distance to the circular edge
        const double d = std::hypot(qr, qz), d3 = d * d * d;
        f.phi = d;
        f.fr = qr / d;
        f.fz = sz * qz / d;
        f.frr = qz * qz / d3;
        f.fzz = qr * qr / d3;
        f.frz = -sz * qr * qz / d3;
    } else if (qr > qz) { // side (outside, or inside nearer the side)
        f.phi = qr;
        f.fr = 1;
    } else { // cap
        f.phi = qz;
        f.fz = sz;
    }
    return f;
}

bool CylinderObstacle::analyticClosest(const Vec3& p, double range, SurfacePoint& out, bool withCurvature) const {
    const Vec3 ez = Vec3::UnitZ();
    const Vec3 radial(p.x(), p.y(), 0);
    const double rho = radial.norm();
    // phi >= max(rho - r, |z| - h/2) in every region: a point that far is
    // out of range without the rest (most of the ring's samples, most steps).
    if (std::max(rho - radius_, std::abs(p.z()) - halfHeight_) >= range)
        return false;
    const Vec3 er = rho > 0 ? Vec3(radial / rho) : Vec3::UnitX();
    const PlanarDistance f = rectangleDistance(rho, p.z(), radius_, halfHeight_);
    if (f.phi >= range)
        return false;
    out.distance = f.phi;
    out.normal = f.fr * er + f.fz * ez;
    out.witness = p - f.phi * out.normal;
    if (!withCurvature)
        return true;
    out.curvature =
        f.frr * er * er.transpose() + f.frz * (er * ez.transpose() + ez * er.transpose()) + f.fzz * ez * ez.transpose();
    // Around the axis the side's curvature term is singular; only a point
    // deep inside (nearer the side than the caps, at the axis) gets there.
    if (f.fr != 0 && rho > 1e-12 * radius_)
        out.curvature += f.fr / rho * (Mat3::Identity() - er * er.transpose() - ez * ez.transpose());
    return true;
}

const bool registered = registerComponent<CylinderObstacle>(
    {.tag = "CylinderObstacle",
     .description = "A fixed rigid cylinder with flat caps (analytic distance, or through Bullet)"});

} // namespace
} // namespace flexgraph
