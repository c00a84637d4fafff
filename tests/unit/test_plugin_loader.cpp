// The plugin loader (framework/plugin/PluginLoader.h) and RequiredPlugin with
// the test plugins of tests/plugins/: the search order, and each error a
// plugin can cause, with its message; a failed load leaves the factory as it was.

#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "framework/core/ObjectFactory.h"
#include "framework/io/SceneLoader.h"
#include "framework/plugin/Plugin.h"
#include "framework/plugin/PluginLoader.h"
#include "framework/simulation/Simulation.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

namespace fs = std::filesystem;

std::string testPlugin(const std::string& name) {
    return std::string(FLEXGRAPH_TEST_PLUGIN_DIR) + "/lib" + name + ".so";
}

/// Trusts scenes' own libraries (--allow-scene-plugins) while it lives.
struct TrustScenePlugins {
    TrustScenePlugins() { setScenePluginsAllowed(true); }
    TrustScenePlugins(const TrustScenePlugins&) = delete;
    TrustScenePlugins& operator=(const TrustScenePlugins&) = delete;
    ~TrustScenePlugins() { setScenePluginsAllowed(false); }
};

/// Writes a scene requiring `plugin` into `folder` and loads it; returns the error text ("" if it loaded).
std::string loadRequiring(const std::string& folder, const std::string& plugin, const std::string& body = "") {
    const std::string scene = folder + "/scene.xml";
    test::writeFile(scene,
                    "<Node name=\"root\">\n  <RequiredPlugin pluginName=\"" + plugin + "\"/>\n" + body + "</Node>\n");
    try {
        Diagnostics notices;
        loadScene(scene, notices);
        return "";
    } catch (const SceneError& e) {
        std::string text;
        for (const Diagnostic& d : e.diagnostics())
            text += d.format() + "\n";
        return text;
    }
}

/// Loads a broken plugin by path and expects `fragment` in the error, with the factory unchanged.
void expectRefused(const std::string& name, const std::string& fragment) {
    const TrustScenePlugins trust; // the broken plugins are named by path
    const std::size_t before = ObjectFactory::instance().entryCount();
    const std::string folder = test::temporaryFolder("plugin_" + name);
    const std::string error = loadRequiring(folder, testPlugin(name));
    EXPECT_NE(error.find(fragment), std::string::npos) << error;
    EXPECT_NE(error.find("scene.xml:2"), std::string::npos) << "the error names file:line: " << error;
    EXPECT_EQ(ObjectFactory::instance().entryCount(), before) << "a refused plugin leaves no registration";
    EXPECT_TRUE(ObjectFactory::instance().variants("TwinForceField").empty() ||
                ObjectFactory::instance().variants("TwinForceField").front()->info.origin == "TwinA");
    // Asking again gives the same answer, not a half-loaded plugin.
    EXPECT_EQ(loadRequiring(folder, testPlugin(name)), error);
}

TEST(PluginLoader, NotFoundNamesEveryPathSearched) {
    const TrustScenePlugins trust; // the scene's folder is searched too
    const std::string folder = test::temporaryFolder("plugin_not_found");
    ::setenv("FLEXGRAPH_PLUGIN_PATH", "/nonexistent/one:/nonexistent/two", 1);
    const std::string error = loadRequiring(folder, "NoSuchPlugin");
    ::unsetenv("FLEXGRAPH_PLUGIN_PATH");
    EXPECT_NE(error.find("plugin 'NoSuchPlugin' not found"), std::string::npos) << error;
    const std::vector<std::string> expected{
        folder + "/libNoSuchPlugin.so", folder + "/NoSuchPlugin.so", "/nonexistent/one/libNoSuchPlugin.so",
        "/nonexistent/two/libNoSuchPlugin.so", installedPluginFolder() + "/libNoSuchPlugin.so"};
    std::size_t at = 0;
    for (const std::string& path : expected) {
        const std::size_t found = error.find(path);
        ASSERT_NE(found, std::string::npos) << path << " missing in: " << error;
        EXPECT_GT(found, at) << "search order: " << path;
        at = found;
    }
}

TEST(PluginLoader, MissingEntryPoint) {
    expectRefused("no_entry", "has no entry point 'flexgraph_plugin_entry'");
}

TEST(PluginLoader, AbiMismatch) {
    expectRefused("bad_abi", "was built for plugin ABI " + std::to_string(pluginAbiVersion + 1) +
                                 ", this flexgraph " FLEXGRAPH_VERSION " has ABI " + std::to_string(pluginAbiVersion));
}

