#include "components/loader/MeshFile.h"

#include <filesystem>
#include <stdexcept>

#include "components/loader/GmshReader.h"
#include "components/loader/ObjReader.h"
#include "components/loader/OffReader.h"
#include "components/loader/StlReader.h"
#include "components/loader/VtkReader.h"
#include "framework/core/Text.h"

namespace flexgraph {

LoadedMesh readMeshFile(const std::string& file) {
    const std::string extension = text::toLower(std::filesystem::path(file).extension().string());
    if (extension == ".obj")
        return readObj(file, {});
    if (extension == ".off")
        return readOff(file);
    if (extension == ".stl")
        return readStl(file);
    if (extension == ".msh")
        return readGmsh(file);
    if (extension == ".vtk" || extension == ".vtu" || extension == ".vtp")
        return readVtk(file);
    throw std::runtime_error(file + ": no mesh reader for the extension " + text::quoted(extension) +
                             " (.obj, .off, .stl, .msh, .vtk, .vtu, .vtp are read)");
}

} // namespace flexgraph
