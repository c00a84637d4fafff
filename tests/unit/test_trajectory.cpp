// Trajectory: interpolation between keyframes (linear, C1 cubic, minimum
// jerk, holds), rotations on SO(3), the trajectory file format (JSON and CSV
// round trips, bit for bit) and the errors for bad keyframes and bad files.

#include <cmath>
#include <filesystem>
#include <random>

#include <gtest/gtest.h>

#include "components/trajectory/KeyframeCurve.h"
#include "components/trajectory/Trajectory.h"
#include "components/trajectory/TrajectoryFile.h"
#include "framework/math/Rotation.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

namespace fs = std::filesystem;

Rigid3 pose(double x, double y, double z, const Vec3& rotationVector = Vec3::Zero()) {
    Rigid3 p;
    p.center = Vec3(x, y, z);
    p.orientation = rotation::expMap(rotationVector);
    return p;
}

/// Four Rigid3 keyframes at uneven times, with rotations about changing axes.
Keyframes rigidKeyframes() {
    return Keyframes{"left",
                     StateKind::Rigid3,
                     {0.0, 0.5, 1.5, 2.0},
                     {pose(0, 0, 0), pose(1, 0, 0, Vec3(0, 0, 0.8)), pose(1, 2, 0.5, Vec3(0.3, -0.4, 1.9)),
                      pose(0, 2, 1, Vec3(1.0, 0.2, 2.6))}};
}

double angleBetween(const Quat& a, const Quat& b) {
    return rotation::logMap(a * b.conjugate()).norm();
}

TEST(KeyframeCurve, LinearIsExactAtMidpointsAndKeyframes) {
    const Keyframes k{"", StateKind::Vec3, {0, 1, 3}, {pose(0, 0, 0), pose(2, -4, 6), pose(3, 0, 6)}};
    const KeyframeCurve c(k, Interpolation::Linear);
    EXPECT_EQ(c.evaluate(0.5).pose.center, Vec3(1, -2, 3));
    EXPECT_EQ(c.evaluate(2.0).pose.center, Vec3(2.5, -2, 6));
    EXPECT_EQ(c.evaluate(1.0).pose.center, Vec3(2, -4, 6));
    EXPECT_EQ(c.evaluate(0.5).velocity, Vec3(2, -4, 6));
    EXPECT_EQ(c.evaluate(2.0).velocity, Vec3(0.5, 2, 0));
    EXPECT_EQ(c.evaluate(2.0).acceleration, Vec3::Zero());
}

TEST(KeyframeCurve, LinearSlerpsRotationsAtConstantAngularVelocity) {
    const Keyframes k = rigidKeyframes();
    const KeyframeCurve c(k, Interpolation::Linear);
    const Quat& q1 = k.poses[1].orientation;
    const Quat& q2 = k.poses[2].orientation;
    const Vec3 theta = rotation::logMap(q2 * q1.conjugate());
    const TrajectorySample mid = c.evaluate(1.0); // halfway through [0.5, 1.5]
    EXPECT_LT(angleBetween(mid.pose.orientation, rotation::expMap(0.5 * theta) * q1), 1e-15);
    EXPECT_NEAR(angleBetween(mid.pose.orientation, q1), 0.5 * theta.norm(), 1e-14);
    EXPECT_NEAR(angleBetween(mid.pose.orientation, q2), 0.5 * theta.norm(), 1e-14);
    EXPECT_LT((mid.angularVelocity - theta / 1.0).norm(), 1e-15);
}

