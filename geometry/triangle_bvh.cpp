#include "geometry/triangle_bvh.h"

#include "geometry/closest_point.h"
#include "geometry/watertight_ray.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dovetail {

void TriangleBvh::build(const std::vector<glm::dvec3>& vertices) {
    vertices_ = vertices;
    size_t count = vertices.size() / 3;
    order_.resize(count);
    centroids_.resize(count);
    for (size_t t = 0; t < count; ++t) {
        order_[t] = static_cast<uint32_t>(t);
        centroids_[t] = (vertices[3 * t] + vertices[3 * t + 1] + vertices[3 * t + 2]) / 3.0;
    }
    nodes_.clear();
    nodes_.reserve(2 * count + 1);
    if (count) buildNode(0, static_cast<uint32_t>(count));
}

uint32_t TriangleBvh::buildNode(uint32_t first, uint32_t count) {
    uint32_t index = static_cast<uint32_t>(nodes_.size());
    nodes_.push_back({});
    Node node;
    node.low = glm::dvec3(std::numeric_limits<double>::max());
    node.high = -node.low;
    glm::dvec3 centroidLow = node.low, centroidHigh = node.high;
    for (uint32_t i = first; i < first + count; ++i) {
        uint32_t t = order_[i];
        for (int c = 0; c < 3; ++c) {
            node.low = glm::min(node.low, vertices_[3 * t + c]);
            node.high = glm::max(node.high, vertices_[3 * t + c]);
        }
        centroidLow = glm::min(centroidLow, centroids_[t]);
        centroidHigh = glm::max(centroidHigh, centroids_[t]);
    }
    if (count <= 4) {
        node.first = first;
        node.count = count;
        nodes_[index] = node;
        return index;
    }
    glm::dvec3 extent = centroidHigh - centroidLow;
    int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
    uint32_t middle = first + count / 2;
    std::nth_element(order_.begin() + first, order_.begin() + middle, order_.begin() + first + count,
                     [&](uint32_t a, uint32_t b) { return centroids_[a][axis] < centroids_[b][axis]; });
    node.left = buildNode(first, middle - first);
    node.right = buildNode(middle, first + count - middle);
    nodes_[index] = node;
    return index;
}

void TriangleBvh::intersectAll(const glm::dvec3& origin, const glm::dvec3& direction, double tMin, double tMax,
                               std::vector<RayHit>& hits) const {
    if (nodes_.empty()) return;
    const WatertightRay ray(origin, direction);
    glm::dvec3 inverse = 1.0 / direction;  // infinities for axis-parallel rays are fine here
    uint32_t stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = nodes_[stack[--top]];
        // Slab test against the node's box.
        double near = tMin, far = tMax;
        bool missed = false;
        for (int a = 0; a < 3 && !missed; ++a) {
            double t0 = (node.low[a] - origin[a]) * inverse[a];
            double t1 = (node.high[a] - origin[a]) * inverse[a];
            if (std::isnan(t0) || std::isnan(t1)) {  // origin on a flat box's plane, parallel ray
                if (origin[a] < node.low[a] || origin[a] > node.high[a]) missed = true;
                continue;
            }
            if (t0 > t1) std::swap(t0, t1);
            near = std::max(near, t0);
            far = std::min(far, t1 * (1.0 + 1e-12));
            if (near > far) missed = true;
        }
        if (missed) continue;
        if (node.count == 0) {
            stack[top++] = node.left;
            stack[top++] = node.right;
            continue;
        }
        for (uint32_t i = node.first; i < node.first + node.count; ++i) {
            uint32_t t = order_[i];
            RayHit hit;
            if (ray.intersect(vertices_[3 * t], vertices_[3 * t + 1], vertices_[3 * t + 2], tMin, tMax, hit.t, hit.u,
                              hit.v)) {
                hit.triangle = t;
                hits.push_back(hit);
            }
        }
    }
}

glm::dvec3 TriangleBvh::closestPointOf(const glm::dvec3& p, uint32_t triangle) const {
    return closestPointOnTriangle(p, vertices_[3 * triangle], vertices_[3 * triangle + 1], vertices_[3 * triangle + 2]);
}

NearestPoint TriangleBvh::nearestPoint(const glm::dvec3& p, double maxDistance) const {
    NearestPoint nearest;
    if (nodes_.empty()) return nearest;
    double best = maxDistance * maxDistance;
    uint32_t stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = nodes_[stack[--top]];
        if (squaredDistanceToBox(p, node.low, node.high) > best) continue;
        if (node.count == 0) {
            // The nearer child last, so it is searched first.
            double left = squaredDistanceToBox(p, nodes_[node.left].low, nodes_[node.left].high);
            double right = squaredDistanceToBox(p, nodes_[node.right].low, nodes_[node.right].high);
            stack[top++] = left < right ? node.right : node.left;
            stack[top++] = left < right ? node.left : node.right;
            continue;
        }
        for (uint32_t i = node.first; i < node.first + node.count; ++i) {
            uint32_t t = order_[i];
            glm::dvec3 q = closestPointOnTriangle(p, vertices_[3 * t], vertices_[3 * t + 1], vertices_[3 * t + 2]);
            double d = glm::dot(q - p, q - p);
            if (d <= best) {
                best = d;
                nearest = {q, 0.0, t, true};
            }
        }
    }
    if (nearest.found) nearest.distance = glm::length(nearest.point - p);
    return nearest;
}

}  // namespace dovetail
