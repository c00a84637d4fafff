// libFuzzer target: the input bytes are a Gmsh .msh file (ASCII 2.2 or 4.1),
// read by the reader MeshGmshLoader uses. See MeshFuzzing.h for what is checked.

#include "components/loader/GmshReader.h"

#include "MeshFuzzing.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return flexgraph::fuzz::readAndCheck(data, size, ".msh", flexgraph::readGmsh);
}
