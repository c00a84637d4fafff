#include "components/mass/UniformMass.h"

#include <Eigen/Eigenvalues>

#include "components/mass/RigidMassFile.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/core/Text.h"
#include "framework/mechanics/StateComponent.h"

namespace flexgraph {

template <class Types>
void UniformMass<Types>::init(InitContext& ctx) {
    state_ = &resolveState<Types>(ctx, *this, l_state);
    // A mass file gives vertexMass (readMassFile), or only the inertia with totalMass.
    const bool vertex = d_vertexMass.isSet() || (d_filename.isSet() && !d_totalMass.isSet()),
               total = d_totalMass.isSet();
    if (d_filename.isSet())
        readMassFile(ctx);
    if (vertex == total)
        throw ComponentError(vertex ? "give vertexMass or totalMass, not both"
                                    : "no mass given: set vertexMass or totalMass");
    if (state_->size() == 0)
        throw ComponentError("the state " + state_->path() + " has no points");
    if (Topology* topology = l_topology.get()) {
        ctx.require(*topology);
        if (topology->pointCount() != static_cast<std::size_t>(state_->size()))
            throw ComponentError("the topology '" + topology->path() + "' has " +
                                 std::to_string(topology->pointCount()) + " points, the state " + state_->path() + " " +
                                 std::to_string(state_->size()));
    }
    if (total) {
        // With a mass file, its inertia per unit mass (SOFA: totalMass overrides the file's mass).
        mass_.mass = d_totalMass.value() / state_->size();
        mass_.inertia = mass_.mass * fileInertia_;
    } else if constexpr (isPointKind(Types::kind)) {
        if (!(d_vertexMass.value() > 0))
            throw ComponentError("vertexMass must be > 0");
        mass_.mass = d_vertexMass.value();
    } else if constexpr (Types::kind == StateKind::Rigid2) {
        mass_.mass = d_vertexMass.value().mass;
        mass_.inertia = mass_.mass * d_vertexMass.value().inertia * Mat3::Identity();
    } else {
        mass_.mass = d_vertexMass.value().mass;
        mass_.inertia = d_vertexMass.value().mass * d_vertexMass.value().inertia;
        if (Eigen::SelfAdjointEigenSolver<Mat3>(mass_.inertia).eigenvalues().minCoeff() <= 0)
            throw ComponentError("the inertia tensor must be positive definite");
    }
    gravity_ = node()->gravity();
}

template <class Types>
void UniformMass<Types>::readMassFile(InitContext& ctx) {
    if constexpr (Types::kind != StateKind::Rigid3) {
        (void)ctx;
        throw ComponentError("filename (a rigid mass file) is for Rigid3d frames; give vertexMass or totalMass");
    } else {
        if (d_vertexMass.isSet())
            throw ComponentError("give filename or vertexMass, not both");
        RigidMassFile file;
        try {
            file = readRigidMassFile(resolveFile(d_filename.value()));
        } catch (const std::runtime_error& e) {
            throw ComponentError(e.what());
        }
        if (file.center != Vec3::Zero())
            ctx.diagnostics().notice(location(), path(),
                                     "the mass file's centre of mass (" + text::formatDouble(file.center.norm()) +
                                         " m from the frame) is not applied: the frame's origin is the centre of "
                                         "mass");
        d_vertexMass.setValue(file.mass);
        fileInertia_ = file.mass.inertia;
    }
}

template <class Types>
double UniformMass<Types>::energy(const Configuration& q) const {
    const StateLayout& l = state_->layout();
    double e = 0;
    for (int i = 0; i < l.size; ++i)
        e -= mass_.mass * gravity_.dot(Types::center(q.get<Types>(l, static_cast<Index>(i))));
    return e;
}

template <class Types>
void UniformMass<Types>::addForce(const Configuration&, DofVector& f) const {
    const StateLayout& l = state_->layout();
    const Vec3 weight = mass_.mass * gravity_;
    for (int i = 0; i < l.size; ++i)
        f.segment<n>(dofIndex<Types>(l, static_cast<Index>(i))) += weight.head<n>();
}

template <class Types>
Mat3 UniformMass<Types>::worldInertia(const Configuration& q, Index i) const {
    const Mat3 r = q.frame(state_->layout(), i).orientation.toRotationMatrix();
    return r * mass_.inertia * r.transpose();
}

template <class Types>
void UniformMass<Types>::addMassMatrix(const Configuration& q, MatrixAccumulator& M, double scale) const {
    const StateLayout& l = state_->layout();
    const Mat3 translational = scale * mass_.mass * Mat3::Identity();
    for (int i = 0; i < l.size; ++i) {
        const int d = dofIndex<Types>(l, static_cast<Index>(i));
        if constexpr (n == 3)
            M.addBlock(d, d, translational);
        else
            for (int c = 0; c < n; ++c)
                M.add(d + c, d + c, scale * mass_.mass);
        if constexpr (Types::kind == StateKind::Rigid3)
            M.addBlock(d + 3, d + 3, scale * worldInertia(q, static_cast<Index>(i)));
        if constexpr (Types::kind == StateKind::Rigid2)
            M.add(d + 2, d + 2, scale * mass_.inertia(2, 2));
    }
}

template <class Types>
double UniformMass<Types>::kineticEnergy(const Configuration& q, const DofVector& v) const {
    const StateLayout& l = state_->layout();
    double e = 0;
    for (int i = 0; i < l.size; ++i) {
        const int d = dofIndex<Types>(l, static_cast<Index>(i));
        e += 0.5 * mass_.mass * v.segment<n>(d).squaredNorm();
        if constexpr (Types::kind == StateKind::Rigid3) {
            const Vec3 w = v.segment<3>(d + 3);
            e += 0.5 * w.dot(worldInertia(q, static_cast<Index>(i)) * w);
        }
        if constexpr (Types::kind == StateKind::Rigid2)
            e += 0.5 * mass_.inertia(2, 2) * v[d + 2] * v[d + 2];
    }
    return e;
}

template <class Types>
void UniformMass<Types>::addInertialForce(const Configuration& q, const DofVector& v, DofVector& f) const {
    if constexpr (Types::kind == StateKind::Rigid3) {
        const StateLayout& l = state_->layout();
        for (int i = 0; i < l.size; ++i) {
            const int d = dofIndex<Types>(l, static_cast<Index>(i)) + 3;
            const Vec3 w = v.segment<3>(d);
            f.segment<3>(d) -= w.cross(worldInertia(q, static_cast<Index>(i)) * w);
        }
    } else {
        (void)q, (void)v, (void)f;
    }
}

template class UniformMass<Vec3Types>;
template class UniformMass<Rigid3Types>;
template class UniformMass<Vec1Types>;
template class UniformMass<Vec2Types>;
template class UniformMass<Rigid2Types>;

namespace {
const ComponentInfo info{.tag = "UniformMass",
                         .description = "Equal mass on every point or frame; gravity as its potential"};
const bool registered = registerForAllStateTypes<UniformMass>(info) && registerPlanarFrameVariant<UniformMass>(info);
} // namespace

} // namespace flexgraph
