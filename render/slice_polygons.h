#pragma once
// Proxy geometry: the polygon where each slice plane cuts the proxy box, or
// the polygons where it cuts each of several disjoint boxes (brick_boxes.h).
#include <array>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "render/slab_layout.h"

namespace dovetail {

// Corner i of a box has bit 0, 1, 2 choosing the high end along its x, y, z.
using BoxCorners = std::array<glm::dvec3, 8>;

class SlicePolygons {
public:
    // `eyeCorners`: the proxy box in eye coordinates (camera looking down -z).
    // Fills triangles (eye coordinates) for every slice of `layout`; none when
    // `visible` is false (every brick transparent).
    void build(const SlabLayout& layout, const BoxCorners& eyeCorners, bool visible);
    // The same for disjoint boxes: a slice's triangles are those of every box
    // its plane cuts, so each point of the union is covered once.
    // `neighbours[i]`: the boxes that share part of a face with box i. Where
    // a neighbour's cut has a corner on an edge of box i's cut (a T-junction),
    // that corner is put into box i's polygon too, so that the two polygons
    // meet along edges with the same ends: the rasteriser's fill rule then
    // gives each sample to exactly one of them (a long edge against two short
    // ones leaves slivers, covered twice or never, after vertex snapping).
    void build(const SlabLayout& layout, const std::vector<BoxCorners>& eyeBoxes,
               const std::vector<std::vector<int>>& neighbours);

    const std::vector<glm::vec3>& vertices() const { return vertices_; }
    int first(int slice) const { return first_[slice]; }
    int count(int slice) const { return first_[slice + 1] - first_[slice]; }

private:
    std::vector<glm::vec3> vertices_;
    std::vector<int> first_;
    // Per slice of the boxes' build, kept for their capacity.
    std::vector<std::vector<glm::dvec3>> cuts_;
    std::vector<int> cutOfBox_;
    // Scratch, members so that a steady frame allocates nothing (allocation_test).
    std::vector<glm::dvec3> polygon_, joined_;
    std::vector<glm::dvec2> ranges_;
    std::vector<std::pair<double, glm::dvec3>> inserted_;
    std::vector<unsigned char> split_;
};

}  // namespace dovetail
