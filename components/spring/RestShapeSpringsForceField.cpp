/// RestShapeSpringsForceField<Vec3d | Rigid3d | Vec1d | Vec2d>: springs
/// pulling points back to their rest positions (or to the positions of an
/// external state), as in SOFA. Energy per point: 1/2 k |x - x0|^2 (x in 1,
/// 2 or 3 dimensions: on a DistanceMapping's Vec1 output, a stiff spring on
/// the distance), plus on rigid frames
/// 1/2 k_a |theta|^2 with theta = log(R R0^T) the rotation vector from rest.
/// The rotational force is -k_a theta; the stiffness is the symmetric part of
/// its derivative, k_a sym(J_l^-1(theta)), exact at equilibrium.

#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/ForceField.h"
#include "framework/mechanics/IndexCheck.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/mechanics/StateComponent.h"

namespace flexgraph {

namespace {

template <class Types>
class RestShapeSpringsForceField final : public ForceField {
public:
    Data<std::vector<Index>> d_points{this, "points", {}, "points held by springs; default: all"};
    Data<std::vector<double>> d_stiffness{this,
                                          "stiffness",
                                          {100.0},
                                          "spring stiffness (N/m): one value for all points, or one per point",
                                          rules::allNonNegative<double>()};
    Data<std::vector<double>> d_angularStiffness{
        this,
        "angularStiffness",
        {},
        "Rigid3d: angular stiffness (N m/rad), one or one per point; default: stiffness",
        rules::allNonNegative<double>()};
    Data<std::vector<Index>> d_externalPoints{
        this, "external_points", {}, "indices in external_rest_shape of each point's anchor; default: points"};
    Link<MechanicalState> l_external{this, "external_rest_shape",
                                     "state whose current positions are the anchors; default: own rest_position",
                                     "MechanicalState"};
    Link<MechanicalState> l_state{this, "mstate", "the state; default: the one in this node or an ancestor",
                                  "MechanicalState"};

    RestShapeSpringsForceField() { addAlias(d_points, "indices"); }

    void init(InitContext& ctx) override {
        state_ = &resolveState<Types>(ctx, *this, l_state);
        points_ = d_points.value();
        if (points_.empty())
            for (int i = 0; i < state_->size(); ++i)
                points_.push_back(static_cast<Index>(i));
        requireIndicesIn(points_, *state_, "point");
        stiffness_ = perPoint(d_stiffness.value(), "stiffness");
        angular_ = d_angularStiffness.isSet() ? perPoint(d_angularStiffness.value(), "angularStiffness") : stiffness_;
        anchorsFromExternal(ctx);
    }

    double energy(const Configuration& q) const override {
        double e = 0;
        for (std::size_t k = 0; k < points_.size(); ++k) {
            const auto [dx, theta] = offset(q, k);
            e += 0.5 * stiffness_[k] * dx.squaredNorm();
            if constexpr (Types::kind == StateKind::Rigid3)
                e += 0.5 * angular_[k] * theta.squaredNorm();
        }
        return e;
    }

    void addForce(const Configuration& q, DofVector& f) const override {
        for (std::size_t k = 0; k < points_.size(); ++k) {
            const auto [dx, theta] = offset(q, k);
            const int d = dofIndex<Types>(state_->layout(), points_[k]);
            f.segment<n>(d) -= stiffness_[k] * dx.template head<n>();
            if constexpr (Types::kind == StateKind::Rigid3)
                f.segment<3>(d + 3) -= angular_[k] * theta;
        }
    }

    void addStiffness(const Configuration& q, MatrixAccumulator& K, double scale) const override {
        for (std::size_t k = 0; k < points_.size(); ++k) {
            const int d = dofIndex<Types>(state_->layout(), points_[k]);
            if constexpr (n == 3)
                K.addBlock(d, d, scale * stiffness_[k] * Mat3::Identity());
            else
                for (int c = 0; c < n; ++c)
                    K.add(d + c, d + c, scale * stiffness_[k]);
            if constexpr (Types::kind == StateKind::Rigid3) {
                const Mat3 j = rotation::invLeftJacobian(offset(q, k).second);
                K.addBlock(d + 3, d + 3, scale * angular_[k] * 0.5 * (j + j.transpose()));
            }
        }
    }

    std::vector<const MechanicalState*> states() const override { return {state_}; }

private:
    std::vector<double> perPoint(const std::vector<double>& values, const char* name) const {
        if (values.size() == 1)
            return std::vector<double>(points_.size(), values[0]);
        if (values.size() != points_.size())
            throw ComponentError(std::string(name) + " has " + std::to_string(values.size()) + " values for " +
                                 std::to_string(points_.size()) + " points; give one, or one per point");
        return values;
    }

    /// Anchors: the external state's current positions (taken at init), else own rest positions.
    void anchorsFromExternal(InitContext& ctx) {
        const MechanicalState* source = l_external.get();
        std::vector<Index> sourcePoints = points_;
        if (source != nullptr) {
            ctx.require(const_cast<MechanicalState&>(*source));
            if (source->kind() != Types::kind)
                throw ComponentError("external_rest_shape " + source->path() + " is not a " + Types::name + " state");
            if (d_externalPoints.isSet())
                sourcePoints = d_externalPoints.value();
            if (sourcePoints.size() != points_.size())
                throw ComponentError("external_points must have one index per point");
        }
        const MechanicalState& from = source != nullptr ? *source : *state_;
        std::vector<double> coords(from.coordCount());
        if (source != nullptr)
            from.writePositions(coords.data());
        else
            from.writeRestPositions(coords.data());
        anchors_.clear();
        for (Index i : sourcePoints) {
            requireIndexIn(i, from, "anchor index");
            anchors_.push_back(Types::read(coords.data() + Types::coordSize * i));
        }
    }

    /// Displacement from the anchor and, on rigid frames, the rotation vector from it.
    std::pair<Vec3, Vec3> offset(const Configuration& q, std::size_t k) const {
        const auto x = q.get<Types>(state_->layout(), points_[k]);
        if constexpr (Types::kind == StateKind::Rigid3)
            return {x.center - anchors_[k].center,
                    rotation::logMap(x.orientation * anchors_[k].orientation.conjugate())};
        else
            return {Types::center(x) - Types::center(anchors_[k]), Vec3::Zero()};
    }

    /// The translational DOFs of a point or frame (1, 2 or 3).
    static constexpr int n = Types::spatialSize;

    const MechanicalState* state_ = nullptr;
    std::vector<Index> points_;
    std::vector<double> stiffness_, angular_;
    std::vector<typename Types::Coord> anchors_;
};

const bool registered = registerForAllStateTypes<RestShapeSpringsForceField>(
    {.tag = "RestShapeSpringsForceField", .description = "Springs pulling points back to their rest shape"});

} // namespace
} // namespace flexgraph