TEST(KeyframeCurve, HoldsBeforeTheFirstAndAfterTheLastKeyframe) {
    const Keyframes k = rigidKeyframes();
    for (Interpolation mode : {Interpolation::Linear, Interpolation::Cubic, Interpolation::MinimumJerk}) {
        const KeyframeCurve c(k, mode);
        for (double t : {-10.0, -1e-9, 0.0}) {
            const TrajectorySample s = c.evaluate(t);
            EXPECT_EQ(s.pose.center, k.poses.front().center) << interpolationName(mode);
            EXPECT_LT(angleBetween(s.pose.orientation, k.poses.front().orientation), 1e-15);
            EXPECT_EQ(s.velocity, Vec3::Zero());
            EXPECT_EQ(s.angularVelocity, Vec3::Zero());
        }
        for (double t : {2.0, 2.0 + 1e-9, 50.0}) {
            const TrajectorySample s = c.evaluate(t);
            EXPECT_EQ(s.pose.center, k.poses.back().center) << interpolationName(mode);
            EXPECT_LT(angleBetween(s.pose.orientation, k.poses.back().orientation), 1e-15);
            EXPECT_EQ(s.velocity, Vec3::Zero());
        }
    }
    const KeyframeCurve single(Keyframes{"", StateKind::Vec3, {1.0}, {pose(1, 2, 3)}}, Interpolation::Cubic);
    EXPECT_EQ(single.evaluate(0.0).pose.center, Vec3(1, 2, 3));
    EXPECT_EQ(single.evaluate(7.0).pose.center, Vec3(1, 2, 3));
}

/// The pose, velocity and angular velocity just before and just after each
/// interior keyframe agree to O(eps); and the velocity is the derivative of
/// the pose (central differences), translation and rotation.
void expectC1(const KeyframeCurve& c, double velocityTolerance) {
    const Keyframes& k = c.keyframes();
    const double e = 1e-9;
    for (std::size_t i = 0; i < k.times.size(); ++i) {
        const TrajectorySample a = c.evaluate(k.times[i] - e), b = c.evaluate(k.times[i] + e);
        EXPECT_LT((a.pose.center - b.pose.center).norm(), 1e-7) << "keyframe " << i;
        EXPECT_LT(angleBetween(a.pose.orientation, b.pose.orientation), 1e-7) << "keyframe " << i;
        EXPECT_LT((a.velocity - b.velocity).norm(), velocityTolerance) << "keyframe " << i;
        EXPECT_LT((a.angularVelocity - b.angularVelocity).norm(), velocityTolerance) << "keyframe " << i;
    }
    const double h = 1e-6;
    for (double t = 0.05; t < 2.0; t += 0.1) {
        const TrajectorySample s = c.evaluate(t), p = c.evaluate(t + h), m = c.evaluate(t - h);
        EXPECT_LT((s.velocity - (p.pose.center - m.pose.center) / (2 * h)).norm(), 1e-7) << "t = " << t;
        const Vec3 w = rotation::logMap(p.pose.orientation * m.pose.orientation.conjugate()) / (2 * h);
        EXPECT_LT((s.angularVelocity - w).norm(), 1e-7) << "t = " << t;
        EXPECT_LT((s.acceleration - (p.velocity - m.velocity) / (2 * h)).norm(), 1e-6) << "t = " << t;
        EXPECT_LT((s.angularAcceleration - (p.angularVelocity - m.angularVelocity) / (2 * h)).norm(), 1e-6)
            << "t = " << t;
    }
}

TEST(KeyframeCurve, CubicIsC1InPositionAndRotation) {
    const KeyframeCurve c(rigidKeyframes(), Interpolation::Cubic);
    expectC1(c, 1e-7);
    const Keyframes& k = c.keyframes();
    for (std::size_t i = 0; i < k.times.size(); ++i) { // passes through every keyframe
        EXPECT_LT((c.evaluate(k.times[i]).pose.center - k.poses[i].center).norm(), 1e-15);
        EXPECT_LT(angleBetween(c.evaluate(k.times[i]).pose.orientation, k.poses[i].orientation), 1e-14);
    }
    // Interior knot velocities are Bessel's: the slope of the parabola through three keyframes.
    const Vec3 d0 = (k.poses[1].center - k.poses[0].center) / 0.5, d1 = (k.poses[2].center - k.poses[1].center) / 1.0;
    EXPECT_LT((c.evaluate(0.5).velocity - (1.0 * d0 + 0.5 * d1) / 1.5).norm(), 1e-14);
    EXPECT_GT(c.evaluate(0.5).angularVelocity.norm(), 0.1); // does not stop at interior keyframes
}

