#include "support/TestScene.h"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "components/BuiltinComponents.h"
#include "framework/core/PathResolver.h"

namespace flexgraph::test {

std::unique_ptr<Simulation> makeSimulation(const std::string& xml, const std::string& name) {
    if (builtinComponentCount() == 0)
        throw std::runtime_error("built-in components are not registered");
    Diagnostics notices;
    auto sim = std::make_unique<Simulation>(loadSceneFromText(xml, name, notices));
    sim->init();
    return sim;
}

Base* findByPath(Node& root, const std::string& path) {
    std::string why;
    return paths::findObject(root, path, why);
}

MechanicalSystem& firstSystem(Simulation& sim) {
    if (sim.compiled().systems.empty())
        throw std::runtime_error("the scene has no mechanical system");
    return *sim.compiled().systems.front();
}

CommandResult runFlexgraph(const std::string& arguments) {
    const std::string command = std::string(FLEXGRAPH_BINARY) + " " + arguments + " 2>&1";
    CommandResult r;
    FILE* pipe = ::popen(command.c_str(), "r");
    if (pipe == nullptr)
        return r;
    std::array<char, 4096> buffer{};
    std::size_t n;
    while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
        r.output.append(buffer.data(), n);
    const int status = ::pclose(pipe);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    return r;
}

std::string temporaryFolder(const std::string& hint) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("flexgraph-" + hint + "-" + std::to_string(::getpid()) + "-" +
                                                      std::to_string(std::random_device{}()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir.string();
}

std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void writeFile(const std::string& path, const std::string& content) {
    std::ofstream out(path, std::ios::binary);
    out << content;
}

} // namespace flexgraph::test
