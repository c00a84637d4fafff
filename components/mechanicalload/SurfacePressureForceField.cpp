/// SurfacePressureForceField<Vec3d> (SOFA's tag and fields): a uniform
/// pressure p (Pa) on the triangles and quads of a topology, along their
/// current normals (a follower load; each quad is its triangles (0 1 2) and
/// (0 2 3), as in SOFA). Its potential is E = -p (V(x) - V(X)), V the volume the
/// surface encloses (SurfaceVolume.h), so the force p dV/dx is SOFA's
/// p A n / 3 per triangle corner and the stiffness is the exact Hessian.
///
/// * Closed surfaces (every edge walked once each way): exact.
/// * Open surfaces have no such potential. flexgraph requires `coneApex`, the
///   point o closing the surface by cones, and uses E = -p V_o: the force is
///   SOFA's everywhere except at the boundary vertices, where it differs by
///   terms along the cone faces' normals. These vanish where the boundary is
///   fixed or slides in planes through o (symmetry planes); elsewhere the
///   model differs from SOFA's, by design, rather than lose its energy.
/// * volumeConservationMode: p = p0 V0 / V (SOFA's rule, Boyle's law), with
///   potential -p0 V0 ln(V / V0); exact Hessian, including the dense term
///   p0 V0 / V^2 g g^T (g = dV/dx) that couples every pair of the surface's
///   points (SOFA leaves it out). Closed surfaces only.
/// * pulseMode: p(t) a triangle wave (PressurePulse.h), the potential at each
///   time -p(t) V.
/// * mainDirection (SOFA scales each triangle's load by |n . d|) has no
///   potential and is refused. min/max select the elements inside the box at
///   rest, once; SOFA tests the current positions at every step, a selection
///   that changes with x (and then has no potential).

#include <array>
#include <cmath>
#include <optional>

#include "components/mechanicalload/PressurePulse.h"
#include "components/mechanicalload/PressureSelection.h"
#include "components/mechanicalload/SurfaceVolume.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/ForceField.h"
#include "framework/mechanics/IndexCheck.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/mechanics/StateComponent.h"
#include "framework/mechanics/SystemBuilder.h"
#include "framework/mechanics/TimeDependent.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

namespace {

class SurfacePressureForceField final : public ForceField, public TimeDependent {
public:
    Data<double> d_pressure{this, "pressure", 0.0,
                            "pressure (Pa), pushing along the surface's normals (outward for an outward-oriented "
                            "surface when positive)"};
    Data<Vec3> d_min{this, "min", Vec3::Zero(), "lower corner of the selection box (m), tested at rest"};
    Data<Vec3> d_max{this, "max", Vec3::Zero(), "upper corner of the selection box (m), tested at rest"};
    Data<std::vector<Index>> d_triangleIndices{
        this, "triangleIndices", {}, "loaded triangles; default: all (in the box)"};
    Data<std::vector<Index>> d_quadIndices{this, "quadIndices", {}, "loaded quads; default: all (in the box)"};
    Data<bool> d_pulseMode{this, "pulseMode", false,
                           "pressure a triangle wave in time between pressure and "
                           "pressureLowerBound, starting from 0"};
    Data<double> d_pressureLowerBound{this, "pressureLowerBound", 0.0, "the other bound of the pulse (Pa)"};
    Data<double> d_pressureSpeed{this, "pressureSpeed", 0.0, "rate of the pulse (Pa/s); 0: |pressure| per second",
                                 rules::nonNegative<double>()};
    Data<bool> d_volumeConservationMode{this, "volumeConservationMode", false,
                                        "pressure p V0 / V (Boyle's law) on a closed surface"};
    Data<double> d_defaultVolume{this, "defaultVolume", -1.0,
                                 "V0 (m^3) of volumeConservationMode; -1: the rest volume"};
    Data<bool> d_useTangentStiffness{this, "useTangentStiffness", true,
                                     "accepted for SOFA; the stiffness is always the exact (symmetric) Hessian"};
    Data<Vec3> d_mainDirection{this, "mainDirection", Vec3::Zero(),
                               "refused unless zero: SOFA's |n . d| scaling has no potential"};
    Data<Vec3> d_coneApex{
        this, "coneApex", Vec3::Zero(),
        "flexgraph's: the point closing an open surface (m), required on one; V is then the volume of the "
        "cones from it to the triangles, and the force exact where the boundary is fixed or slides "
        "in planes through it"};
    Link<MechanicalState> l_state{this, "mstate", "the state; default: the one in this node or an ancestor",
                                  "MechanicalState"};
    Link<Topology> l_topology{this, "topology", "the surface; default: the topology in this node or an ancestor",
                              "Topology"};

