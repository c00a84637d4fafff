// libFuzzer target: the input bytes are a VTK file (legacy ASCII or binary,
// or XML), read by the reader MeshVTKLoader uses. See
// MeshFuzzing.h for what is checked.

#include "components/loader/VtkReader.h"

#include "MeshFuzzing.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return flexgraph::fuzz::readAndCheck(data, size, ".vtk", flexgraph::readVtk);
}
