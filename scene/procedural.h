#pragma once
// Generated volumes and meshes for tests and sample scenes.
#include "scene/mesh.h"
#include "scene/procedural_description.h"
#include "scene/volume.h"

namespace dovetail {

// Fills dims, voxels and indexToLocal of `volume`.
void generateVolume(const ProceduralVolume& description, Volume& volume);

// Triangles centred at the origin, outward facing, smooth normals where curved.
void generateMesh(const ProceduralMesh& description, Mesh& mesh);

}  // namespace dovetail
