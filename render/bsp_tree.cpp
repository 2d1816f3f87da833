#include "render/bsp_tree.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>

namespace dovetail {
namespace {

// Lines below this are input triangles' edges, numbered 3 * source + edge
// (so a tree holds at most 700 million triangles).
constexpr uint32_t kFreshLine = uint32_t(1) << 31;
// Sets smaller than this are split by their triangles' planes only.
// (Measured on a sphere and a torus of 4k triangles: 256 grew the sphere 1.7
// times, 512 1.4 times, no axis planes built it slower as a chain.)
constexpr size_t kAxisPlaneMinimum = 512;
// A cut costs more than imbalance: its pieces are drawn every frame.
constexpr long kCutWeight = 8;
// The spokes of a fan that closes a T-junction: nothing is cut after it.
constexpr uint32_t kNoLine = ~uint32_t(0);

bool lexicographicLess(const glm::dvec3& a, const glm::dvec3& b) {
    if (a.x != b.x) return a.x < b.x;
    if (a.y != b.y) return a.y < b.y;
    return a.z < b.z;
}

bool hasArea(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    return glm::length(glm::cross(b - a, c - a)) > 0.0;
}

}  // namespace

size_t BspTree::EdgeKeyHash::operator()(const EdgeKey& key) const {
    size_t seed = 0;
    for (double value : {key.low.x, key.low.y, key.low.z, key.high.x, key.high.y, key.high.z})
        seed ^= std::hash<double>()(value) + 0x9e3779b97f4a7c15ull + (seed << 6) + (seed >> 2);
    return seed;
}


void BspTree::releaseWorkingMemory() {
    work_ = {};
    placed_ = {};
    freshLines_ = {};
    sample_ = {};
    centres_ = {};
}

void BspTree::build(const std::vector<glm::dvec3>& positions) {
    auto start = std::chrono::steady_clock::now();
    const size_t count = positions.size() / 3;
    nodes_.clear();
    triangles_.clear();
    sourceCorners_.clear();
    sourcePlanes_.clear();
    glm::dvec3 low(std::numeric_limits<double>::max()), high(-std::numeric_limits<double>::max());
    for (const glm::dvec3& p : positions) {
        low = glm::min(low, p);
        high = glm::max(high, p);
    }
    // Distances below this count as on the plane: a billionth of the extent.
    epsilon_ = count ? 1e-9 * std::max(1.0, glm::length(high - low)) : 0.0;

    work_.clear();
    placed_.clear();
    freshLines_.clear();
    freshLinePoints_.clear();
    edgePoints_.clear();
    // Room for the growth splitting usually brings, so the pieces are not moved.
    work_.reserve(3 * count);
    placed_.reserve(3 * count);
    std::vector<uint32_t> items;
    items.reserve(count);
    for (size_t t = 0; t < count; ++t) {
        const glm::dvec3 &a = positions[3 * t], &b = positions[3 * t + 1], &c = positions[3 * t + 2];
        sourceCorners_.insert(sourceCorners_.end(), {a, b, c});
        glm::dvec3 normal = glm::cross(b - a, c - a);
        double length = glm::length(normal);
        if (length == 0.0) {
            sourcePlanes_.push_back(glm::dvec4(0.0));
            continue;
        }
        normal /= length;
        sourcePlanes_.push_back(glm::dvec4(normal, glm::dot(normal, a)));
        BspTriangle triangle;
        triangle.position[0] = a;
        triangle.position[1] = b;
        triangle.position[2] = c;
        triangle.source = static_cast<uint32_t>(t);
        for (int k = 0; k < 3; ++k) triangle.edgeLine[k] = 3 * uint32_t(triangle.source) + k;
        items.push_back(static_cast<uint32_t>(work_.size()));
        work_.push_back(triangle);
    }

    // Depth first, without recursion: a convex part can make a deep chain.
    constexpr int kAxisSplitBudget = 48;
    std::vector<Task> tasks;
    if (!items.empty()) tasks.push_back({-1, false, kAxisSplitBudget, std::move(items)});
    std::vector<uint32_t> front, back;
    while (!tasks.empty()) {
        Task task = std::move(tasks.back());
        tasks.pop_back();
        bool fromTriangle = true;
        const Plane plane = choosePlane(task.items, task.axisBudget > 0, fromTriangle);
        const bool axisSplit = !fromTriangle;
        const int32_t node = static_cast<int32_t>(nodes_.size());
        Node created;
        created.normal = plane.normal;
        created.offset = plane.offset;
        nodes_.push_back(created);
        if (task.parent >= 0) (task.front ? nodes_[task.parent].front : nodes_[task.parent].back) = node;
        const size_t before = task.items.size();
        front.clear();
        back.clear();
        partition(plane, node, task.items, front, back);
        for (int side = 0; side < 2; ++side) {
            std::vector<uint32_t>& part = side ? front : back;
            if (part.empty()) continue;
            // An axis plane that did not shrink a side may not be tried below it again.
            int budget = task.axisBudget;
            if (axisSplit) budget = part.size() < before ? budget - 1 : 0;
            tasks.push_back({node, side == 1, budget, std::move(part)});
            part = {};
        }
    }
    closeTJunctions();
    compact();
    // The working memory stays for the next build (see releaseWorkingMemory).
    work_.clear();
    placed_.clear();
    freshLines_.clear();
    freshLinePoints_.clear();
    edgePoints_.clear();
    buildMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// Of a few triangles' planes and (where allowed) the axis planes through the
// median centre, the one whose split of a sample of the items cuts least and
// balances best.
BspTree::Plane BspTree::choosePlane(const std::vector<uint32_t>& items, bool axisPlanes, bool& fromTriangle) {
    const size_t n = items.size();
    fromTriangle = true;
    auto trianglePlane = [&](uint32_t item) {
        const glm::dvec4& plane = sourcePlanes_[work_[item].source];
        return Plane{glm::dvec3(plane), plane.w};
    };
    if (n == 1) return trianglePlane(items[0]);
    const size_t sampleCount = std::min<size_t>(n, 48);
    std::vector<uint32_t>& sample = sample_;
    sample.resize(sampleCount);
    for (size_t i = 0; i < sampleCount; ++i) sample[i] = items[(i * n) / sampleCount];

    auto score = [&](const Plane& plane) {
        long front = 0, back = 0, cuts = 0;
        for (uint32_t item : sample) {
            bool positive = false, negative = false;
            for (const glm::dvec3& p : work_[item].position) {
                double d = glm::dot(plane.normal, p) - plane.offset;
                positive |= d > epsilon_;
                negative |= d < -epsilon_;
            }
            if (positive && negative) ++cuts;
            else if (positive) ++front;
            else if (negative) ++back;
        }
        return kCutWeight * cuts + std::abs(front - back);
    };
    const size_t triangleCandidates = std::min<size_t>(n, n > 48 ? 6 : 4);
    Plane best = trianglePlane(items[0]);
    long bestScore = score(best);
    for (size_t c = 1; c < triangleCandidates; ++c) {
        Plane plane = trianglePlane(items[(c * n) / triangleCandidates]);
        long value = score(plane);
        if (value < bestScore) {
            best = plane;
            bestScore = value;
        }
    }
    // Axis planes cut a surface along a whole line, and the pieces' neighbours
    // take the cut points: worth it only to keep large sets from chains.
    if (!axisPlanes || n < kAxisPlaneMinimum) return best;
    std::vector<double>& centres = centres_;
    centres.resize(sampleCount);
    for (int axis = 0; axis < 3; ++axis) {
        for (size_t i = 0; i < sampleCount; ++i) {
            const BspTriangle& t = work_[sample[i]];
            centres[i] = t.position[0][axis] + t.position[1][axis] + t.position[2][axis];
        }
        std::nth_element(centres.begin(), centres.begin() + sampleCount / 2, centres.end());
        Plane plane{glm::dvec3(0.0), centres[sampleCount / 2] / 3.0};
        plane.normal[axis] = 1.0;
        long value = score(plane);
        if (value < bestScore) {
            best = plane;
            bestScore = value;
            fromTriangle = false;
        }
    }
    return best;
}

void BspTree::partition(const Plane& plane, int32_t node, std::vector<uint32_t>& items, std::vector<uint32_t>& front,
                        std::vector<uint32_t>& back) {
    for (uint32_t item : items) {
        double d[3];
        int positive = 0, negative = 0;
        for (int c = 0; c < 3; ++c) {
            d[c] = glm::dot(plane.normal, work_[item].position[c]) - plane.offset;
            if (d[c] > epsilon_) ++positive;
            else if (d[c] < -epsilon_) ++negative;
            else d[c] = 0.0;
        }
        if (positive == 0 && negative == 0) placed_.push_back({node, item});
        else if (negative == 0) front.push_back(item);
        else if (positive == 0) back.push_back(item);
        else cut(item, d, front, back);
    }
    items = {};
}

// Cuts a triangle along the plane into a triangle and a quadrilateral (or two
// triangles), and fans those into triangles. Every new edge gets its line:
// the cut is shared by both sides, a fan's diagonal by its two triangles.
void BspTree::cut(uint32_t item, const double distance[3], std::vector<uint32_t>& front, std::vector<uint32_t>& back) {
    const BspTriangle source = work_[item];  // a copy: work_ grows below
    struct Corner {
        glm::dvec3 position;
        bool onPlane;
        int edges[2];  // the source's edges it lies on
    };
    Corner sides[2][4];
    int sizes[2] = {0, 0};
    for (int c = 0; c < 3; ++c) {
        int next = (c + 1) % 3;
        Corner vertex{source.position[c], distance[c] == 0.0, {(c + 2) % 3, c}};
        if (distance[c] >= 0) sides[0][sizes[0]++] = vertex;
        if (distance[c] <= 0) sides[1][sizes[1]++] = vertex;
        if ((distance[c] > 0 && distance[next] < 0) || (distance[c] < 0 && distance[next] > 0)) {
            // Interpolated from the endpoint with positive distance, so a
            // neighbour sharing this edge cuts it at the very same point.
            int a = distance[c] > 0 ? c : next, z = distance[c] > 0 ? next : c;
            double t = distance[a] / (distance[a] - distance[z]);
            glm::dvec3 point = source.position[a] + (source.position[z] - source.position[a]) * t;
            recordCutPoint(source.edgeLine[c], point);
            Corner crossing{point, true, {c, c}};
            sides[0][sizes[0]++] = crossing;
            sides[1][sizes[1]++] = crossing;
        }
    }
    glm::dvec3 cutEnds[2];
    int ends = 0;
    for (int i = 0; i < sizes[0]; ++i)
        if (sides[0][i].onPlane && ends < 2) cutEnds[ends++] = sides[0][i].position;
    const uint32_t cutLine = freshLine(cutEnds[0], cutEnds[1]);
    bool reused = false;

    for (int s = 0; s < 2; ++s) {
        const Corner* polygon = sides[s];
        const int m = sizes[s];
        uint32_t lines[4];
        for (int i = 0; i < m; ++i) {
            const Corner &a = polygon[i], &b = polygon[(i + 1) % m];
            if (a.onPlane && b.onPlane) {
                lines[i] = cutLine;
                continue;
            }
            int common = a.edges[0];
            if (common != b.edges[0] && common != b.edges[1]) common = a.edges[1];
            lines[i] = source.edgeLine[common];
        }
        auto emit = [&](int i, int j, int k, uint32_t lineIJ, uint32_t lineJK, uint32_t lineKI) {
            BspTriangle piece;
            piece.source = source.source;
            piece.position[0] = polygon[i].position;
            piece.position[1] = polygon[j].position;
            piece.position[2] = polygon[k].position;
            piece.edgeLine[0] = lineIJ;
            piece.edgeLine[1] = lineJK;
            piece.edgeLine[2] = lineKI;
            if (!hasArea(piece.position[0], piece.position[1], piece.position[2])) return;
            // The first piece takes the cut triangle's place: it is gone.
            if (!reused) {
                work_[item] = piece;
                reused = true;
                (s == 0 ? front : back).push_back(item);
                return;
            }
            (s == 0 ? front : back).push_back(static_cast<uint32_t>(work_.size()));
            work_.push_back(piece);
        };
        if (m == 3) {
            emit(0, 1, 2, lines[0], lines[1], lines[2]);
        } else if (m == 4) {
            uint32_t diagonal = freshLine(polygon[0].position, polygon[2].position);
            emit(0, 1, 2, lines[0], lines[1], diagonal);
            emit(0, 2, 3, diagonal, lines[2], lines[3]);
        }
    }
}

uint32_t BspTree::freshLine(const glm::dvec3& a, const glm::dvec3& b) {
    freshLines_.push_back({a, b - a});
    return kFreshLine + freshLines_.size() - 1;
}

BspTree::EdgeKey BspTree::edgeKey(uint32_t line) const {
    const uint32_t source = line / 3, edge = line % 3;
    const glm::dvec3& a = sourceCorners_[3 * source + edge];
    const glm::dvec3& b = sourceCorners_[3 * source + (edge + 1) % 3];
    return lexicographicLess(a, b) ? EdgeKey{a, b} : EdgeKey{b, a};
}

double BspTree::lineParameter(uint32_t line, const glm::dvec3& point) const {
    glm::dvec3 origin, direction;
    if (line < kFreshLine) {
        EdgeKey key = edgeKey(line);
        origin = key.low;
        direction = key.high - key.low;
    } else {
        origin = freshLines_[line - kFreshLine].first;
        direction = freshLines_[line - kFreshLine].second;
    }
    double length2 = glm::dot(direction, direction);
    return length2 > 0 ? glm::dot(point - origin, direction) / length2 : 0.0;
}

std::vector<double>* BspTree::pointsOn(uint32_t line, bool create) {
    if (line == kNoLine) return nullptr;
    if (line < kFreshLine) {
        EdgeKey key = edgeKey(line);
        if (create) return &edgePoints_[key];
        auto found = edgePoints_.find(key);
        return found == edgePoints_.end() ? nullptr : &found->second;
    }
    if (create) return &freshLinePoints_[line];
    auto found = freshLinePoints_.find(line);
    return found == freshLinePoints_.end() ? nullptr : &found->second;
}

// Points are kept as (parameter, x, y, z) so the very position a cut made is
// the one the neighbour takes.
void BspTree::recordCutPoint(uint32_t line, const glm::dvec3& point) {
    std::vector<double>& points = *pointsOn(line, true);
    points.insert(points.end(), {lineParameter(line, point), point.x, point.y, point.z});
}

// Every placed triangle whose edges hold cut points of a neighbour is fanned
// from its centre through those points (a fan from the opposite corner, when
// the points are on one edge, makes 8% fewer pieces but slivers whose float
// planes put a sample in the wrong slab: a pixel 4.6/255 off, measured), so both sides of every edge have the
// same vertices and the rasteriser leaves no crack and no double hit.
void BspTree::closeTJunctions() {
    if (edgePoints_.empty() && freshLinePoints_.empty()) return;
    auto sortPoints = [](std::vector<double>& points) {
        std::vector<glm::dvec4> rows;
        for (size_t i = 0; i < points.size(); i += 4)
            rows.push_back({points[i], points[i + 1], points[i + 2], points[i + 3]});
        std::sort(rows.begin(), rows.end(), [](const glm::dvec4& a, const glm::dvec4& b) { return a.x < b.x; });
        points.clear();
        for (const glm::dvec4& row : rows) points.insert(points.end(), {row.x, row.y, row.z, row.w});
    };
    for (auto& entry : edgePoints_) sortPoints(entry.second);
    for (auto& entry : freshLinePoints_) sortPoints(entry.second);

    std::vector<Placed> closed;
    closed.reserve(placed_.size());
    std::vector<std::pair<glm::dvec3, uint32_t>> boundary;  // a vertex and the line of the edge leaving it
    for (const Placed& entry : placed_) {
        const BspTriangle triangle = work_[entry.item];
        boundary.clear();
        bool extra = false;
        for (int k = 0; k < 3; ++k) {
            const glm::dvec3 &a = triangle.position[k], &b = triangle.position[(k + 1) % 3];
            const uint32_t line = triangle.edgeLine[k];
            boundary.push_back({a, line});
            const std::vector<double>* points = pointsOn(line, false);
            if (!points) continue;
            double ta = lineParameter(line, a), tb = lineParameter(line, b);
            double lowT = std::min(ta, tb), highT = std::max(ta, tb);
            // Points this close to an end are that end.
            double margin = 1e-7 * (highT - lowT);
            size_t size = points->size() / 4, inside = boundary.size();
            for (size_t i = 0; i < size; ++i) {
                double t = (*points)[4 * i];
                if (t <= lowT + margin || t >= highT - margin) continue;
                boundary.push_back({glm::dvec3((*points)[4 * i + 1], (*points)[4 * i + 2], (*points)[4 * i + 3]), line});
            }
            if (boundary.size() == inside) continue;
            extra = true;
            if (ta > tb) std::reverse(boundary.begin() + inside, boundary.end());  // from a towards b
        }
        if (!extra) {
            closed.push_back(entry);
            continue;
        }
        const glm::dvec3 centre = (triangle.position[0] + triangle.position[1] + triangle.position[2]) / 3.0;
        for (size_t i = 0; i < boundary.size(); ++i) {
            BspTriangle piece;
            piece.source = triangle.source;
            piece.position[0] = boundary[i].first;
            piece.position[1] = boundary[(i + 1) % boundary.size()].first;
            piece.position[2] = centre;
            piece.edgeLine[0] = boundary[i].second;
            piece.edgeLine[1] = piece.edgeLine[2] = kNoLine;
            if (!hasArea(piece.position[0], piece.position[1], piece.position[2])) continue;
            closed.push_back({entry.node, static_cast<uint32_t>(work_.size())});
            work_.push_back(piece);
        }
    }
    placed_ = std::move(closed);
}

// The tree's triangles in node order: each node's are one range.
void BspTree::compact() {
    std::vector<uint32_t> start(nodes_.size() + 1, 0);
    for (const Placed& entry : placed_) ++start[entry.node + 1];
    for (size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
    std::vector<uint32_t> byNode(placed_.size());
    {
        std::vector<uint32_t> fill(start.begin(), start.end() - 1);
        for (const Placed& entry : placed_) byNode[fill[entry.node]++] = entry.item;
    }
    triangles_.reserve(placed_.size());
    for (size_t i = 0; i < nodes_.size(); ++i) {
        nodes_[i].first = start[i];
        nodes_[i].count = start[i + 1] - start[i];
        for (uint32_t k = start[i]; k < start[i + 1]; ++k) triangles_.push_back(work_[byNode[k]]);
    }
}

template <typename Side>
void BspTree::traverse(Side side, uint32_t offset, std::vector<uint32_t>& order) const {
    // Iterative in-order walk: far subtree, this node's triangles, near subtree.
    if (nodes_.empty()) return;
    std::vector<Step>& stack = stack_;  // kept between frames: no allocation
    stack.clear();
    stack.push_back({0, false});
    while (!stack.empty()) {
        Step step = stack.back();
        stack.pop_back();
        if (step.node < 0) continue;
        const Node& node = nodes_[step.node];
        if (step.emit) {
            for (uint32_t i = node.first; i < node.first + node.count; ++i) order.push_back(offset + i);
            continue;
        }
        bool eyeInFront = side(node) >= 0.0;
        int32_t far = eyeInFront ? node.back : node.front, near = eyeInFront ? node.front : node.back;
        stack.push_back({near, false});
        stack.push_back({step.node, true});
        stack.push_back({far, false});
    }
}

void BspTree::appendBackToFront(const glm::dvec3& eye, uint32_t offset, std::vector<uint32_t>& order) const {
    traverse([&](const Node& n) { return glm::dot(n.normal, eye) - n.offset; }, offset, order);
}

void BspTree::appendBackToFrontOrthographic(const glm::dvec3& viewDirection, uint32_t offset,
                                            std::vector<uint32_t>& order) const {
    // An eye infinitely far back along the view direction.
    traverse([&](const Node& n) { return -glm::dot(n.normal, viewDirection); }, offset, order);
}

}  // namespace dovetail