TEST(KeyframeCurve, MinimumJerkStopsAtKeyframesWithZeroAcceleration) {
    const KeyframeCurve c(rigidKeyframes(), Interpolation::MinimumJerk);
    expectC1(c, 1e-12);
    const Keyframes& k = c.keyframes();
    for (std::size_t i = 0; i + 1 < k.times.size(); ++i) {
        for (double t : {k.times[i], k.times[i + 1] - 1e-12}) {
            const TrajectorySample s = c.evaluate(t);
            EXPECT_LT(s.velocity.norm(), 1e-9) << t;
            EXPECT_LT(s.angularVelocity.norm(), 1e-9) << t;
            EXPECT_LT(s.acceleration.norm(), 1e-9) << t;
        }
        // At mid-segment: s(1/2) = 1/2 and the peak speed 15/8 |dp| / h.
        const double h = k.times[i + 1] - k.times[i], mid = k.times[i] + 0.5 * h;
        const Vec3 dp = k.poses[i + 1].center - k.poses[i].center;
        EXPECT_LT((c.evaluate(mid).pose.center - (k.poses[i].center + 0.5 * dp)).norm(), 1e-15);
        EXPECT_LT((c.evaluate(mid).velocity - 15.0 / 8.0 * dp / h).norm(), 1e-13);
        EXPECT_LT(c.evaluate(mid).acceleration.norm(), 1e-12);
    }
}

TEST(KeyframeCurve, LeftJacobianRateIsItsDerivative) {
    // Across the switch from series to closed forms (|r| = 0.05) and at large angles.
    const Vec3 dr(0.3, -0.2, 0.5), v(-1, 0.4, 2);
    for (double a : {1e-3, 0.049, 0.051, 1.0, 2.8}) {
        const Vec3 r = a * Vec3(0.2, 1, -0.4).normalized();
        // Richardson-extrapolated central differences: O(e^4), and e large enough for round-off.
        const auto central = [&](double e) {
            return Vec3((leftJacobian(r + e * dr) * v - leftJacobian(r - e * dr) * v) / (2 * e));
        };
        const Vec3 fd = (4 * central(1e-3) - central(2e-3)) / 3;
        EXPECT_LT((leftJacobianRate(r, dr, v) - fd).norm(), 1e-9) << "|r| = " << a;
    }
}

TEST(KeyframeCurve, RefusesBadKeyframes) {
    const auto problem = [](std::vector<double> times, std::size_t poses) {
        return keyframeProblem(Keyframes{"", StateKind::Vec3, std::move(times), std::vector<Rigid3>(poses)});
    };
    EXPECT_NE(problem({0, 1, 1}, 3).find("times must increase: keyframe 2 at t = 1 s follows t = 1 s"),
              std::string::npos);
    EXPECT_NE(problem({0, 2, 1}, 3).find("times must increase"), std::string::npos);
    EXPECT_NE(problem({0, 1}, 3).find("2 times but 3 positions"), std::string::npos);
    EXPECT_NE(problem({}, 0).find("no keyframes"), std::string::npos);
    EXPECT_EQ(problem({0, 1}, 2), "");
    EXPECT_THROW(KeyframeCurve(Keyframes{"", StateKind::Vec3, {1, 0}, std::vector<Rigid3>(2)}, Interpolation::Linear),
                 std::invalid_argument);
}

// ---- files ----------------------------------------------------------------

/// Awkward doubles: values with no short decimal form, tiny and huge ones.
std::vector<Keyframes> awkwardHands() {
    Keyframes left = rigidKeyframes();
    left.times = {0.1, 0.30000000000000004, 1.0 / 3.0, 7.0};
    left.poses[1].center = Vec3(1.0 / 3.0, -2.0 / 7.0, 1e-310);
    Keyframes right{
        "right", StateKind::Rigid3, {0, 1e-9}, {pose(0.1, 0.2, 0.3), pose(5e20, -1.5, 3.14159, Vec3(3, 0, 0))}};
    return {left, right};
}

