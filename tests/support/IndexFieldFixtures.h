#pragma once
/// Minimal valid scenes, one (or more) per component field that holds
/// indices, for tests/cli/test_index_fields.cpp. @VALUE@ marks the index
/// the test replaces: with `validValue` the scene loads and runs; with
/// `firstInvalid` (the size of what the index names) and beyond it must be
/// refused with a located error.

#include <array>
#include <cctype>
#include <cstdint>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace flexgraph::test {

struct IndexFieldFixture {
    std::string tag, templateName, field;
    std::string variant; ///< which scene, when a field has several (e.g. the topology's consumer)
    std::string scene;
    std::string validValue;   ///< empty when no value is valid (the field is refused whatever it holds)
    std::string noValidValue; ///< then: the fragment of the error that refuses any value
    std::uint64_t firstInvalid = 0;

    /// A GoogleTest name: Tag_Template_field_variant, letters and digits only.
    std::string name() const {
        std::string n = tag + "_" + (templateName.empty() ? "any" : templateName) + "_" + field +
                        (variant.empty() ? "" : "_" + variant);
        for (char& c : n)
            if (!std::isalnum(static_cast<unsigned char>(c)))
                c = '_';
        return n;
    }
};

/// How GoogleTest prints a fixture: by its name, not its bytes.
inline void PrintTo(const IndexFieldFixture& f, std::ostream* os) {
    *os << f.name();
}

