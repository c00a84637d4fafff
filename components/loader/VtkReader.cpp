#include "components/loader/VtkReader.h"

#include <fstream>
#include <stdexcept>

#include "components/loader/VtkXmlReader.h"
#include "framework/io/InputFile.h"

namespace flexgraph {

LoadedMesh readVtk(const std::string& file) {
    requireRegularFile(file, "mesh file");
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw std::runtime_error(file + ": cannot open the mesh file");
    std::string head(64, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(in.gcount()));
    const std::size_t start = head.find_first_not_of(" \t\r\n\xEF\xBB\xBF");
    if (start != std::string::npos && head[start] == '<')
        return readVtkXml(file);
    return readLegacyVtk(file);
}

} // namespace flexgraph