    void init(InitContext& ctx) override {
        state_ = &resolveState<Vec3Types>(ctx, *this, l_state);
        const Topology& topology = resolveDependency(ctx, *this, l_topology, "topology");
        if (d_mainDirection.value() != Vec3::Zero())
            throw ComponentError("mainDirection is not supported: a pressure scaled by |n . d| has no potential "
                                 "energy; leave it unset");
        const std::vector<Vec3> rest = state_->restCenters();
        std::vector<Triangle> triangles = selectedTriangles(topology, rest);
        if (triangles.empty())
            throw ComponentError("no surface to press on: " + topology.path() +
                                 " has no triangles or quads (in the box)");
        const bool closed = SurfaceVolume::isClosed(triangles);
        if (!closed && !d_coneApex.isSet())
            throw ComponentError("the surface is open (an edge of it is not walked once each way), so a pressure on "
                                 "it has no potential energy; set coneApex, the point closing it (e.g. where its "
                                 "symmetry planes meet), or load a closed surface");
        if (!closed && d_volumeConservationMode.value())
            throw ComponentError("volumeConservationMode needs a closed surface: an open one encloses no volume");
        const Vec3 o = apex(triangles, rest);
        restConeVolume_ = SurfaceVolume::volume(rest, triangles, o);
        volume_ = SurfaceVolume(&state_->layout(), std::move(triangles), o);
        initPulse(ctx);
        initVolumeConservation(ctx);
        if (d_useTangentStiffness.isSet() && !d_useTangentStiffness.value())
            ctx.diagnostics().notice(location(), path(),
                                     "useTangentStiffness=false has no effect: the stiffness is always the exact "
                                     "Hessian of the pressure's potential");
        pressure_ = pulse_ ? 0.0 : d_pressure.value();
    }

    void compileInto(SystemBuilder& builder) override {
        ForceField::compileInto(builder);
        if (pulse_)
            builder.addTimeDependent(*this);
    }

    void setTime(double t) override { pressure_ = pulse_->at(t); }

    double energy(const Configuration& q) const override {
        const double v = volume_.volume(q);
        if (!conserveVolume_) // zero at rest, as the elastic energy, which keeps the total's round-off small
            return -pressure_ * (v - restConeVolume_);
        return v / restVolume_ > 0 ? -pressure_ * restVolume_ * std::log(v / restVolume_) : invalidEnergy;
    }

    void addForce(const Configuration& q, DofVector& f) const override {
        volume_.addGradient(q, pressure_ * volumeFactor(q), f);
    }

    void addStiffness(const Configuration& q, MatrixAccumulator& K, double scale) const override {
        if (!conserveVolume_) {
            volume_.addHessian(q, -scale * pressure_, K);
            return;
        }
        // E = -p0 V0 ln(V/V0): d2E = -p0 V0 / V H + p0 V0 / V^2 g g^T.
        const double v = volume_.volume(q);
        volume_.addHessian(q, -scale * pressure_ * restVolume_ / v, K);
        volume_.addGradientOuterProduct(q, scale * pressure_ * restVolume_ / (v * v), K);
    }

    LoadKind loadKind() const override { return LoadKind::External; }
    std::vector<const MechanicalState*> states() const override { return {state_}; }

    std::string explainInvalid(const Configuration& q) const override {
        if (!conserveVolume_)
            return {};
        const double v = volume_.volume(q);
        return v / restVolume_ > 0 ? std::string()
                                   : "the enclosed volume " + printValue(v) +
                                         " m^3 has not the sign of V0 = " + printValue(restVolume_) +
                                         " m^3: the surface turned inside out";
    }

private:
    /// dE/dV / -p: 1, or V0 / V when the volume is conserved.
    double volumeFactor(const Configuration& q) const {
        return conserveVolume_ ? restVolume_ / volume_.volume(q) : 1.0;
    }

    /// SOFA's choice: the listed triangles, else all (in the box); the same for quads, split into two triangles.
    std::vector<Triangle> selectedTriangles(const Topology& topology, const std::vector<Vec3>& rest) const {
        requireElementsIn(topology.triangles(), "triangle", topology.path(), *state_);
        requireElementsIn(topology.quads(), "quad", topology.path(), *state_);
        std::vector<Triangle> out;
        for (Index k : elementList(d_triangleIndices, topology.triangles(), rest, topology.path(), "triangles")) {
            const Triangle& t = topology.triangles()[k];
            pressure::requireNonZeroArea(rest, {t.begin(), t.end()}, k, "triangle", topology.path());
            out.push_back(t);
        }
        for (Index k : elementList(d_quadIndices, topology.quads(), rest, topology.path(), "quads")) {
            const Quad& q = topology.quads()[k];
            pressure::requireNonZeroArea(rest, {q.begin(), q.end()}, k, "quad", topology.path());
            out.push_back({q[0], q[1], q[2]});
            out.push_back({q[0], q[2], q[3]});
        }
        return out;
    }