TEST(TrajectoryFile, JsonRoundTripIsBitExact) {
    const std::vector<Keyframes> hands = awkwardHands();
    const std::string text = formatTrajectoryJson(hands);
    const std::vector<Keyframes> back = parseTrajectoryJson(text, "plan.json");
    ASSERT_EQ(back.size(), 2u);
    EXPECT_EQ(back, hands);
    EXPECT_EQ(formatTrajectoryJson(back), text);
    EXPECT_NE(text.find("\"format\": \"flexgraph-trajectory\""), std::string::npos);
    EXPECT_NE(text.find("0.30000000000000004"), std::string::npos);

    Keyframes vec{"solo", StateKind::Vec3, {0, 1}, {pose(1, 2, 3), pose(0.1, 0.2, 0.7)}};
    EXPECT_EQ(parseTrajectoryJson(formatTrajectoryJson({vec}), "v.json"), std::vector<Keyframes>{vec});
}

TEST(TrajectoryFile, CsvRoundTripIsBitExactThroughAFile) {
    const std::string dir = test::temporaryFolder("trajectory");
    const std::vector<Keyframes> hands = awkwardHands();
    writeTrajectoryFile(dir + "/plan.csv", hands);
    EXPECT_EQ(readTrajectoryFile(dir + "/plan.csv"), hands);
    writeTrajectoryFile(dir + "/plan.json", hands);
    EXPECT_EQ(readTrajectoryFile(dir + "/plan.json"), hands);
    const std::string csv = test::readFile(dir + "/plan.csv");
    EXPECT_EQ(csv.substr(0, csv.find('\n', csv.find('\n') + 1)),
              "# flexgraph-trajectory 1\nhand,time,x,y,z,qx,qy,qz,qw");
    // Mixed templates cannot share a CSV file.
    std::vector<Keyframes> mixed = hands;
    mixed[1].kind = StateKind::Vec3;
    EXPECT_THROW(formatTrajectoryCsv(mixed), std::invalid_argument);
    EXPECT_THROW(writeTrajectoryFile(dir + "/plan.txt", hands), std::invalid_argument);
    fs::remove_all(dir);
}

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const TrajectoryFileError& e) {
        return e.what();
    }
    return "(no error)";
}

std::string csvError(const std::string& content) {
    return errorOf([&] { parseTrajectoryCsv(content, "p.csv"); });
}
std::string jsonError(const std::string& content) {
    return errorOf([&] { parseTrajectoryJson(content, "p.json"); });
}

TEST(TrajectoryFile, CsvErrorsNameTheLine) {
    const std::string header = "# comment\nhand,time,x,y,z\n";
    EXPECT_EQ(csvError(header + "l,0,0,0,0\nl,1,0,0\n"), "p.csv:4: 4 columns, expected 5 (hand,time,x,y,z)");
    EXPECT_EQ(csvError(header + "l,0,0,0,0\n\nl,0,1,1,1\n"), "p.csv:5: times of hand 'l' must increase: 0 follows 0");
    EXPECT_EQ(csvError(header + "l,0,0,x1,0\n"), "p.csv:3: column 4: 'x1' is not a finite number");
    EXPECT_EQ(csvError(header + "l,0,0,nan,0\n"), "p.csv:3: column 4: 'nan' is not a finite number");
    EXPECT_EQ(csvError(header + ",0,0,0,0\n"), "p.csv:3: the hand name is empty");
    EXPECT_EQ(csvError("time,x,y,z\n"), "p.csv:1: expected the header 'hand,time,x,y,z' (Vec3d hands) or "
                                        "'hand,time,x,y,z,qx,qy,qz,qw' (Rigid3d hands), got 'time,x,y,z'");
    EXPECT_EQ(csvError(""), "p.csv:1: no header: the file is empty");
    EXPECT_EQ(csvError(header), "p.csv:1: no keyframes after the header");
    EXPECT_EQ(csvError("hand,time,x,y,z,qx,qy,qz,qw\nr,0,0,0,0,0,0,0,2\n"),
              "p.csv:2: quaternion has norm 2; an orientation must be a unit quaternion");
    // Hands interleaved and CRLF line ends are fine.
    const auto hands = parseTrajectoryCsv("hand,time,x,y,z\r\na,0,1,2,3\r\nb,0,0,0,0\r\na,1,1,1,1\r\n", "p.csv");
    ASSERT_EQ(hands.size(), 2u);
    EXPECT_EQ(hands[0].hand, "a");
    EXPECT_EQ(hands[0].times, (std::vector<double>{0, 1}));
}

