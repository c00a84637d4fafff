#pragma once
/// Helpers for tests: build a simulation from scene text, find its parts,
/// run the flexgraph program.

#include <memory>
#include <string>

#include "framework/core/Node.h"
#include "framework/io/SceneLoader.h"
#include "framework/mechanics/MechanicalSystem.h"
#include "framework/simulation/Simulation.h"

namespace flexgraph::test {

/// Loads and initialises a scene given as XML text (named `name` in messages).
std::unique_ptr<Simulation> makeSimulation(const std::string& xml, const std::string& name = "test.xml");

/// The component at `path` ("/root/node/comp"), cast to T; fails the test if absent.
Base* findByPath(Node& root, const std::string& path);

template <class T>
T& componentAt(Simulation& sim, const std::string& path) {
    T* t = dynamic_cast<T*>(findByPath(sim.root(), path));
    if (t == nullptr)
        throw std::runtime_error("no " + path + " of the expected type");
    return *t;
}

/// The first compiled system.
MechanicalSystem& firstSystem(Simulation& sim);

/// Result of running the flexgraph program.
struct CommandResult {
    int exitCode = -1;
    std::string output; ///< stdout and stderr together
};
CommandResult runFlexgraph(const std::string& arguments);

/// A fresh empty folder under the system's temporary folder.
std::string temporaryFolder(const std::string& hint);

std::string readFile(const std::string& path);
void writeFile(const std::string& path, const std::string& content);

} // namespace flexgraph::test