    template <class Element>
    std::vector<Index> elementList(const Data<std::vector<Index>>& field, const std::vector<Element>& elements,
                                   const std::vector<Vec3>& rest, const std::string& topology,
                                   const std::string& noun) const {
        if (field.isSet() && field.value().empty())
            throw ComponentError(field.name() + " is set but empty: SOFA would then load every one of " + topology +
                                 "'s " + noun + "; leave it unset for that");
        if (!field.value().empty())
            return pressure::checkedElementList(field.value(), elements.size(), topology, field.name(), noun);
        const bool box = d_min.value() != Vec3::Zero() || d_max.value() != Vec3::Zero();
        std::vector<Index> all;
        for (std::size_t k = 0; k < elements.size(); ++k) {
            bool inside = true;
            for (Index i : elements[k])
                inside = inside && (!box || pressure::inBox(rest[i], d_min.value(), d_max.value()));
            if (inside)
                all.push_back(static_cast<Index>(k));
        }
        return all;
    }

    /// The apex: the given one, else (closed: V does not depend on it) the
    /// surface's rest centroid, which keeps the cones small for round-off.
    Vec3 apex(const std::vector<Triangle>& triangles, const std::vector<Vec3>& rest) const {
        return d_coneApex.isSet() ? d_coneApex.value() : SurfaceVolume::centroid(rest, triangles);
    }

    void initPulse(InitContext& ctx) {
        pulse_.reset();
        if (!d_pulseMode.value()) {
            for (const BaseData* d : std::array<const BaseData*, 2>{&d_pressureLowerBound, &d_pressureSpeed})
                if (d->isSet())
                    ctx.diagnostics().notice(location(), path(), d->name() + " has no effect without pulseMode");
            return;
        }
        const double p = d_pressure.value(), lower = d_pressureLowerBound.value();
        if (p == 0)
            throw ComponentError("pulseMode with pressure 0: set the pressure the pulse reaches first");
        if ((p > 0 && !(lower < p)) || (p < 0 && !(lower > p)))
            throw ComponentError("pressureLowerBound " + printValue(lower) + " must lie on the other side of " +
                                 "pressure " + printValue(p) +
                                 " from 0's direction of travel (below it when "
                                 "pressure > 0, above it when < 0)");
        double speed = d_pressureSpeed.value();
        if (speed == 0) {
            speed = std::abs(p); // SOFA's default, with its warning
            ctx.diagnostics().notice(location(), path(),
                                     "pressureSpeed is 0: using |pressure| per second, as SOFA does");
        }
        pulse_ = PressurePulse{p, lower, speed};
    }

    void initVolumeConservation(InitContext& ctx) {
        conserveVolume_ = d_volumeConservationMode.value();
        if (!conserveVolume_) {
            if (d_defaultVolume.isSet())
                ctx.diagnostics().notice(location(), path(),
                                         "defaultVolume has no effect without volumeConservationMode");
            return;
        }
        const double v0 = d_defaultVolume.value();
        if (v0 != -1 && !(v0 > 0))
            throw ComponentError("defaultVolume must be > 0, or -1 for the rest volume");
        restVolume_ = v0 > 0 ? v0 : restConeVolume_;
        if (restVolume_ == 0)
            throw ComponentError("the surface encloses no volume at rest, so p V0 / V is undefined");
        const std::size_t n = volume_.pointCount();
        if (n > 1000) // the exact Hessian's volume term couples every pair of the surface's points
            ctx.diagnostics().notice(location(), path(),
                                     "volumeConservationMode couples all " + std::to_string(n) +
                                         " surface points in the stiffness (" + std::to_string(n * n) +
                                         " 3x3 blocks per assembly)");
    }

    const MechanicalState* state_ = nullptr;
    SurfaceVolume volume_;
    std::optional<PressurePulse> pulse_;
    bool conserveVolume_ = false;
    double restVolume_ = 0;     ///< V0 (m^3) of volumeConservationMode
    double restConeVolume_ = 0; ///< V at rest (m^3): the energy's zero
    double pressure_ = 0;       ///< p (or p0) now (Pa)
};

const bool registered = registerComponent<SurfacePressureForceField>(
    {.tag = "SurfacePressureForceField",
     .description = "Uniform follower pressure (Pa) on a surface's triangles and quads, potential -p (V - V_rest)",
     .templateName = "Vec3d"});

} // namespace

} // namespace flexgraph