TEST(TrajectoryFile, JsonErrorsNameThePointerOrTheLine) {
    const std::string head = R"({"format": "flexgraph-trajectory", "version": 1, "hands": [)";
    EXPECT_EQ(jsonError(head + R"({"name": "l", "template": "Vec3d", "times": [0, 1], "positions": [[0,0,0]]}]})"),
              "p.json: /hands/0: 2 times but 1 positions; give one position per time");
    EXPECT_EQ(
        jsonError(head + R"({"name": "l", "template": "Vec3d", "times": [0, 0], "positions": [[0,0,0],[1,1,1]]}]})"),
        "p.json: /hands/0/times/1: times must increase: 0 follows 0");
    EXPECT_EQ(jsonError(head + R"({"name": "l", "template": "Vec3d", "times": [0], "positions": [[0,0]]}]})"),
              "p.json: /hands/0/positions/0: expected [x, y, z] for a Vec3d hand");
    EXPECT_EQ(jsonError(head + R"({"name": "l", "template": "Vec3", "times": [0], "positions": [[0,0,0]]}]})"),
              "p.json: /hands/0/template: expected \"Vec3d\" or \"Rigid3d\", got \"Vec3\"");
    EXPECT_EQ(jsonError(head + R"({"name": "l", "template": "Vec3d", "time": [0], "positions": [[0,0,0]]}]})"),
              "p.json: /hands/0/time: unknown key \"time\"; did you mean 'times'?");
    EXPECT_EQ(jsonError(head + R"({"name": "l", "template": "Vec3d", "times": ["0"], "positions": [[0,0,0]]}]})"),
              "p.json: /hands/0/times/0: expected a number, got string");
    const std::string two = R"({"name": "l", "template": "Vec3d", "times": [0], "positions": [[0,0,0]]})";
    EXPECT_EQ(jsonError(head + two + "," + two + "]}"), "p.json: /hands/1/name: another hand is named 'l'");
    EXPECT_EQ(jsonError(R"({"format": "flexgraph-trajectory", "version": 2, "hands": []})"),
              "p.json: /version: unsupported version 2; this build reads version 1");
    EXPECT_EQ(jsonError(R"({"version": 1})"), "p.json: /: missing \"format\"");
    EXPECT_EQ(jsonError(head + R"({"name": "l", "template": "Vec3d", "times": [1e400], "positions": [[0,0,0]]}]})"),
              "p.json: invalid JSON: number overflow parsing '1e400'");
    EXPECT_EQ(jsonError(head + R"({"name": " l", "template": "Vec3d", "times": [0], "positions": [[0,0,0]]}]})"),
              "p.json: /hands/0/name: the hand name ' l' has a comma, a quote, a line break or surrounding spaces");
    const std::string syntax = jsonError("{\n  \"format\": \"flexgraph-trajectory\",\n  \"version\": 1,,\n}");
    EXPECT_EQ(syntax.rfind("p.json:3:16: invalid JSON: ", 0), 0u) << syntax;
}

