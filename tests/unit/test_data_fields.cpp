// Data fields: strict parsing and printing of every value type, rules, and
// links between fields.

#include <gtest/gtest.h>

#include "framework/core/Base.h"
#include "framework/core/Data.h"
#include "framework/core/Text.h"

namespace flexgraph {
namespace {

class Owner final : public Base {
public:
    std::string path() const override { return "/owner"; }
};

template <class T>
T parsed(const std::string& text) {
    return ValueTraits<T>::parse(text);
}

TEST(Text, NumbersAreParsedStrictly) {
    EXPECT_EQ(text::parseDouble("1.5e3"), 1500.0);
    EXPECT_EQ(text::parseDouble("+2"), 2.0);
    EXPECT_FALSE(text::parseDouble("1.0abc"));
    EXPECT_FALSE(text::parseDouble("nan"));
    EXPECT_FALSE(text::parseDouble("inf"));
    EXPECT_FALSE(text::parseDouble("1e999"));
    EXPECT_FALSE(text::parseDouble(""));
    EXPECT_FALSE(text::parseInteger("3.0", 0, 10));
    EXPECT_FALSE(text::parseInteger("11", 0, 10));
}

TEST(Text, PrintedNumbersReadBackExactly) {
    for (double v : {0.1, 1.0 / 3.0, -2.5e-300, 6.02214076e23, 26.05e-3}) {
        EXPECT_EQ(*text::parseDouble(text::formatDouble(v)), v);
    }
}

TEST(Text, ClosestNameSuggestsPlausibleNamesOnly) {
    const std::vector<std::string> names = {"totalMass", "vertexMass", "mstate"};
    EXPECT_EQ(text::closestName("totalMas", names), "totalMass");
    EXPECT_EQ(text::closestName("VertexMass", names), "vertexMass");
    EXPECT_FALSE(text::closestName("gravity", names));
}

TEST(ValueTraits, ListsOfTuples) {
    const auto v = parsed<std::vector<Vec3>>("0 0 0  1 2 3");
    ASSERT_EQ(v.size(), 2u);
    EXPECT_EQ(v[1], Vec3(1, 2, 3));
    EXPECT_THROW(parsed<std::vector<Vec3>>("0 0 0 1"), ParseError);
    EXPECT_THROW(parsed<Vec3>("1 2"), ParseError);
    EXPECT_THROW(parsed<std::vector<Edge>>("0 -1"), ParseError);
}

TEST(ValueTraits, IndexRangesAsInSofa) {
    EXPECT_EQ(parsed<std::vector<Index>>("0-3 7"), (std::vector<Index>{0, 1, 2, 3, 7}));
    EXPECT_EQ(parsed<std::vector<Index>>("10-0-5"), (std::vector<Index>{10, 5, 0}));
    EXPECT_THROW(parsed<std::vector<Index>>("0-4-0"), ParseError);
    EXPECT_THROW(parsed<std::vector<Index>>("0-4000000000"), ParseError);
    EXPECT_THROW(parsed<std::vector<Index>>("1.5"), ParseError);
}

TEST(ValueTraits, RigidFramesNeedUnitQuaternions) {
    const Rigid3 r = parsed<Rigid3>("1 2 3  0 0 0.7071068 0.7071068");
    EXPECT_NEAR(r.orientation.norm(), 1.0, 1e-15);
    EXPECT_THROW(parsed<Rigid3>("0 0 0  0 0 0 2"), ParseError);
    const auto frames = parsed<std::vector<Rigid3>>(printValue(std::vector<Rigid3>{r, Rigid3{}}));
    EXPECT_EQ(frames[0], r);
}

TEST(ValueTraits, RigidMassInSofaForm) {
    const RigidMass m = parsed<RigidMass>("2 1 [0.1 0 0,0 0.2 0,0 0 0.3]");
    EXPECT_EQ(m.mass, 2.0);
    EXPECT_EQ(m.inertia(2, 2), 0.3);
    EXPECT_EQ(parsed<RigidMass>(printValue(m)), m);
    EXPECT_THROW(parsed<RigidMass>("2 1 [0.1 1 0,0 0.2 0,0 0 0.3]"), ParseError); // not symmetric
    EXPECT_THROW(parsed<RigidMass>("-1"), ParseError);
}

TEST(Data, RulesRejectBadValues) {
    Owner o;
    Data<double> mass{&o, "mass", 1.0, "kg", rules::positive<double>()};
    EXPECT_THROW(mass.parse("-2"), ParseError);
    EXPECT_FALSE(mass.isSet());
    mass.parse("3");
    EXPECT_TRUE(mass.isSet());
    EXPECT_EQ(mass.value(), 3.0);
    Data<std::string> method{&o, "method", "amd", "ordering", rules::oneOf({"amd", "natural"})};
    try {
        method.parse("natual");
        FAIL();
    } catch (const ParseError& e) {
        EXPECT_NE(std::string(e.what()).find("did you mean 'natural'"), std::string::npos) << e.what();
    }
}

TEST(Data, LinkedFieldsFollowTheirSourceThroughChains) {
    Owner o;
    Data<std::vector<Index>> a{&o, "a", {}, ""}, b{&o, "b", {}, ""}, c{&o, "c", {}, ""};
    a.setValue({1, 2});
    b.linkTo(a);
    c.linkTo(b);
    EXPECT_EQ(c.value(), (std::vector<Index>{1, 2}));
    a.setValue({5});
    EXPECT_EQ(c.value(), (std::vector<Index>{5}));
    EXPECT_THROW(a.linkTo(c), ComponentError); // a cycle
    Data<std::vector<double>> d{&o, "d", {}, ""};
    EXPECT_THROW(d.linkTo(a), ComponentError); // different types
    c.setValue({9});                           // writing detaches c from b
    a.setValue({6});
    EXPECT_EQ(c.value(), (std::vector<Index>{9}));
}

} // namespace
} // namespace flexgraph
