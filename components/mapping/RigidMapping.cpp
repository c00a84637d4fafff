/// RigidMapping: points (or frames) fixed in a rigid body (SOFA's tag and
/// fields). Output point k rides on input frame i(k) = (c, R):
///     x_k = c + R r_k                 (Vec3 output)
///     X_k = (c + R r_k, R Q_k)        (Rigid3 output)
/// with local coordinates r_k (and Q_k) given by initialPoints or computed
/// from the output's rest positions and the frame's rest pose.
///
/// Along the system's DOF increments (dc, w), with a = R r:
///     dx = dc + w x a = dc - [a]x w,
/// and the second-order term 1/2 w x (w x a) gives the geometric stiffness
/// for the energy gradient g = -f at x:
///     d2(g . x)/dw2 = 1/2 (g a^T + a g^T) - (g . a) I,
/// exact, so Newton converges quadratically through the mapping
/// (tests/verification/test_mappings.cpp measures it).
///
/// A planar frame (Rigid2d: c in the plane z = 0, angle theta) carries Vec2d
/// points the same way, its rotation being R_z(theta): along (dc, dtheta),
/// dx = dc + dtheta z x a, and d2x/dtheta2 = -a gives the geometric
/// stiffness -(g . a) on the angle.

#include <limits>

#include "components/mapping/SofaMappingFlags.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/IndexCheck.h"
#include "framework/mechanics/Mapping.h"

namespace flexgraph {

namespace {

class RigidMapping final : public Mapping {
public:
    Data<std::vector<double>> d_initialPoints{
        this,
        "initialPoints",
        {},
        "local coordinates of the output points in their frame: x y z per point (x y on a planar frame), x y z "
        "qx qy qz qw per frame; default: from the output's rest positions"};
    Data<int> d_index{this, "index", 0, "the input frame every output point rides on",
                      rules::inRange(0, std::numeric_limits<int>::max())};
    Data<bool> d_indexFromEnd{this, "indexFromEnd", false, "count index from the last input frame"};
    Data<std::vector<Index>> d_rigidIndexPerPoint{
        this, "rigidIndexPerPoint", {}, "the input frame of each output point (instead of index)"};
    Data<bool> d_globalToLocalCoords{this, "globalToLocalCoords", false,
                                     "true: the output's rest positions are world coordinates (converted to local "
                                     "ones with the frame's rest pose); false (SOFA's default): they are local "
                                     "coordinates in the frame already"};
    GeometricStiffnessChoice geometricStiffness_{this, "Exact"};

    RigidMapping() { addAlias(d_initialPoints, "points"); }

    bool supports(StateKind in, StateKind out) const override {
        return (in == StateKind::Rigid3 && (out == StateKind::Vec3 || out == StateKind::Rigid3)) ||
               (in == StateKind::Rigid2 && out == StateKind::Vec2);
    }
    std::string supportedTemplates() const override { return "Rigid3d,Vec3d, Rigid3d,Rigid3d or Rigid2d,Vec2d"; }
    bool constantJacobian() const override { return false; }
    bool hasGeometricStiffness() const override { return geometric_; }

    bool initialOutput(InitContext& ctx, StateKind kind, std::vector<double>& coords) override;
    void apply(Configuration& q) const override;
    void jacobianPattern(std::vector<int>& rowBegin, std::vector<int>& inputDof) const override;
    void jacobianValues(const Configuration& q, double* values) const override;
    void addGeometricStiffness(const Configuration& q, const DofVector& f, MatrixAccumulator& K,
                               double scale) const override;

protected:
    void initMapping(InitContext& ctx) override;

private:
    Index frameOf(std::size_t k, int frameCount) const;
    /// initialPoints as local coordinates of `kind` outputs.
    std::vector<Rigid3> givenLocal(StateKind kind) const;
    /// The frames' rest poses (a planar frame as the 3-D frame turned about z).
    static std::vector<Rigid3> restFrames(const MechanicalState& input);
    /// Input frame i at q, as a 3-D frame.
    Rigid3 frameAt(const Configuration& q, Index i) const;

