#pragma once
/// SOFA's MeshLoader options on a loaded mesh's elements, in SOFA's order:
/// quads split into triangles, then the missing boundary elements of the
/// volume and surface elements added, then every triangle and quad reversed.

#include "components/loader/LoadedMesh.h"

namespace flexgraph {

/// Each quad (q0 q1 q2 q3) becomes the triangles (q0 q1 q2) and (q0 q2 q3), appended; no quad is left.
void triangulateQuads(LoadedMesh& mesh);

/// SOFA's createSubelements: the faces of the hexahedra as quads ((0 3 2 1), (4 5 6 7), (0 1 5 4), (1 2 6 5),
/// (2 3 7 6), (3 0 4 7)), of the tetrahedra as triangles ((0 2 1), (0 1 3), (0 3 2), (1 2 3)), then the edges of the
/// quads and triangles; each appended once, unless the mesh already has it (in any vertex order).
void createSubelements(LoadedMesh& mesh);

/// SOFA's flipNormals: reverses the vertex order of every triangle and quad.
void flipElements(LoadedMesh& mesh);

} // namespace flexgraph
