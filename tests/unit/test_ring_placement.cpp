// RingPlacementCriterion on hand-made final configurations: the verdict and
// margins in summary.json against values computed by hand.

#include <cmath>
#include <numbers>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "framework/io/RunSummary.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

constexpr double ringRadius = 0.026, crossSection = 0.00155;

/// A 12-node ring of the given centre, optionally with node 0 lifted.
std::string scene(const Vec3& centre, double liftNode0 = 0) {
    std::ostringstream s;
    s.precision(17);
    s << R"(<Node name="root" gravity="0 0 0">
  <MechanicalObject name="ring" position=")";
    for (int i = 0; i < 12; ++i) {
        const double a = 2 * std::numbers::pi * i / 12;
        s << centre.x() + ringRadius * std::cos(a) << ' ' << centre.y() + ringRadius * std::sin(a) << ' '
          << centre.z() + (i == 0 ? liftNode0 : 0.0) << "  ";
    }
    s << R"("/>
  <RingPlacementCriterion name="seated" cylinderCenter="0 0 0" cylinderAxis="0 0 1" cylinderHeight="0.04"
                          cylinderRadius="0.025" crossSectionRadius="0.00155"/>
</Node>)";
    return s.str();
}

nlohmann::json summary(const std::string& xml) {
    auto sim = test::makeSimulation(xml);
    return nlohmann::json::parse(runSummaryJson(*sim, {"test.xml", 0.0}));
}

TEST(RingPlacement, RingAroundTheSideIsSeatedWithItsMargins) {
    const auto j = summary(scene(Vec3(0, 0, 0.005)));
    ASSERT_TRUE(j.contains("success"));
    EXPECT_TRUE(j["success"].get<bool>());
    const auto& r = j["results"]["/root/seated"];
    EXPECT_NEAR(r["belowTopMargin"].get<double>(), 0.02 - 0.005 - crossSection, 1e-15);
    EXPECT_NEAR(r["windingNumber"].get<double>(), 1.0, 1e-12);
    EXPECT_NEAR(r["radialClearance"].get<double>(), ringRadius - 0.025, 1e-15);
    EXPECT_NEAR(r["aboveBottomMargin"].get<double>(), 0.005 + 0.02, 1e-15);
}

TEST(RingPlacement, ARingThatSlidOffTheBottomFails) {
    // Around the axis and far below the top face, but 1 cm under the bottom face.
    const auto j = summary(scene(Vec3(0, 0, -0.03)));
    EXPECT_FALSE(j["success"].get<bool>());
    const auto& r = j["results"]["/root/seated"];
    EXPECT_NEAR(r["windingNumber"].get<double>(), 1.0, 1e-12);
    EXPECT_GT(r["belowTopMargin"].get<double>(), 0.0);
    EXPECT_NEAR(r["aboveBottomMargin"].get<double>(), -0.01, 1e-15);
}

TEST(RingPlacement, ANodeOnTheTopFaceFails) {
    // Node 0 rests on the top face (centre line at top + r): it is 2 r short of the required depth r.
    const auto j = summary(scene(Vec3(0, 0, 0.005), 0.015 + crossSection));
    EXPECT_FALSE(j["success"].get<bool>());
    EXPECT_NEAR(j["results"]["/root/seated"]["belowTopMargin"].get<double>(), -2 * crossSection, 1e-15);
}

TEST(RingPlacement, ARingBesideTheCylinderDoesNotEncircleIt) {
    const auto j = summary(scene(Vec3(0.06, 0, 0.0)));
    EXPECT_FALSE(j["success"].get<bool>());
    EXPECT_NEAR(j["results"]["/root/seated"]["windingNumber"].get<double>(), 0.0, 1e-12);
}

TEST(RingPlacement, MissingCylinderSizeIsAnError) {
    std::string xml = scene(Vec3::Zero());
    xml.replace(xml.find("cylinderHeight=\"0.04\""), 21, "");
    EXPECT_THROW(test::makeSimulation(xml), SceneError);
}

} // namespace
} // namespace flexgraph