namespace fixtures {

inline std::string root(const std::string& body) {
    return "<Node name=\"root\" dt=\"0.01\">\n  <EulerImplicitSolver/> <SparseLDLSolver/>\n" + body + "</Node>\n";
}

/// Three points (or frames) with a mass: the state every index below names.
inline std::string state(const std::string& templateName, const std::string& name = "dofs") {
    if (templateName == "Rigid3d")
        return "  <MechanicalObject name=\"" + name +
               "\" template=\"Rigid3d\" position=\"0 0 0 0 0 0 1  1 0 0 0 0 0 1  2 0 0 0 0 0 1\"/>\n"
               "  <UniformMass vertexMass=\"1\"/>\n";
    if (templateName == "Rigid2d")
        return "  <MechanicalObject name=\"" + name +
               "\" template=\"Rigid2d\" position=\"0 0 0  1 0 0.5  2 0 1\"/>\n"
               "  <UniformMass vertexMass=\"1\"/>\n";
    if (templateName == "Vec1d" || templateName == "Vec2d")
        return "  <MechanicalObject name=\"" + name + "\" template=\"" + templateName + "\" position=\"" +
               (templateName == "Vec1d" ? "0  1  2" : "0 0  1 0  0 1") +
               "\"/>\n"
               "  <UniformMass vertexMass=\"1\"/>\n";
    return "  <MechanicalObject name=\"" + name +
           "\" position=\"0 0 0  1 0 0  0 1 0\"/>\n"
           "  <UniformMass vertexMass=\"1\"/>\n";
}

inline IndexFieldFixture onState(const std::string& tag, const std::string& templateName, const std::string& field,
                                 const std::string& component) {
    return {tag, templateName, field, "", root(state(templateName) + "  " + component + "\n"), "1", "", 3};
}

/// The total force of ConstantForceField's fixtures, in the template's numbers.
inline std::string unitForce(const std::string& templateName) {
    return templateName == "Rigid3d"   ? "0 0 1 0 0 0"
           : templateName == "Vec1d"   ? "1"
           : templateName == "Vec2d"   ? "0 1"
           : templateName == "Rigid2d" ? "0 1 0"
                                       : "0 0 1";
}

/// The state-indexed fields of the components registered for Vec3d and
/// Rigid3d (and, for those SOFA templates on them, Vec1d, Vec2d and Rigid2d).
inline void addStateFields(std::vector<IndexFieldFixture>& out) {
    for (const std::string t : {"Vec3d", "Rigid3d", "Vec1d", "Vec2d", "Rigid2d"}) {
        const std::string tt = " template=\"" + t + "\"";
        const bool spatial = t == "Vec3d" || t == "Rigid3d";
        const bool planarFrame = t == "Rigid2d";
        out.push_back(onState("FixedProjectiveConstraint", t, "indices",
                              "<FixedProjectiveConstraint" + tt + " indices=\"0 @VALUE@\"/>"));
        if (spatial || planarFrame) {
            const std::string flags = t == "Rigid3d" ? "1 1 1 1 1 @VALUE@" : "1 1 @VALUE@";
            out.push_back(onState("PartialFixedProjectiveConstraint", t, "indices",
                                  "<PartialFixedProjectiveConstraint" + tt + " indices=\"0 @VALUE@\"/>"));
            IndexFieldFixture directions =
                onState("PartialFixedProjectiveConstraint", t, "fixedDirections",
                        "<PartialFixedProjectiveConstraint" + tt + " fixedDirections=\"" + flags + "\"/>");
            directions.validValue = "0";
            directions.firstInvalid = 2; // flags are 0 or 1
            out.push_back(directions);
        }
        const std::string width = t == "Rigid3d" ? "0 0 0 0 0 0" : t == "Vec1d" ? "0" : t == "Vec2d" ? "0 0" : "0 0 0";
        if (!planarFrame) // no planar-frame variant
            out.push_back(onState("LinearMovementProjectiveConstraint", t, "indices",
                                  "<LinearMovementProjectiveConstraint" + tt +
                                      " indices=\"0 @VALUE@\" keyTimes=\"0 1\" "
                                      "movements=\"" +
                                      width + "  " + width + "\"/>"));
        if (spatial)
            out.push_back(
                onState("FixedPlaneProjectiveConstraint", t, "indices",
                        "<FixedPlaneProjectiveConstraint" + tt + " direction=\"0 0 1\" indices=\"0 @VALUE@\"/>"));
        out.push_back(
            onState("ConstantForceField", t, "indices",
                    "<ConstantForceField" + tt + " indices=\"@VALUE@\" totalForce=\"" + unitForce(t) + "\"/>"));
        if (planarFrame)
            continue; // the springs and hands have no planar-frame variant
        out.push_back(onState("RestShapeSpringsForceField", t, "points",
                              "<RestShapeSpringsForceField" + tt + " points=\"0 @VALUE@\" stiffness=\"10\"/>"));
        IndexFieldFixture external = onState(
            "RestShapeSpringsForceField", t, "external_points",
            "<RestShapeSpringsForceField" + tt +
                " points=\"0 1\" external_rest_shape=\"@anchors\" external_points=\"0 @VALUE@\" stiffness=\"10\"/>");
        external.scene = root(state(t) + "  <Node name=\"anchor\">\n" + state(t, "anchors") + "  </Node>\n  " +
                              "<RestShapeSpringsForceField" + tt +
                              " points=\"0 1\" external_rest_shape=\"@anchor/anchors\" external_points=\"0 @VALUE@\" "
                              "stiffness=\"10\"/>\n");
        out.push_back(external);
        if (!spatial)
            continue; // hands are 3-D
        const std::string trajectory =
            t == "Rigid3d" ? "<Trajectory name=\"path\" template=\"Rigid3d\" times=\"0 1\" positions=\"0 0 0 0 0 0 1  "
                             "0 0 1 0 0 0 1\"/>\n  "
                           : "<Trajectory name=\"path\" times=\"0 1\" positions=\"0 0 0  0 0 1\"/>\n  ";
        out.push_back(onState("HandController", t, "index",
                              trajectory + "<HandController" + tt +
                                  " trajectory=\"@path\" index=\"@VALUE@\" stiffness=\"100\"" +
                                  (t == "Rigid3d" ? " angularStiffness=\"1\"/>" : "/>")));
    }
}

/// Fields naming the points of two states: springs, grasps.
inline void addPairFields(std::vector<IndexFieldFixture>& out) {
    out.push_back(onState("SpringForceField", "Vec3d", "spring", "<SpringForceField spring=\"0 @VALUE@ 100 0.1 1\"/>"));
    out.push_back(onState("SpringForceField", "Vec3d", "springsIndices1",
                          "<SpringForceField springsIndices1=\"@VALUE@\" springsIndices2=\"0\" lengths=\"1\"/>"));
    out.push_back(onState("SpringForceField", "Vec3d", "springsIndices2",
                          "<SpringForceField springsIndices1=\"0\" springsIndices2=\"@VALUE@\" lengths=\"1\"/>"));
    const std::string hand = "  <Node name=\"hand\">\n    <MechanicalObject name=\"dofs\" position=\"0 0 0  0 0 1\"/>\n"
                             "    <FixedProjectiveConstraint indices=\"0 1\"/>\n  </Node>\n";
    for (const std::string t : {"Vec3d", "Rigid3d"}) { // the grasped object's template
        const std::string grasp = "  <GraspConstraint template=\"" + t + "\" hand=\"@hand/dofs\" ";
        out.push_back({"GraspConstraint", t, "indices", "", root(hand + state(t) + grasp + "indices=\"0 @VALUE@\"/>\n"),
                       "1", "", 3});
        out.push_back({"GraspConstraint", t, "handIndex", "",
                       root(hand + state(t) + grasp + "indices=\"0\" handIndex=\"@VALUE@\"/>\n"), "1", "", 2});
    }
}

/// Visual models, beams and obstacles.
inline void addModelFields(std::vector<IndexFieldFixture>& out) {
    // OglModel's faces index its own vertices (three here), or the state's when it has none.
    const std::string own = "  <OglModel position=\"0 0 0  1 0 0  0 1 0\" ";
    for (const char* field : {"triangles", "quads", "edges"}) {
        const std::string value = std::string(field) == "triangles" ? "0 1 @VALUE@"
                                  : std::string(field) == "quads"   ? "0 1 2 @VALUE@"
                                                                    : "0 @VALUE@";
        out.push_back({"OglModel", "Vec3d", field, "own", root(own + field + "=\"" + value + "\"/>\n"), "1", "", 3});
        out.push_back({"OglModel", "Vec3d", field, "state",
                       root(state("Vec3d") + "  <OglModel " + field + "=\"" + value + "\"/>\n"), "1", "", 3});
    }
    // vertPosIdx: the positions its three vertices show, every one from 0 to the largest (three: 0 1 2 at most).
    out.push_back({"OglModel", "Vec3d", "vertPosIdx", "",
                   root(own + "triangles=\"0 1 2\" vertPosIdx=\"0 1 @VALUE@\"/>\n"), "2", "", 3});
    out.push_back(onState("GraspPointsModel", "", "indices", "<GraspPointsModel indices=\"0 @VALUE@\"/>"));
    out.push_back(onState("HandModel", "", "handIndex", "<HandModel handIndex=\"@VALUE@\"/>"));
    out.push_back({"BeamFEMForceField", "Rigid3d", "listSegment", "",
                   root(state("Rigid3d") + "  <MeshTopology name=\"topology\" lines=\"0 1  1 2\"/>\n"
                                           "  <BeamFEMForceField youngModulus=\"4.1e6\" radius=\"0.01\" "
                                           "listSegment=\"0 @VALUE@\"/>\n"),
                   "1", "", 2});
    out.push_back({"MeshObstacle", "", "triangles", "",
                   root("  <MeshObstacle name=\"mesh\" position=\"0 0 0  1 0 0  0 1 0\" triangles=\"0 1 @VALUE@\"/>\n"),
                   "2", "", 3});
    out.push_back({"RegularGridTopology", "", "n", "",
                   root("  <RegularGridTopology n=\"@VALUE@ 2 2\" min=\"0 0 0\" max=\"1 1 1\"/>\n"), "2", "",
                   2'500'001}); // past the 10-million-node guard with 2 x 2 nodes across
    // SparseGridTopology: the unit cube's surface, as triangles or as quads.
    const std::string cubePoints = "position=\"0 0 0  1 0 0  1 1 0  0 1 0  0 0 1  1 0 1  1 1 1  0 1 1\"";
    const std::string cubeTriangles =
        "triangles=\"0 3 2  0 2 1  4 5 6  4 6 7  0 1 5  0 5 4  3 7 6  3 6 2  0 4 7  0 7 3  1 2 6  1 6 5\"";
    out.push_back({"SparseGridTopology", "", "n", "",
                   root("  <SparseGridTopology n=\"@VALUE@ 2 2\" " + cubePoints + " " + cubeTriangles + "/>\n"), "2",
                   "", 2'500'001});
    out.push_back({"SparseGridTopology", "", "triangles", "",
                   root("  <SparseGridTopology n=\"3 3 3\" " + cubePoints +
                        " triangles=\"0 3 2  0 2 1  4 5 6  4 6 7  0 1 5  0 5 4  3 7 6  3 6 2  0 4 7  0 7 3  1 2 6  1 6 "
                        "@VALUE@\"/>\n"),
                   "5", "", 8});
    out.push_back({"SparseGridTopology", "", "quads", "",
                   root("  <SparseGridTopology n=\"3 3 3\" " + cubePoints +
                        " quads=\"0 3 2 1  4 5 6 7  0 1 5 4  3 7 6 2  0 4 7 3  1 2 6 @VALUE@\"/>\n"),
                   "5", "", 8});
    // SparseGridMultipleTopology: its regions come from files; triangles and quads are refused as inputs.
    const std::string regions = "finestConnectivity=\"false\" fileTopologies=\"" + std::string(FLEXGRAPH_SOURCE_DIR) +
                                "/tests/data/meshes/closed_cube.obj\" stiffnessCoefs=\"1\" massCoefs=\"1\"";
    out.push_back({"SparseGridMultipleTopology", "", "n", "",
                   root("  <SparseGridMultipleTopology n=\"@VALUE@ 2 2\" " + regions + "/>\n"), "2", "", 2'500'001});
    for (const auto& [field, elements] : {std::pair{"triangles", "0 1 @VALUE@"}, std::pair{"quads", "0 1 2 @VALUE@"}})
        out.push_back(
            {"SparseGridMultipleTopology", "", field, "",
             root("  <SparseGridMultipleTopology n=\"3 3 3\" " + regions + " " + field + "=\"" + elements + "\"/>\n"),
             "", "is not an input here", 3});
}

/// An element list with @VALUE@ as its last index, and the points it needs.
struct ElementField {
    const char* field;
    const char* elements;
    int level; ///< TopologyContainer's Level that may hold it
};
inline const std::array<ElementField, 5> elementFields = {{{"edges", "0 @VALUE@", 1},
                                                           {"triangles", "0 1 @VALUE@", 2},
                                                           {"quads", "0 1 2 @VALUE@", 3},
                                                           {"tetrahedra", "0 1 2 @VALUE@", 4},
                                                           {"hexahedra", "0 1 2 3 4 5 6 @VALUE@", 5}}};

/// Eight points, the corners of a unit cube.
inline const char* cube = "0 0 0  1 0 0  1 1 0  0 1 0  0 0 1  1 0 1  1 1 1  0 1 1";

/// Topologies with their points: the topology checks the indices itself.
inline void addTopologyFields(std::vector<IndexFieldFixture>& out) {
    const std::array<const char*, 6> containers = {"PointSetTopologyContainer",       "EdgeSetTopologyContainer",
                                                   "TriangleSetTopologyContainer",    "QuadSetTopologyContainer",
                                                   "TetrahedronSetTopologyContainer", "HexahedronSetTopologyContainer"};
    for (const ElementField& e : elementFields) {
        const std::string attributes = std::string(" position=\"") + cube + "\" " + e.field + "=\"" + e.elements + "\"";
        out.push_back({"MeshTopology", "", e.field, "", root("  <MeshTopology" + attributes + "/>\n"), "7", "", 8});
        for (int level = 0; level < static_cast<int>(containers.size()); ++level) {
            IndexFieldFixture f{containers[level],
                                "",
                                e.field,
                                "",
                                root("  <" + std::string(containers[level]) + attributes + "/>\n"),
                                "7",
                                "",
                                8};
            if (level < e.level) {
                f.validValue.clear();
                f.noValidValue = std::string("cannot hold ") + e.field;
            }
            out.push_back(f);
        }
    }
}

/// Topologies without points: the component that uses the elements checks them against its state.
inline void addTopologyConsumers(std::vector<IndexFieldFixture>& out) {
    const std::string points = std::string("  <MechanicalObject name=\"dofs\" position=\"") + cube + "\"/>\n";
    const std::string mass = "  <UniformMass vertexMass=\"1\"/>\n";
    const auto add = [&](const char* field, const char* variant, const std::string& body, const char* valid) {
        out.push_back({"MeshTopology", "", field, variant, root(body), valid, "", 8});
    };
    add("edges", "springs",
        points + mass + "  <MeshTopology edges=\"0 @VALUE@\"/>\n  <MeshSpringForceField linesStiffness=\"10\"/>\n",
        "7");
    add("edges", "contact",
        points + mass +
            "  <CylinderObstacle name=\"cylinder\" radius=\"0.025\" height=\"0.1\" center=\"5 5 5\"/>\n"
            "  <MeshTopology edges=\"0 @VALUE@\"/>\n"
            "  <ObstacleContactForceField obstacles=\"@cylinder\" contactRadius=\"1e-3\" stiffness=\"1e4\" "
            "samplesPerEdge=\"2\"/>\n",
        "7");
    add("edges", "diagonalMass",
        points + "  <MeshTopology edges=\"0 @VALUE@\"/>\n  <DiagonalMass massDensity=\"1\"/>\n", "7");
    add("triangles", "diagonalMass",
        points + "  <MeshTopology triangles=\"0 1 @VALUE@\"/>\n  <DiagonalMass massDensity=\"1\"/>\n", "7");
    add("triangles", "oglModel", points + mass + "  <MeshTopology triangles=\"0 1 @VALUE@\"/>\n  <OglModel/>\n", "7");
    add("tetrahedra", "fem",
        points + mass +
            "  <MeshTopology tetrahedra=\"0 1 3 @VALUE@\"/>\n"
            "  <TetrahedronHyperelasticityFEMForceField materialName=\"NeoHookean\" ParameterSet=\"1000 10000\"/>\n",
        "4");
    add("tetrahedra", "meshMatrixMass",
        points + "  <MeshTopology tetrahedra=\"0 1 3 @VALUE@\"/>\n  <MeshMatrixMass massDensity=\"1\"/>\n", "4");
    add("tetrahedra", "diagonalMass",
        points + "  <MeshTopology tetrahedra=\"0 1 3 @VALUE@\"/>\n  <DiagonalMass massDensity=\"1\"/>\n", "4");
    add("hexahedra", "boxRoi",
        points + mass +
            "  <MeshTopology hexahedra=\"0 1 2 3 4 5 6 @VALUE@\"/>\n"
            "  <BoxROI box=\"-1 -1 -1 2 2 2\"/>\n",
        "7");
    add("edges", "beam",
        "  <MechanicalObject name=\"frames\" template=\"Rigid3d\" position=\"0 0 0 0 0 0 1  1 0 0 0 0 0 1  2 0 0 0 0 0 "
        "1\"/>\n  <UniformMass vertexMass=\"1\"/>\n  <MeshTopology lines=\"0 @VALUE@\"/>\n"
        "  <BeamFEMForceField youngModulus=\"4.1e6\" radius=\"0.01\"/>\n",
        "1");
    out.back().firstInvalid = 3;
    add("edges", "beamTube",
        "  <MechanicalObject name=\"frames\" template=\"Rigid3d\" position=\"0 0 0 0 0 0 1  1 0 0 0 0 0 1  2 0 0 0 0 0 "
        "1\"/>\n  <UniformMass vertexMass=\"1\"/>\n  <MeshTopology lines=\"0 @VALUE@\"/>\n"
        "  <BeamTubeModel radius=\"0.01\"/>\n",
        "1");
    out.back().firstInvalid = 3;
}

/// MeshTopology's prisms and pyramids (components/topology/SolidCells.h):
/// checked by the topology against its points, and by the element-FEM
/// components against their state.
inline void addSolidCellFields(std::vector<IndexFieldFixture>& out) {
    const std::string points = std::string("  <MechanicalObject name=\"dofs\" position=\"") + cube + "\"/>\n";
    const std::vector<std::pair<std::string, std::string>> cells = {{"prisms", "0 1 3 4 5 @VALUE@"},
                                                                    {"pyramids", "0 1 2 3 @VALUE@"}};
    for (const auto& [field, elements] : cells) {
        out.push_back(
            {"MeshTopology", "", field, "",
             root("  <MeshTopology position=\"" + std::string(cube) + "\" " + field + "=\"" + elements + "\"/>\n"), "7",
             "", 8});
        const std::string kind = field == "prisms" ? "Prism" : "Pyramid";
        out.push_back({"MeshTopology", "", field, "elementFem",
                       root(points + "  <MeshTopology " + field + "=\"" + elements +
                            "\"/>\n  <NodalMassDensity property=\"1000\"/>\n  <FEMMass template=\"Vec3," + kind +
                            "\"/>\n  <CorotationalFEMForceField template=\"Vec3," + kind +
                            "\" youngModulus=\"1e5\" poissonRatio=\"0.3\"/>\n"),
                       "7", "", 8});
    }
}

/// BoxROI's element inputs, against the eight points it tests.
inline void addBoxRoiFields(std::vector<IndexFieldFixture>& out) {
    const std::vector<std::pair<std::string, std::string>> kinds = {{"edges", "0"},
                                                                    {"triangles", "0 1"},
                                                                    {"quads", "0 1 2"},
                                                                    {"tetrahedra", "0 1 2"},
                                                                    {"hexahedra", "0 1 2 3 4 5 6"}};
    for (const auto& [field, before] : kinds)
        out.push_back({"BoxROI", "Vec3d", field, "",
                       root(state("Vec3d") +
                            "  <BoxROI box=\"-1 -1 -1 2 2 2\" position=\"0 0 0  1 0 0  0 1 0  1 1 0  "
                            "0 0 1  1 0 1  0 1 1  1 1 1\" " +
                            field + "=\"" + before + " @VALUE@\"/>\n"),
                       "7", "", 8});
}

/// The mappings' selections, in a child node of the three-point state.
inline void addMappingFields(std::vector<IndexFieldFixture>& out) {
    out.push_back({"SubsetMapping", "Vec3d,Vec3d", "indices", "",
                   root(state("Vec3d") + "  <Node name=\"mapped\">\n    <MechanicalObject/>\n"
                                         "    <SubsetMapping indices=\"0 @VALUE@\"/>\n  </Node>\n"),
                   "1", "", 3});
    out.push_back({"RigidMapping", "Rigid3d,Vec3d", "rigidIndexPerPoint", "",
                   root(state("Rigid3d") + "  <Node name=\"mapped\">\n"
                                           "    <MechanicalObject position=\"0 1 0  1 1 0\"/>\n"
                                           "    <RigidMapping rigidIndexPerPoint=\"0 @VALUE@\"/>\n  </Node>\n"),
                   "1", "", 3});
    // indexPairs alternates an input (of the two listed) and a point of it (of three).
    const std::string twoInputs = state("Vec3d", "a") + state("Vec3d", "b").replace(0, 0, "  <Node name=\"b\">\n") +
                                  "  </Node>\n  <Node name=\"joined\">\n    <MechanicalObject/>\n";
    out.push_back({"SubsetMultiMapping", "Vec3d,Vec3d", "indexPairs", "point",
                   root(twoInputs + "    <SubsetMultiMapping input=\"@../a @../b\" indexPairs=\"0 2  1 @VALUE@\"/>\n"
                                    "  </Node>\n"),
                   "1", "", 3});
    out.push_back({"SubsetMultiMapping", "Vec3d,Vec3d", "indexPairs", "input",
                   root(twoInputs + "    <SubsetMultiMapping input=\"@../a @../b\" indexPairs=\"0 2  @VALUE@ 0\"/>\n"
                                    "  </Node>\n"),
                   "1", "", 2});
}

/// The pressure loads' element lists, on the cube's points: four triangles and two quads.
inline void addPressureFields(std::vector<IndexFieldFixture>& out) {
    const std::string body =
        std::string("  <MechanicalObject name=\"dofs\" position=\"") + cube +
        "\"/>\n  <UniformMass vertexMass=\"1\"/>\n"
        "  <MeshTopology triangles=\"0 1 2  0 2 3  4 5 6  4 6 7\" quads=\"0 1 2 3  4 5 6 7\"/>\n  ";
    out.push_back({"SurfacePressureForceField", "Vec3d", "triangleIndices", "",
                   root(body + "<SurfacePressureForceField pressure=\"1\" coneApex=\"0 0 0\" "
                               "triangleIndices=\"0 @VALUE@\"/>\n"),
                   "3", "", 4});
    out.push_back({"SurfacePressureForceField", "Vec3d", "quadIndices", "",
                   root(body + "<SurfacePressureForceField pressure=\"1\" coneApex=\"0 0 0\" "
                               "triangleIndices=\"0\" quadIndices=\"@VALUE@\"/>\n"),
                   "1", "", 2});
    out.push_back({"TrianglePressureForceField", "Vec3d", "triangleList", "",
                   root(body + "<TrianglePressureForceField pressure=\"0 0 1\" triangleList=\"0 @VALUE@\"/>\n"), "3",
                   "", 4});
    out.push_back({"QuadPressureForceField", "Vec3d", "quadList", "",
                   root(body + "<QuadPressureForceField pressure=\"0 0 1\" quadList=\"@VALUE@\"/>\n"), "1", "", 2});
    // The topology's corners, which each load checks against its state.
    const std::string points = std::string("  <MechanicalObject name=\"dofs\" position=\"") + cube +
                               "\"/>\n  <UniformMass vertexMass=\"1\"/>\n";
    out.push_back({"MeshTopology", "", "triangles", "surfacePressure",
                   root(points + "  <MeshTopology triangles=\"0 1 @VALUE@\"/>\n"
                                 "  <SurfacePressureForceField pressure=\"1\" coneApex=\"0 0 0\"/>\n"),
                   "7", "", 8});
    out.push_back({"MeshTopology", "", "triangles", "trianglePressure",
                   root(points + "  <MeshTopology triangles=\"0 1 @VALUE@\"/>\n"
                                 "  <TrianglePressureForceField pressure=\"0 0 1\" triangleList=\"0\"/>\n"),
                   "7", "", 8});
    out.push_back({"MeshTopology", "", "quads", "quadPressure",
                   root(points + "  <MeshTopology quads=\"0 1 2 @VALUE@\"/>\n"
                                 "  <QuadPressureForceField pressure=\"0 0 1\" quadList=\"0\"/>\n"),
                   "3", "", 8});
}

/// SOFA's Lagrangian constraints (FreeMotionAnimationLoop): the state, its
/// correction and a second state (a fixed anchor) for the pair constraints.
inline std::string lagrangianRoot(const std::string& body) {
    return "<Node name=\"root\" dt=\"0.01\" gravity=\"0 0 0\">\n  <FreeMotionAnimationLoop/> "
           "<BlockGaussSeidelConstraintSolver/>\n  <EulerImplicitSolver/> <SparseLDLSolver/> "
           "<LinearSolverConstraintCorrection/>\n" +
           body + "</Node>\n";
}

inline void addLagrangianFields(std::vector<IndexFieldFixture>& out) {
    for (const std::string t : {"Vec3d", "Rigid3d", "Vec1d", "Vec2d"}) {
        out.push_back(
            {"FixedLagrangianConstraint", t, "indices", "",
             lagrangianRoot(state(t) + "  <FixedLagrangianConstraint template=\"" + t + "\" indices=\"0 @VALUE@\"/>\n"),
             "1", "", 3});
        if (t != "Vec3d" && t != "Rigid3d")
            continue;
        const std::string anchor = "  <Node name=\"anchor\">\n" + state(t, "anchors") + "  </Node>\n";
        for (const auto& [field, other] :
             {std::pair<std::string, std::string>{"first_point", "second_point"}, {"second_point", "first_point"}}) {
            const std::string onAnchor = field == "first_point" ? "0 @VALUE@" : "0 1";
            const std::string onDofs = field == "first_point" ? "0 1" : "0 @VALUE@";
            out.push_back({"BilateralLagrangianConstraint", t, field, "",
                           lagrangianRoot(state(t) + anchor + "  <BilateralLagrangianConstraint template=\"" + t +
                                          "\" object1=\"@anchor/anchors\" object2=\"@dofs\" first_point=\"" + onAnchor +
                                          "\" second_point=\"" + onDofs + "\"/>\n"),
                           "1", "", 3});
        }
    }
    const std::string segment = "  <Node name=\"segment\">\n" + state("Vec3d", "ends") + "  </Node>\n";
    for (const std::string field : {"sliding_point", "axis_1", "axis_2"}) {
        const std::string point = field == "sliding_point" ? "@VALUE@" : "0";
        const std::string a = field == "axis_1" ? "@VALUE@" : "0";
        const std::string b = field == "axis_2" ? "@VALUE@" : "2";
        IndexFieldFixture f{"SlidingLagrangianConstraint",
                            "Vec3d",
                            field,
                            "",
                            lagrangianRoot(state("Vec3d") + segment +
                                           "  <SlidingLagrangianConstraint object1=\"@dofs\" object2=\"@segment/ends\" "
                                           "sliding_point=\"" +
                                           point + "\" axis_1=\"" + a + "\" axis_2=\"" + b + "\"/>\n"),
                            "1",
                            "",
                            3};
        out.push_back(f);
    }
}

} // namespace fixtures

inline const std::vector<IndexFieldFixture>& indexFieldFixtures() {
    static const std::vector<IndexFieldFixture> all = [] {
        std::vector<IndexFieldFixture> out;
        fixtures::addStateFields(out);
        fixtures::addPairFields(out);
        fixtures::addModelFields(out);
        fixtures::addTopologyFields(out);
        fixtures::addTopologyConsumers(out);
        fixtures::addSolidCellFields(out);
        fixtures::addMappingFields(out);
        fixtures::addBoxRoiFields(out);
        fixtures::addPressureFields(out);
        fixtures::addLagrangianFields(out);
        return out;
    }();
    return all;
}

} // namespace flexgraph::test
