#pragma once
// Where a volume's voxels or a mesh's triangles came from, as the scene file
// said, so that a saved plan references the same data (io/plan_file.h).
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "scene/procedural_description.h"

namespace dovetail {

// A file named in a scene file: the name as written and the folder a relative
// name is taken from (absolute, as it was when the scene was read).
struct SourceFile {
    std::string name;
    std::string directory;

    bool operator==(const SourceFile&) const = default;
};

struct VolumeSource {
    // Memory: built by code (tests, samples); a plan cannot reference it.
    enum class Kind { Memory, File, Procedural };
    Kind kind = Kind::Memory;
    SourceFile file;                    // Kind::File
    std::string series;                 // the file's options as written; empty: none
    std::optional<glm::dvec3> spacing;
    ProceduralVolume procedural;        // Kind::Procedural

    bool operator==(const VolumeSource&) const = default;
};

struct MeshSource {
    // Memory: built by code; a plan writes its triangles, as for Kind::Triangles.
    enum class Kind { Memory, File, Triangles, Procedural };
    Kind kind = Kind::Memory;
    SourceFile file;          // Kind::File
    std::string units;        // as written ("mm", "cm", "m"); empty: none given
    ProceduralMesh procedural;  // Kind::Procedural

    bool operator==(const MeshSource&) const = default;
};

}  // namespace dovetail