/// Every byte-level mutation of a valid file is either read or refused with a
/// TrajectoryFileError (never another exception); what is read writes back.
void expectRobust(const std::string& valid, bool json) {
    std::mt19937 rng(7);
    const std::string bytes = "0123456789-+.eE,[]{}\":# \n\r\t\xff"
                              "\xc3"
                              "ab";
    for (int trial = 0; trial < 3000; ++trial) {
        std::string text = valid;
        for (int edits = 1 + trial % 3; edits > 0; --edits) {
            const std::size_t at = rng() % text.size();
            switch (rng() % 3) {
            case 0:
                text[at] = bytes[rng() % bytes.size()];
                break;
            case 1:
                text.erase(at, 1 + rng() % 4);
                break;
            default:
                text.insert(at, 1, bytes[rng() % bytes.size()]);
            }
            if (text.empty())
                text = "x";
        }
        try {
            const auto hands = json ? parseTrajectoryJson(text, "m.json") : parseTrajectoryCsv(text, "m.csv");
            const std::string again = json ? formatTrajectoryJson(hands) : formatTrajectoryCsv(hands);
            EXPECT_EQ(json ? parseTrajectoryJson(again, "w.json") : parseTrajectoryCsv(again, "w.csv"), hands);
        } catch (const TrajectoryFileError&) {
        } catch (const std::exception& e) {
            ADD_FAILURE() << "trial " << trial << ": " << e.what() << "\n" << text;
            return;
        }
    }
}

TEST(TrajectoryFile, MutatedFilesAreReadOrRefusedCleanly) {
    expectRobust(formatTrajectoryJson(awkwardHands()), true);
    expectRobust(formatTrajectoryCsv(awkwardHands()), false);
}

TEST(TrajectoryFile, MissingAndUnknownFiles) {
    EXPECT_EQ(errorOf([] { readTrajectoryFile("/nonexistent/plan.json"); }),
              "/nonexistent/plan.json: cannot open the trajectory file (no such file)");
    EXPECT_EQ(errorOf([] { readTrajectoryFile("plan.yaml"); }),
              "plan.yaml: unknown trajectory file type '.yaml'; use .json or .csv");
}

// ---- the component ----------------------------------------------------------

TEST(TrajectoryComponent, InlineKeyframes) {
    auto sim = test::makeSimulation(R"(
<Node name="root">
  <Trajectory name="a" template="Vec3d" times="0 1 2" positions="0 0 0  1 2 3  1 2 5" interpolation="linear"/>
  <Trajectory name="b" template="Rigid3d" times="0 1" positions="0 0 0 0 0 0 1  0 0 1 0 0 0.7071068 0.7071068"
              interpolation="minimumJerk"/>
</Node>)");
    const auto& a = test::componentAt<Trajectory>(*sim, "/root/a");
    EXPECT_EQ(a.kind(), StateKind::Vec3);
    EXPECT_EQ(a.evaluate(1.5).pose.center, Vec3(1, 2, 4));
    const auto& b = test::componentAt<Trajectory>(*sim, "/root/b");
    EXPECT_EQ(b.kind(), StateKind::Rigid3);
    EXPECT_NEAR(angleBetween(b.evaluate(0.5).pose.orientation, Quat::Identity()), M_PI / 4, 1e-7);
}

TEST(TrajectoryComponent, SelectsAHandOfAFile) {
    const std::string dir = test::temporaryFolder("trajectory");
    writeTrajectoryFile(dir + "/plan.json", awkwardHands());
    test::writeFile(dir + "/scene.xml", R"(
<Node name="root">
  <Trajectory name="right" template="Rigid3d" filename="plan.json" hand="right" interpolation="cubic"/>
</Node>)");
    Diagnostics notices;
    Simulation sim(loadScene(dir + "/scene.xml", notices));
    sim.init();
    const auto& right = test::componentAt<Trajectory>(sim, "/root/right");
    EXPECT_EQ(right.keyframes().times, awkwardHands()[1].times);
    EXPECT_EQ(right.curve().interpolation(), Interpolation::Cubic);
    fs::remove_all(dir);
}

} // namespace
} // namespace flexgraph