TEST(PluginLoader, FrameworkVersionMismatch) {
    expectRefused("bad_version",
                  "was built against flexgraph 7.0.0, which this flexgraph " FLEXGRAPH_VERSION " cannot run");
}

TEST(PluginLoader, InitFailure) {
    expectRefused("init_fails", "failed to initialise: the test plugin's licence file is missing");
}

TEST(PluginLoader, TagOfABuiltinComponent) {
    expectRefused("builtin_clash", "component 'UniformMass<Vec3d>' from plugin " +
                                       fs::canonical(testPlugin("builtin_clash")).string() +
                                       " is already registered by flexgraph");
}

TEST(PluginLoader, TwoPluginsRegisteringOneTag) {
    const TrustScenePlugins trust;
    const std::string folder = test::temporaryFolder("plugin_twins");
    EXPECT_EQ(loadRequiring(folder, testPlugin("twin_a")), "");
    expectRefused("twin_b", "component 'TwinForceField<Vec3d>' from plugin " +
                                fs::canonical(testPlugin("twin_b")).string() + " is already registered by TwinA");
}

// A scene is untrusted: by default its own folder is not searched, a library
// path is refused before anything is opened, and the error says why.
TEST(PluginLoader, SceneLibrariesAreNotLoadedByDefault) {
    const std::string sceneFolder = test::temporaryFolder("plugin_untrusted");
    fs::copy_file(testPlugin("twin_a"), sceneFolder + "/libTwin.so");
    std::string error = loadRequiring(sceneFolder, "Twin");
    EXPECT_NE(error.find("plugin 'Twin' not found"), std::string::npos) << error;
    EXPECT_NE(error.find(sceneFolder + "/libTwin.so is beside the scene but not searched"), std::string::npos) << error;
    EXPECT_EQ(error.find("searched:\n    " + sceneFolder), std::string::npos) << error;
    for (const std::string& path : {std::string("./libTwin.so"), std::string("../x.so"), sceneFolder + "/libTwin.so"}) {
        error = loadRequiring(sceneFolder, path);
        EXPECT_NE(error.find("'" + path + "' is a library path: a scene names plugins by name only"), std::string::npos)
            << error;
        EXPECT_NE(error.find("--allow-scene-plugins"), std::string::npos) << error;
    }
    EXPECT_TRUE(loadedPlugins().empty()) << "no library was opened";
}

// With --allow-scene-plugins the scene's folder comes before
// FLEXGRAPH_PLUGIN_PATH: the same file name holds TwinA next to the scene and
// TwinB on the path.
TEST(PluginLoader, SceneFolderBeforePluginPath) {
    const TrustScenePlugins trust;
    const std::string sceneFolder = test::temporaryFolder("plugin_order_scene");
    const std::string pathFolder = test::temporaryFolder("plugin_order_path");
    fs::copy_file(testPlugin("twin_a"), sceneFolder + "/libTwin.so");
    fs::copy_file(testPlugin("twin_b"), pathFolder + "/libTwin.so");
    ::setenv("FLEXGRAPH_PLUGIN_PATH", pathFolder.c_str(), 1);
    EXPECT_EQ(loadRequiring(sceneFolder, "Twin"), "");
    ::unsetenv("FLEXGRAPH_PLUGIN_PATH");
    ASSERT_EQ(loadedPlugins().size(), 1u);
    EXPECT_EQ(loadedPlugins().front().name, "TwinA");
    EXPECT_EQ(loadedPlugins().front().path, fs::canonical(sceneFolder + "/libTwin.so").string());
}

// Found on FLEXGRAPH_PLUGIN_PATH, its component is usable in the same scene,
// after the RequiredPlugin, and carries the plugin's name.
TEST(PluginLoader, PluginComponentWorksInTheScene) {
    ::setenv("FLEXGRAPH_PLUGIN_PATH", FLEXGRAPH_TEST_PLUGIN_DIR, 1);
    const std::string folder = test::temporaryFolder("plugin_use");
    const std::string error = loadRequiring(folder, "twin_a",
                                            "  <StaticSolver/> <SparseLDLSolver/>\n"
                                            "  <MechanicalObject position=\"0 0 0\"/>\n"
                                            "  <RestShapeSpringsForceField stiffness=\"10\"/>\n"
                                            "  <TwinForceField force=\"0 0 2\"/>\n");
    ::unsetenv("FLEXGRAPH_PLUGIN_PATH");
    ASSERT_EQ(error, "");
    EXPECT_EQ(ObjectFactory::instance().variants("TwinForceField").front()->info.origin, "TwinA");
    Diagnostics notices;
    Simulation sim(loadScene(folder + "/scene.xml", notices));
    sim.init();
    sim.step();
    // A spring of 10 N/m against the plugin's 2 N: the point moves 0.2 m.
    EXPECT_NEAR(sim.totalEnergy(), -0.5 * 2 * 0.2, 1e-9);
}

