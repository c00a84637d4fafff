/// RingGenerator: the rest geometry of a ring-shaped beam (the paper's O-ring,
/// Section III): nbNodes Rigid3 frames on a circle of centre-line radius
/// `radius` (m) around `center`, in the plane normal to `axis`, and the lines
/// joining consecutive frames (plus the closing line of a closed ring).
///
/// Frame i sits at angle t_i from `startDirection`, turning counter-clockwise
/// about `axis`: t_i = 2 pi i / N for a closed ring, arcAngle i / (N - 1) for
/// an open arc (both ends included). Its local x axis is the tangent (the
/// direction of increasing angle, as SOFA's beams expect), local y points to
/// the centre, local z is the ring's axis. Scenes read the outputs by links:
///     <MechanicalObject template="Rigid3d" position="@ring.position"/>
///     <MeshTopology lines="@ring.lines"/>

#include <cmath>
#include <numbers>

#include "components/engine/AxisBasis.h"
#include "framework/core/ObjectFactory.h"
#include "framework/math/Types.h"

namespace flexgraph {

namespace {

class RingGenerator final : public Component {
public:
    Data<Vec3> d_center{this, "center", Vec3::Zero(), "centre of the ring (m)"};
    Data<Vec3> d_axis{this, "axis", Vec3(0, 0, 1), "normal of the ring's plane (any length but zero)"};
    Data<double> d_radius{this, "radius", 0.0, "radius of the centre line (m); required", rules::positive<double>()};
    Data<int> d_nbNodes{this, "nbNodes", 0, "number of frames; required, >= 3 for a closed ring, >= 2 for an arc",
                        rules::inRange(2, 10'000'000)};
    Data<double> d_arcAngle{this,
                            "arcAngle",
                            360.0,
                            "angle spanned (degrees), in (0, 360]; an open arc includes both end frames",
                            {"in (0, 360]", [](const double& a) {
                                 return a > 0 && a <= 360 ? std::string() : std::string("must be in (0, 360]");
                             }}};
    Data<bool> d_closed{this, "closed", true,
                        "closed ring (a line joins the last frame to the first); default: true when arcAngle is "
                        "360, else false"};
    Data<Vec3> d_startDirection{this, "startDirection", Vec3::Zero(),
                                "direction from the centre to frame 0, projected on the ring's plane; default: "
                                "the world axis least aligned with `axis`"};

    Data<std::vector<Rigid3>> d_position{
        this, "position", {}, "the frames (x y z qx qy qz qw)", {}, BaseData::Kind::Output};
    Data<std::vector<Edge>> d_lines{
        this, "lines", {}, "the lines joining consecutive frames", {}, BaseData::Kind::Output};

    void init(InitContext&) override {
        if (!d_radius.isSet())
            throw ComponentError("radius is not set: give the centre-line radius (m)");
        if (!d_nbNodes.isSet())
            throw ComponentError("nbNodes is not set: give the number of frames");
        const double arc = d_arcAngle.value();
        const bool closed = d_closed.isSet() ? d_closed.value() : arc == 360.0;
        if (closed && arc != 360.0)
            throw ComponentError("a closed ring spans 360 degrees, but arcAngle is " + printValue(arc) +
                                 "; set closed=\"false\" for an arc");
        const int n = d_nbNodes.value();
        if (closed && n < 3)
            throw ComponentError("a closed ring needs at least 3 frames, got " + std::to_string(n));
        const auto [normal, start] = planeAxes();
        const double step = closed ? 2 * std::numbers::pi / n : arc * std::numbers::pi / 180 / (n - 1);
        std::vector<Rigid3> frames(n);
        for (int i = 0; i < n; ++i) {
            const double t = step * i;
            const Vec3 radial = std::cos(t) * start + std::sin(t) * normal.cross(start);
            Mat3 r;
            r << normal.cross(radial), -radial, normal; // columns: tangent, inward, axis
            frames[i].center = d_center.value() + d_radius.value() * radial;
            frames[i].orientation = Quat(r).normalized();
        }
        std::vector<Edge> lines;
        for (int i = 0; i + 1 < n; ++i)
            lines.push_back({static_cast<Index>(i), static_cast<Index>(i + 1)});
        if (closed)
            lines.push_back({static_cast<Index>(n - 1), 0});
        d_position.setValue(std::move(frames));
        d_lines.setValue(std::move(lines));
    }

private:
    /// The unit normal and the unit direction of frame 0 in the ring's plane.
    std::pair<Vec3, Vec3> planeAxes() const {
        return axisBasis(d_axis.value(), d_startDirection.value(), d_startDirection.isSet(),
                         "the normal of the ring's plane");
    }
};

const bool registered = registerComponent<RingGenerator>(
    {.tag = "RingGenerator",
     .description = "Rigid3 frames and lines of a closed ring or an open arc (a ring-shaped beam's rest shape)"});

} // namespace
} // namespace flexgraph
