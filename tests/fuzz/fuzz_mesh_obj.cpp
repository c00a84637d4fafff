// libFuzzer target: the input bytes are a Wavefront OBJ file, read by the
// reader MeshOBJLoader uses, with and without handleSeams and triangulate
// (the first byte chooses). See MeshFuzzing.h for what is checked.

#include "components/loader/ObjReader.h"

#include "MeshFuzzing.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const flexgraph::ObjOptions options{.triangulate = size > 0 && (data[0] & 1) != 0,
                                        .handleSeams = size > 0 && (data[0] & 2) != 0};
    return flexgraph::fuzz::readAndCheck(data, size, ".obj",
                                         [&](const std::string& file) { return flexgraph::readObj(file, options); });
}