// pluginName is a list: SOFA modules and flexgraph plugins together.
TEST(PluginLoader, PluginNameList) {
    ::setenv("FLEXGRAPH_PLUGIN_PATH", FLEXGRAPH_TEST_PLUGIN_DIR, 1);
    const std::string error = loadRequiring(test::temporaryFolder("plugin_list"), "Sofa.Component.Mass twin_a");
    ::unsetenv("FLEXGRAPH_PLUGIN_PATH");
    EXPECT_EQ(error, "");
    ASSERT_EQ(loadedPlugins().size(), 1u);
    EXPECT_EQ(loadedPlugins().front().name, "TwinA");
}

// `flexgraph run --plugin`: a scene without RequiredPlugin uses the plugin's tag.
TEST(PluginLoader, RunWithCommandLinePlugin) {
    const std::string folder = test::temporaryFolder("plugin_run");
    test::writeFile(folder + "/scene.xml", R"(<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0"/>
  <RestShapeSpringsForceField stiffness="10"/>
  <TwinForceField force="0 0 2"/>
</Node>
)");
    const test::CommandResult without = test::runFlexgraph("check '" + folder + "/scene.xml'");
    EXPECT_EQ(without.exitCode, 1);
    EXPECT_NE(without.output.find("TwinForceField"), std::string::npos) << without.output;
    const test::CommandResult run = test::runFlexgraph("run --plugin '" + testPlugin("twin_a") + "' '" + folder +
                                                       "/scene.xml' --quiet --output '" + folder + "/out'");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    // The spring of 10 N/m holds the plugin's 2 N at z = 0.2 m.
    EXPECT_NE(test::readFile(folder + "/out/summary.json").find("[0.0,0.0,0.2]"), std::string::npos)
        << test::readFile(folder + "/out/summary.json");
}

// `flexgraph check` on a downloaded folder runs none of its code unless told
// to, and says which native libraries a scene loads.
TEST(PluginLoader, CheckTrustsTheSceneFolderOnlyWhenAllowed) {
    const std::string folder = test::temporaryFolder("plugin_check_trust");
    fs::copy_file(testPlugin("twin_a"), folder + "/libTwin.so");
    test::writeFile(folder + "/scene.xml", R"(<Node name="root">
  <RequiredPlugin pluginName="Twin"/>
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject position="0 0 0"/>
  <RestShapeSpringsForceField stiffness="10"/>
  <TwinForceField force="0 0 2"/>
</Node>
)");
    const std::string scene = "'" + folder + "/scene.xml'";
    const test::CommandResult refused = test::runFlexgraph("check " + scene);
    EXPECT_EQ(refused.exitCode, 1) << refused.output;
    EXPECT_NE(refused.output.find("scene.xml:2:"), std::string::npos) << refused.output;
    EXPECT_NE(refused.output.find("only with --allow-scene-plugins"), std::string::npos) << refused.output;
    const test::CommandResult trusted = test::runFlexgraph("check --allow-scene-plugins " + scene);
    EXPECT_EQ(trusted.exitCode, 0) << trusted.output;
    EXPECT_NE(trusted.output.find("native libraries loaded: 1\n  " + fs::canonical(folder + "/libTwin.so").string() +
                                  " (plugin TwinA 1.2.3)"),
              std::string::npos)
        << trusted.output;
    const test::CommandResult plain =
        test::runFlexgraph("check '" + std::string(FLEXGRAPH_SOURCE_DIR) + "/scenes/examples/hanging_chain.xml'");
    EXPECT_NE(plain.output.find("native libraries loaded: none"), std::string::npos) << plain.output;
}

TEST(PluginLoader, CommandLinePluginAndDoc) {
    const test::CommandResult doc = test::runFlexgraph("doc --plugin '" + testPlugin("twin_a") + "'");
    EXPECT_EQ(doc.exitCode, 0) << doc.output;
    EXPECT_NE(doc.output.find("plugin TwinA 1.2.3"), std::string::npos) << doc.output;
    EXPECT_NE(doc.output.find("TwinForceField<Vec3d>"), std::string::npos) << doc.output;
    EXPECT_NE(doc.output.find("one force per index (N)"), std::string::npos) << "Data help: " << doc.output;
    const test::CommandResult bad = test::runFlexgraph("check --plugin '" + testPlugin("init_fails") + "' x.xml");
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_NE(bad.output.find("failed to initialise"), std::string::npos) << bad.output;
}

} // namespace
} // namespace flexgraph
