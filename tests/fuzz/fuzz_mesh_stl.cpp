// libFuzzer target: the input bytes are an STL file (ASCII or binary), read
// by the reader MeshSTLLoader uses. See MeshFuzzing.h for what is checked.

#include "components/loader/StlReader.h"

#include "MeshFuzzing.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return flexgraph::fuzz::readAndCheck(data, size, ".stl", flexgraph::readStl);
}
