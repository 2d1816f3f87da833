#pragma once
// The bsp order for a scene's translucent meshes, rebuilding only what motion
// invalidates. Each mesh has a BSP tree in its own frame, valid wherever the
// mesh is placed (planes and sides survive any affine map). Meshes whose world
// boxes overlap form a group with one tree over all their triangles, in its
// largest member's frame, rebuilt only when they move relative to each other. Between groups, axis-aligned planes that separate
// their world boxes give the order from the eye, found anew each frame.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "render/bsp_tree.h"
#include "render/piece_source.h"
#include "scene/mesh.h"

namespace dovetail {

struct BspForestUpdate {
    double buildMs = 0.0;  // the trees built in this update
    int meshTreesBuilt = 0;
    int groupTreesBuilt = 0;
    int groups = 0;
    bool piecesChanged = false;  // the pieces need uploading again
};

class BspForest {
public:
    void clear();  // the meshes' triangles changed: every tree goes
    // Mesh `mesh`'s triangles changed: its tree, and that of a group it is
    // in, are built again at the next update; the other trees are kept.
    void meshChanged(size_t mesh);
    // Brings the trees and groups up to date with the meshes' placement and
    // translucency and visibility (opaque and hidden meshes are left out).
    const BspForestUpdate& update(const std::vector<Mesh>& meshes);
    // Piece indices, farthest first, for an eye (or view direction) in the world.
    void backToFront(const glm::dvec3& eye, std::vector<uint32_t>& order) const;
    void backToFrontOrthographic(const glm::dvec3& viewDirection, std::vector<uint32_t>& order) const;
    // The pieces: three corners each in their own mesh's frame relative to its
    // origin (meshOrigin: built so, in double, they keep their digits as
    // floats), normals interpolated from the mesh's, and the mesh each came from.
    const std::vector<glm::vec3>& piecePositions() const { return positions_; }
    const std::vector<glm::vec3>& pieceNormals() const { return normals_; }
    const std::vector<uint32_t>& pieceMeshes() const { return meshes_; }
    // Each piece's source triangle and its corners' weights there (piece_source.h).
    const std::vector<PieceSource>& pieceSources() const { return sources_; }
    size_t pieceCount() const { return meshes_.size(); }
    size_t groupCount() const { return groups_.size(); }

private:
    struct MeshTree {
        BspTree tree;
        bool built = false;  // only once the mesh is on its own in a group
        bool boxKnown = false;
        glm::dvec3 low{0.0}, high{0.0};  // the mesh's box in its frame
        glm::dvec3 origin{0.0};          // trees and pieces are relative to it (mesh_origin.h)
    };
    struct Group {
        std::vector<uint32_t> members;     // the base (largest) first
        std::vector<glm::dmat4> relative;  // each member's stored frame in the base's, as built
        std::vector<uint32_t> sourceStart; // each member's first source in the tree
        BspTree combined;                  // for two members or more
        std::vector<glm::vec3> positions, normals;
        std::vector<uint32_t> meshes;
        std::vector<PieceSource> sources;
        uint32_t pieceOffset = 0;
        glm::dmat4 baseFromWorld{1.0};
        bool stale = false;  // a member's triangles changed: never kept
    };
    struct Box {
        glm::dvec3 low, high;
        std::vector<uint32_t> members;
    };
    struct Split {
        int axis = 0;
        double position = 0.0;
        int32_t low = -1, high = -1;
        int32_t group = -1;  // a leaf: the group
    };
    int32_t separate(std::vector<Box>& boxes, std::vector<std::vector<uint32_t>>& wanted);
    void buildGroup(Group& group, const std::vector<Mesh>& meshes);
    const BspTree& treeOf(const Group& group) const;
    template <typename Visit>
    void walk(Visit visit) const;
    void pieceOrder(const glm::dvec3* eye, const glm::dvec3* viewDirection, std::vector<uint32_t>& order) const;

    std::vector<MeshTree> trees_;
    std::vector<std::pair<glm::dmat4, bool>> placements_;  // each mesh's transform and translucency, last update
    std::vector<Group> groups_;
    std::vector<Split> splits_;
    int32_t root_ = -1;
    std::vector<glm::vec3> positions_, normals_;
    std::vector<uint32_t> meshes_;
    std::vector<PieceSource> sources_;
    BspForestUpdate report_;
    mutable std::vector<int32_t> stack_;
};

}  // namespace dovetail
