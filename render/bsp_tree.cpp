#include "render/bsp_tree.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace dovetail {
namespace {

glm::dvec3 planeNormal(const BspTriangle& t) {
    glm::dvec3 n = glm::cross(t.position[1] - t.position[0], t.position[2] - t.position[0]);
    double length = glm::length(n);
    return length > 0 ? n / length : glm::dvec3(0.0);
}

}  // namespace

void BspTree::build(const std::vector<glm::dvec3>& positions) {
    auto start = std::chrono::steady_clock::now();
    triangles_.clear();
    nodes_.clear();
    sourceCount_ = positions.size() / 3;
    glm::dvec3 low(1e300), high(-1e300);
    for (const glm::dvec3& p : positions) {
        low = glm::min(low, p);
        high = glm::max(high, p);
    }
    // Distances below this count as on the plane: a billionth of the scene.
    epsilon_ = 1e-9 * std::max(1.0, glm::length(high - low));
    std::vector<uint32_t> items;
    for (size_t t = 0; t < sourceCount_; ++t) {
        BspTriangle triangle;
        for (int c = 0; c < 3; ++c) triangle.position[c] = positions[3 * t + c];
        triangle.barycentric[0] = {1, 0, 0};
        triangle.barycentric[1] = {0, 1, 0};
        triangle.barycentric[2] = {0, 0, 1};
        triangle.source = static_cast<uint32_t>(t);
        if (glm::length(planeNormal(triangle)) == 0.0) continue;  // zero area: never drawn
        items.push_back(static_cast<uint32_t>(triangles_.size()));
        triangles_.push_back(triangle);
    }
    if (!items.empty()) buildNode(items, 0);
    // Keep only the triangles the tree holds: those cut in two are gone.
    std::vector<BspTriangle> kept;
    for (Node& node : nodes_)
        for (uint32_t& item : node.coplanar) {
            kept.push_back(triangles_[item]);
            item = static_cast<uint32_t>(kept.size() - 1);
        }
    triangles_ = std::move(kept);
    buildMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

int32_t BspTree::buildNode(std::vector<uint32_t>& items, int depth) {
    // The splitting plane: of a few candidates, the one that cuts fewest.
    size_t best = 0;
    long bestCuts = -1;
    const size_t candidates = std::min<size_t>(items.size(), 5);
    for (size_t c = 0; c < candidates; ++c) {
        const BspTriangle& t = triangles_[items[(c * items.size()) / candidates]];
        glm::dvec3 n = planeNormal(t);
        double offset = glm::dot(n, t.position[0]);
        long cuts = 0;
        for (size_t i = 0; i < items.size() && (bestCuts < 0 || cuts < bestCuts); i += std::max<size_t>(1, items.size() / 64)) {
            const BspTriangle& other = triangles_[items[i]];
            bool front = false, back = false;
            for (const glm::dvec3& p : other.position) {
                double d = glm::dot(n, p) - offset;
                front |= d > epsilon_;
                back |= d < -epsilon_;
            }
            cuts += front && back;
        }
        if (bestCuts < 0 || cuts < bestCuts) {
            bestCuts = cuts;
            best = (c * items.size()) / candidates;
        }
    }
    Node node;
    const BspTriangle& splitter = triangles_[items[best]];
    node.normal = planeNormal(splitter);
    node.offset = glm::dot(node.normal, splitter.position[0]);
    std::vector<uint32_t> front, back;
    for (uint32_t item : items) {
        double d[3];
        int positive = 0, negative = 0;
        for (int c = 0; c < 3; ++c) {
            d[c] = glm::dot(node.normal, triangles_[item].position[c]) - node.offset;
            if (d[c] > epsilon_) ++positive;
            else if (d[c] < -epsilon_) ++negative;
            else d[c] = 0.0;
        }
        if (positive == 0 && negative == 0) node.coplanar.push_back(item);
        else if (negative == 0) front.push_back(item);
        else if (positive == 0) back.push_back(item);
        else {
            // Cut the triangle along the plane into pieces on either side.
            BspTriangle source = triangles_[item];
            std::vector<std::pair<glm::dvec3, glm::dvec3>> sides[2];  // front, back polygons
            for (int c = 0; c < 3; ++c) {
                int n = (c + 1) % 3;
                if (d[c] >= 0) sides[0].push_back({source.position[c], source.barycentric[c]});
                if (d[c] <= 0) sides[1].push_back({source.position[c], source.barycentric[c]});
                if ((d[c] > 0 && d[n] < 0) || (d[c] < 0 && d[n] > 0)) {
                    // Interpolated from the endpoint with positive distance, so a
                    // neighbour sharing this edge cuts it at the very same point.
                    int a = d[c] > 0 ? c : n, z = d[c] > 0 ? n : c;
                    double t = d[a] / (d[a] - d[z]);
                    auto cut = std::make_pair(source.position[a] + (source.position[z] - source.position[a]) * t,
                                              source.barycentric[a] + (source.barycentric[z] - source.barycentric[a]) * t);
                    sides[0].push_back(cut);
                    sides[1].push_back(cut);
                }
            }
            for (int s = 0; s < 2; ++s)
                for (size_t k = 1; k + 1 < sides[s].size(); ++k) {
                    BspTriangle piece;
                    piece.source = source.source;
                    const std::pair<glm::dvec3, glm::dvec3>* corners[3] = {&sides[s][0], &sides[s][k], &sides[s][k + 1]};
                    for (int c = 0; c < 3; ++c) {
                        piece.position[c] = corners[c]->first;
                        piece.barycentric[c] = corners[c]->second;
                    }
                    if (glm::length(planeNormal(piece)) == 0.0) continue;
                    (s == 0 ? front : back).push_back(static_cast<uint32_t>(triangles_.size()));
                    triangles_.push_back(piece);
                }
        }
    }
    items.clear();
    items.shrink_to_fit();
    int32_t index = static_cast<int32_t>(nodes_.size());
    nodes_.push_back(std::move(node));
    if (!front.empty()) {
        int32_t child = buildNode(front, depth + 1);
        nodes_[index].front = child;
    }
    if (!back.empty()) {
        int32_t child = buildNode(back, depth + 1);
        nodes_[index].back = child;
    }
    return index;
}

template <typename Side>
void BspTree::traverse(int32_t start, Side side, std::vector<uint32_t>& order) const {
    // Iterative in-order walk: far subtree, this node's triangles, near subtree.
    std::vector<Step>& stack = stack_;  // kept between frames: no allocation
    stack.clear();
    stack.push_back({start, false});
    while (!stack.empty()) {
        Step step = stack.back();
        stack.pop_back();
        if (step.node < 0) continue;
        const Node& node = nodes_[step.node];
        if (step.emit) {
            order.insert(order.end(), node.coplanar.begin(), node.coplanar.end());
            continue;
        }
        bool eyeInFront = side(node) >= 0.0;
        int32_t far = eyeInFront ? node.back : node.front, near = eyeInFront ? node.front : node.back;
        stack.push_back({near, false});
        stack.push_back({step.node, true});
        stack.push_back({far, false});
    }
}

void BspTree::backToFront(const glm::dvec3& eye, std::vector<uint32_t>& order) const {
    order.clear();
    if (!nodes_.empty()) traverse(0, [&](const Node& n) { return glm::dot(n.normal, eye) - n.offset; }, order);
}

void BspTree::backToFrontOrthographic(const glm::dvec3& viewDirection, std::vector<uint32_t>& order) const {
    order.clear();
    // An eye infinitely far back along the view direction.
    if (!nodes_.empty()) traverse(0, [&](const Node& n) { return -glm::dot(n.normal, viewDirection); }, order);
}

}  // namespace dovetail
