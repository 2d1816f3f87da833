#include "render/slice_polygons.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace dovetail {
namespace {
// The 12 edges of a box as pairs of corner indices that differ in one bit.
constexpr int kEdges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                               {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};

// The cut of the plane z (eye) with a box, its corners in order around it;
// empty when under 3.
void cutBox(double z, const BoxCorners& eyeCorners, std::vector<glm::dvec3>& polygon) {
    polygon.clear();
    for (const auto& edge : kEdges) {
        const glm::dvec3& a = eyeCorners[edge[0]];
        const glm::dvec3& b = eyeCorners[edge[1]];
        if ((a.z - z) * (b.z - z) > 0 || a.z == b.z) continue;
        double t = (z - a.z) / (b.z - a.z);
        polygon.push_back(a + (b - a) * t);
    }
    if (polygon.size() < 3) {
        polygon.clear();
        return;
    }
    // The cut of a convex box is convex: order its points by angle.
    glm::dvec3 centre(0.0);
    for (const glm::dvec3& p : polygon) centre += p;
    centre /= static_cast<double>(polygon.size());
    const int n = static_cast<int>(polygon.size());  // at most 12, one per edge
    double angle[12];
    int order[12];
    glm::dvec3 points[12];
    for (int i = 0; i < n; ++i) {
        angle[i] = std::atan2(polygon[i].y - centre.y, polygon[i].x - centre.x);
        order[i] = i;
        points[i] = polygon[i];
    }
    std::sort(order, order + n, [&](int i, int j) { return angle[i] < angle[j]; });
    for (int i = 0; i < n; ++i) polygon[i] = points[order[i]];
}

void emit(std::vector<glm::vec3>& vertices, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, double z) {
    vertices.emplace_back(a.x, a.y, z);
    vertices.emplace_back(b.x, b.y, z);
    vertices.emplace_back(c.x, c.y, z);
}

void appendFan(std::vector<glm::vec3>& vertices, const std::vector<glm::dvec3>& polygon, double z) {
    for (size_t i = 1; i + 1 < polygon.size(); ++i) emit(vertices, polygon[0], polygon[i], polygon[i + 1], z);
}

// Where q lies strictly inside segment [a, b] (in x, y): its parameter along
// it, else a negative number. The corners of two boxes' cuts on a face they
// share are on one line up to rounding, some 1e-13 of their size.
double parameterOnSegment(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& q) {
    glm::dvec2 e(b - a), d(q - a);
    double length2 = glm::dot(e, e);
    if (!(length2 > 0.0)) return -1.0;
    double t = glm::dot(d, e) / length2;
    constexpr double kTolerance = 1e-9;
    if (t <= kTolerance || t >= 1.0 - kTolerance) return -1.0;
    double cross = e.x * d.y - e.y * d.x;
    return std::abs(cross) <= kTolerance * length2 ? t : -1.0;
}

}  // namespace

void SlicePolygons::build(const SlabLayout& layout, const BoxCorners& eyeCorners, bool visible) {
    vertices_.clear();
    first_.assign(1, 0);
    std::vector<glm::dvec3>& polygon = polygon_;
    for (int k = 0; k < layout.sliceCount; ++k) {
        double z = -layout.sliceDepth(k);
        if (visible) cutBox(z, eyeCorners, polygon);
        if (visible) appendFan(vertices_, polygon, z);
        first_.push_back(static_cast<int>(vertices_.size()));
    }
}

void SlicePolygons::build(const SlabLayout& layout, const std::vector<BoxCorners>& eyeBoxes,
                          const std::vector<std::vector<int>>& neighbours) {
    vertices_.clear();
    first_.assign(1, 0);
    const size_t boxes = eyeBoxes.size();
    // Each box's eye-z range, so that a slice visits only the boxes it cuts.
    std::vector<glm::dvec2>& ranges = ranges_;
    ranges.resize(boxes);
    for (size_t i = 0; i < boxes; ++i) {
        ranges[i] = glm::dvec2(eyeBoxes[i][0].z);
        for (const glm::dvec3& corner : eyeBoxes[i])
            ranges[i] = glm::dvec2(std::min(ranges[i].x, corner.z), std::max(ranges[i].y, corner.z));
    }
    // Half-open in z, [low, high), but for the union's top: a plane through a
    // face two boxes share (a view along a box axis) is cut from one of them.
    double top = -std::numeric_limits<double>::max();
    for (const glm::dvec2& range : ranges) top = std::max(top, range.y);
    cuts_.resize(boxes);
    cutOfBox_.assign(boxes, 0);
    std::vector<glm::dvec3>& joined = joined_;
    std::vector<std::pair<double, glm::dvec3>>& inserted = inserted_;
    std::vector<unsigned char>& split = split_;  // per corner of a cut: its edge to the next corner got corners
    for (int k = 0; k < layout.sliceCount; ++k) {
        double z = -layout.sliceDepth(k);
        for (size_t i = 0; i < boxes; ++i) {
            bool cut = z >= ranges[i].x && (z < ranges[i].y || (z == ranges[i].y && z == top));
            cutOfBox_[i] = 0;
            if (cut) cutBox(z, eyeBoxes[i], cuts_[i]);
            if (cut && !cuts_[i].empty()) cutOfBox_[i] = 1;
        }
        for (size_t i = 0; i < boxes; ++i) {
            if (!cutOfBox_[i]) continue;
            const std::vector<glm::dvec3>& polygon = cuts_[i];
            const size_t n = polygon.size();
            joined.clear();
            split.assign(n, 0);
            for (size_t e = 0; e < n; ++e) {
                const glm::dvec3 &a = polygon[e], &b = polygon[(e + 1) % n];
                inserted.clear();
                for (int other : neighbours[i]) {
                    if (!cutOfBox_[other]) continue;
                    for (const glm::dvec3& q : cuts_[other]) {
                        double t = parameterOnSegment(a, b, q);
                        if (t > 0.0) inserted.emplace_back(t, q);
                    }
                }
                joined.push_back(a);
                if (inserted.empty()) continue;
                split[e] = 1;
                std::sort(inserted.begin(), inserted.end(), [](const auto& p, const auto& q) { return p.first < q.first; });
                for (const auto& [t, q] : inserted) joined.push_back(q);
            }
            // Fan from a corner whose two edges are whole, so that every
            // split edge is a triangle's own; else from the centre.
            size_t apex = n, apexInJoined = 0;
            for (size_t c = 0, position = 0; c < n; ++c) {
                if (!split[c] && !split[(c + n - 1) % n]) {
                    apex = c, apexInJoined = position;
                    break;
                }
                position += 1;
                if (split[c])
                    while (position < joined.size() && joined[position] != polygon[(c + 1) % n]) ++position;
            }
            if (joined.size() == n || apex < n) {
                std::rotate(joined.begin(), joined.begin() + static_cast<long>(apexInJoined), joined.end());
                appendFan(vertices_, joined, z);
            } else {
                glm::dvec3 centre(0.0);
                for (const glm::dvec3& p : polygon) centre += p;
                centre /= static_cast<double>(n);
                for (size_t v = 0; v < joined.size(); ++v) emit(vertices_, centre, joined[v], joined[(v + 1) % joined.size()], z);
            }
        }
        first_.push_back(static_cast<int>(vertices_.size()));
    }
}

}  // namespace dovetail