    SofaMappingFlags flags_{this};
    std::vector<Index> frames_; ///< input frame of each output point
    std::vector<Rigid3> local_; ///< each output point's local coordinates (z = 0 for a planar frame's)
    bool rigidOutput_ = false;
    bool planar_ = false; ///< Rigid2d input, Vec2d output
    bool geometric_ = true;
};

/// A planar frame as the 3-D frame it is: origin (x, y, 0), turned about z.
Rigid3 spatialFrame(const Rigid2& f) {
    return Rigid3{Rigid2Types::center(f), Quat(Eigen::AngleAxisd(f.angle, Vec3::UnitZ()))};
}

std::vector<Rigid3> RigidMapping::restFrames(const MechanicalState& input) {
    std::vector<double> rest(static_cast<std::size_t>(input.coordCount()));
    input.writeRestPositions(rest.data());
    const bool planar = input.kind() == StateKind::Rigid2;
    const int per = coordSize(input.kind());
    std::vector<Rigid3> frames(static_cast<std::size_t>(input.size()));
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const double* c = rest.data() + per * static_cast<int>(i);
        frames[i] = planar ? spatialFrame(Rigid2Types::read(c)) : Rigid3Types::read(c);
    }
    return frames;
}

Rigid3 RigidMapping::frameAt(const Configuration& q, Index i) const {
    const StateLayout& in = input().layout();
    return planar_ ? spatialFrame(q.get<Rigid2Types>(in, i)) : q.frame(in, i);
}

Index RigidMapping::frameOf(std::size_t k, int frameCount) const {
    const std::vector<Index>& perPoint = d_rigidIndexPerPoint.value();
    Index frame = static_cast<Index>(d_index.value());
    if (!perPoint.empty()) {
        if (k >= perPoint.size())
            throw ComponentError("rigidIndexPerPoint has " + std::to_string(perPoint.size()) +
                                 " entries for more output points");
        frame = perPoint[k];
    } else if (d_indexFromEnd.value()) {
        frame = static_cast<Index>(frameCount - 1 - d_index.value());
    }
    requireIndexBelow(frame, static_cast<std::size_t>(frameCount), "the input", "frame index", "frames");
    return frame;
}

std::vector<Rigid3> RigidMapping::givenLocal(StateKind kind) const {
    const std::vector<double>& v = d_initialPoints.value();
    const std::size_t per = static_cast<std::size_t>(coordSize(kind));
    if (v.size() % per != 0)
        throw ComponentError("initialPoints has " + std::to_string(v.size()) + " numbers, not " + std::to_string(per) +
                             " per output " + (per == 7 ? "frame" : "point"));
    std::vector<Rigid3> local(v.size() / per);
    for (std::size_t k = 0; k < local.size(); ++k) {
        local[k].center = Vec3(v[per * k], v[per * k + 1], per == 2 ? 0.0 : v[per * k + 2]);
        if (per == 7)
            local[k].orientation = Rigid3Types::read(v.data() + per * k).orientation.normalized();
    }
    return local;
}

bool RigidMapping::initialOutput(InitContext& ctx, StateKind kind, std::vector<double>& coords) {
    MechanicalState* in = inputForSizing(ctx);
    if (in == nullptr || !supports(in->kind(), kind) || d_initialPoints.value().empty())
        return false; // an unsupported pair is reported by init
    const std::vector<Rigid3> local = givenLocal(kind);
    const std::vector<Rigid3> frames = restFrames(*in);
    coords.resize(local.size() * static_cast<std::size_t>(coordSize(kind)));
    for (std::size_t k = 0; k < local.size(); ++k) {
        const Rigid3& frame = frames[frameOf(k, in->size())];
        const Rigid3 x{frame.center + frame.orientation * local[k].center, frame.orientation * local[k].orientation};
        if (kind == StateKind::Vec2)
            Vec2Types::write(x.center.head<2>(), coords.data() + 2 * k);
        else if (kind == StateKind::Vec3)
            Vec3Types::write(x.center, coords.data() + 3 * k);
        else
            Rigid3Types::write(x, coords.data() + 7 * k);
    }
    return true;
}

void RigidMapping::initMapping(InitContext&) {
    flags_.check(*this);
    rigidOutput_ = output().mappedKind() == StateKind::Rigid3;
    planar_ = input().kind() == StateKind::Rigid2;
    geometric_ = geometricStiffness_.on();
    const int n = output().mappedSize();
    const std::vector<Rigid3> frames = restFrames(input());
    frames_.resize(static_cast<std::size_t>(n));
    for (std::size_t k = 0; k < frames_.size(); ++k)
        frames_[k] = frameOf(k, input().size());
    if (!d_initialPoints.value().empty()) {
        local_ = givenLocal(output().mappedKind());
        if (static_cast<int>(local_.size()) != n)
            throw ComponentError("initialPoints has " + std::to_string(local_.size()) + " points but the output " +
                                 output().mappedComponent().path() + " has " + std::to_string(n));
        return;
    }
    const std::vector<double> rest = outputRest();
    const int per = coordSize(output().mappedKind());
    local_.resize(static_cast<std::size_t>(n));
    for (std::size_t k = 0; k < local_.size(); ++k) {
        Rigid3 x;
        x.center = Vec3(rest[per * k], rest[per * k + 1], planar_ ? 0.0 : rest[per * k + 2]);
        if (rigidOutput_)
            x.orientation = Rigid3Types::read(rest.data() + per * k).orientation;
        if (d_globalToLocalCoords.value()) {
            const Rigid3& frame = frames[frames_[k]];
            x.center = frame.orientation.conjugate() * (x.center - frame.center);
            x.orientation = frame.orientation.conjugate() * x.orientation;
        }
        local_[k] = x;
    }
}

void RigidMapping::apply(Configuration& q) const {
    const StateLayout& out = outputLayout();
    for (std::size_t k = 0; k < local_.size(); ++k) {
        const Rigid3 frame = frameAt(q, frames_[k]);
        Rigid3 x;
        x.center = frame.center + frame.orientation * local_[k].center;
        if (planar_) {
            q.set<Vec2Types>(out, static_cast<Index>(k), x.center.head<2>());
            continue;
        }
        if (!rigidOutput_) {
            q.set<Vec3Types>(out, static_cast<Index>(k), x.center);
            continue;
        }
        x.orientation = frame.orientation * local_[k].orientation;
        q.set<Rigid3Types>(out, static_cast<Index>(k), x);
    }
}

void RigidMapping::jacobianPattern(std::vector<int>& rowBegin, std::vector<int>& inputDof) const {
    rowBegin.clear();
    inputDof.clear();
    for (std::size_t k = 0; k < local_.size(); ++k) {
        if (planar_) { // row c of dc + dtheta z x a: dc_c and dtheta
            const int f = 3 * static_cast<int>(frames_[k]);
            for (int c = 0; c < 2; ++c) {
                rowBegin.push_back(static_cast<int>(inputDof.size()));
                inputDof.insert(inputDof.end(), {f + c, f + 2});
            }
            continue;
        }
        const int f = 6 * static_cast<int>(frames_[k]);
        // Row c of dc - [a]x w: dc_c and the two rotation components other than c.
        for (int c = 0; c < 3; ++c) {
            rowBegin.push_back(static_cast<int>(inputDof.size()));
            inputDof.insert(inputDof.end(), {f + c, f + 3 + (c + 1) % 3, f + 3 + (c + 2) % 3});
        }
        if (!rigidOutput_)
            continue;
        for (int c = 0; c < 3; ++c) { // the frame's rotation increment is the input's
            rowBegin.push_back(static_cast<int>(inputDof.size()));
            inputDof.push_back(f + 3 + c);
        }
    }
    rowBegin.push_back(static_cast<int>(inputDof.size()));
}

void RigidMapping::jacobianValues(const Configuration& q, double* values) const {
    for (std::size_t k = 0; k < local_.size(); ++k) {
        const Vec3 a = frameAt(q, frames_[k]).orientation * local_[k].center;
        if (planar_) { // z x a = (-a_y, a_x)
            *values++ = 1.0;
            *values++ = -a.y();
            *values++ = 1.0;
            *values++ = a.x();
            continue;
        }
        // (w x a)_c = w_(c+1) a_(c+2) - w_(c+2) a_(c+1)
        for (int c = 0; c < 3; ++c) {
            *values++ = 1.0;
            *values++ = a[(c + 2) % 3];
            *values++ = -a[(c + 1) % 3];
        }
        if (rigidOutput_)
            for (int c = 0; c < 3; ++c)
                *values++ = 1.0;
    }
}

void RigidMapping::addGeometricStiffness(const Configuration& q, const DofVector& f, MatrixAccumulator& K,
                                         double scale) const {
    const StateLayout& in = input().layout();
    const StateLayout& out = outputLayout();
    const int per = dofSize(output().mappedKind());
    for (std::size_t k = 0; k < local_.size(); ++k) {
        const Vec3 a = frameAt(q, frames_[k]).orientation * local_[k].center;
        if (planar_) {
            const Vec2 g = -f.segment<2>(out.dofOffset + 2 * static_cast<int>(k));
            const int theta = in.dofOffset + 3 * static_cast<int>(frames_[k]) + 2;
            K.add(theta, theta, -scale * g.dot(a.head<2>()));
            continue;
        }
        const Vec3 g = -f.segment<3>(out.dofOffset + per * static_cast<int>(k));
        Mat3 h = 0.5 * (g * a.transpose() + a * g.transpose());
        h.diagonal().array() -= g.dot(a);
        const int w = in.dofOffset + 6 * static_cast<int>(frames_[k]) + 3;
        K.addBlock(w, w, scale * h);
    }
}

const bool registered = registerComponent<RigidMapping>(
    {.tag = "RigidMapping",
     .description = "Maps points (or frames) fixed in rigid bodies: x = c + R r, with the exact geometric stiffness",
     .templateName = "Rigid3d,Vec3d",
     .templateAliases = {"Rigid3,Vec3", "Rigid,Vec3", "Rigid3d,Rigid3d", "Rigid3,Rigid3", "Rigid,Rigid",
                         "Rigid2d,Vec2d", "Rigid2,Vec2"}});

} // namespace
} // namespace flexgraph
