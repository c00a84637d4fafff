// SphereLoader on .sph files the test writes: centres and radii, SOFA's
// transform on the centres (not the radii), comments and "nums"; and the
// located errors of bad files.

#include "support/MeshLoaderScenes.h"

namespace flexgraph {
namespace {

class SphereLoader : public test::MeshFiles {
protected:
    static const std::vector<Vec3>& centers(Simulation& sim) {
        return dynamic_cast<Data<std::vector<Vec3>>&>(*test::findByPath(sim.root(), "/loader")->findField("position"))
            .value();
    }
    static const std::vector<double>& radii(Simulation& sim) {
        return dynamic_cast<Data<std::vector<double>>&>(
                   *test::findByPath(sim.root(), "/loader")->findField("listRadius"))
            .value();
    }
};

const char* const spheres = "sph 1.0\nnums 2\n# a comment\nsphe 1 1 0 0 0.5\n#sphe 1 9 9 9 9\nsphe 1 0 2 0 0.25\n";

TEST_F(SphereLoader, ReadsCentresAndRadii) {
    auto sim = load("SphereLoader", write("two.sph", spheres));
    EXPECT_EQ(centers(*sim), (std::vector<Vec3>{{1, 0, 0}, {0, 2, 0}}));
    EXPECT_EQ(radii(*sim), (std::vector<double>{0.5, 0.25}));
}

TEST_F(SphereLoader, TransformsTheCentresOnly) {
    auto sim =
        load("SphereLoader", write("two.sph", spheres), R"(scale3d="2 2 2" rotation="0 0 90" translation="0 0 1")");
    EXPECT_LT((centers(*sim)[0] - Vec3(0, 2, 1)).norm(), 1e-12);
    EXPECT_LT((centers(*sim)[1] - Vec3(-4, 0, 1)).norm(), 1e-12);
    EXPECT_EQ(radii(*sim), (std::vector<double>{0.5, 0.25}));
}

TEST_F(SphereLoader, BadFilesGiveLocatedErrors) {
    EXPECT_LOCATED(error("SphereLoader", write("a.sph", "obj 1.0\n")), "a.sph:1:", "the first line must be 'sph 1.0'");
    EXPECT_LOCATED(error("SphereLoader", write("b.sph", "sph 1.0\nsphe 1 0 0 x 1\n")),
                   "b.sph:2:", "'x' is not a number");
    EXPECT_LOCATED(error("SphereLoader", write("c.sph", "sph 1.0\nsphe 1 0 0 0 0\n")),
                   "c.sph:2:", "radius '0' must be > 0");
    EXPECT_LOCATED(error("SphereLoader", write("d.sph", "sph 1.0\nnums 3\nsphe 1 0 0 0 1\n")),
                   "d.sph:2:", "nums declares 3 spheres but the file has 1");
    EXPECT_LOCATED(error("SphereLoader", write("e.sph", "sph 1.0\nsphe 1 0 0 0\n")),
                   "e.sph:2:", "expected 'sphe INDEX X Y Z RADIUS'");
    EXPECT_LOCATED(error("SphereLoader", write("f.sph", "sph 1.0\nball 1 0 0 0 1\n")),
                   "f.sph:2:", "unknown sphere file statement 'ball'");
}

} // namespace
} // namespace flexgraph
