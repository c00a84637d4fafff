#pragma once
/// ObstacleContactForceField<Vec3d | Rigid3d>: penalty contact between a
/// deformable object and rigid obstacles (Obstacle.h).
///
/// Contact points are the state's points (on Rigid3 frames, their centres)
/// and, optionally, `samplesPerEdge` points on each edge of the topology,
/// x = (1 - t) x_a + t x_b, t = s / (samplesPerEdge + 1), and
/// `samplesPerTriangle` points inside each surface triangle (the boundary of
/// a tetrahedral topology), x = (i x_a + j x_b + k x_c) / n on the interior
/// of the barycentric lattice of order n (1, 3, 6 or 10 points: n = 3 to 6). Each point is a
/// sphere of radius r_c (`contactRadius`, e.g. the O-ring's cross-section
/// radius, 1.55 mm). With phi the signed distance to an obstacle, the overlap
/// g = r_c - phi and k the `stiffness` (N/m):
///     E = sum over points and obstacles of  k/2 max(0, g)^2           (J)
///     f = k g n                    (N, on the point; n = grad phi)
///     K = k (n n^T - g d2phi/dp2)  (N/m)
/// E is C1 with a Hessian that jumps at first touch (g = 0), which Newton
/// handles. The curvature d2phi/dp2 is exact on the analytic path; Bullet
/// gives none, so there K is the Gauss-Newton k n n^T, exact on flat faces.
/// Forces and stiffness on edge and triangle samples are shared by their
/// vertices with the sample's weights (w_a w_b blocks for the stiffness).
///
/// Friction (`friction` = mu > 0; dynamics only): at each step start
/// (StepDependent::beginStep) every contact freezes its point, normal and
/// normal force k g; during the step the energy gains the dissipation
/// potential mu k g f0(|u_T|) of the tangential displacement u_T since then
/// (ContactFriction.h), smoothed below frictionVelocityEps * h.
///
/// Reporting: a contact is a (point, obstacle) pair with g > 0; the report
/// gives their number and the largest overlap g (m).

#include <vector>

#include "components/contact/Obstacle.h"
#include "framework/core/Data.h"
#include "framework/io/ResultReporter.h"
#include "framework/mechanics/ForceField.h"

namespace flexgraph {

struct ContactReport {
    unsigned activeContacts = 0; ///< (point, obstacle) pairs in contact
    double maxPenetration = 0;   ///< largest overlap r_c - phi (m); 0 without contact
};

/// The part of the contact force field other components see, whatever its template.
class ObstacleContact : public ForceField, public ResultReporter {
public:
    /// Contacts at configuration q of this force field's system.
    virtual ContactReport measure(const Configuration& q) const = 0;
    /// Contacts at the state's current (published) positions. Allocates a
    /// copy of the positions: for per-step monitoring read the outputs below.
    virtual ContactReport current() const = 0;

    Data<unsigned> d_activeContacts{this,
                                    "activeContacts",
                                    0,
                                    "number of (point, obstacle) pairs in contact at the start of the last "
                                    "dynamic step (the previous step's end); current() gives the present",
                                    {},
                                    BaseData::Kind::Output};
    Data<double> d_maxPenetration{this,
                                  "maxPenetration",
                                  0.0,
                                  "largest overlap contactRadius - distance (m) at the start of the last "
                                  "dynamic step; current() gives the present",
                                  {},
                                  BaseData::Kind::Output};

    /// summary.json "results": the contacts at the run's end.
    nlohmann::ordered_json result() const override {
        const ContactReport r = current();
        return {{"activeContacts", r.activeContacts}, {"maxPenetration", r.maxPenetration}};
    }

    /// Sets the two outputs above.
    void publishReport(const ContactReport& r) {
        d_activeContacts.setValue(r.activeContacts);
        d_maxPenetration.setValue(r.maxPenetration);
    }
};

} // namespace flexgraph
