#include "geometry/closest_point.h"

#include <algorithm>

namespace dovetail {

glm::dvec3 closestPointOnTriangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
    double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) return a;  // vertex region a
    glm::dvec3 bp = p - b;
    double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return b;  // vertex region b
    double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));  // edge ab
    glm::dvec3 cp = p - c;
    double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return c;  // vertex region c
    double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));  // edge ac
    double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)  // edge bc
        return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    double sum = va + vb + vc;
    if (!(sum > 0)) {  // degenerate: the nearest of the three edges
        glm::dvec3 best = a;
        double bestDistance = glm::dot(ap, ap);
        for (auto [from, to] : {std::pair{a, b}, {b, c}, {c, a}}) {
            glm::dvec3 edge = to - from;
            double length = glm::dot(edge, edge);
            double t = length > 0 ? std::clamp(glm::dot(p - from, edge) / length, 0.0, 1.0) : 0.0;
            glm::dvec3 q = from + t * edge;
            double d = glm::dot(p - q, p - q);
            if (d < bestDistance) bestDistance = d, best = q;
        }
        return best;
    }
    double v = vb / sum, w = vc / sum;  // inside the face
    return a + ab * v + ac * w;
}

double squaredDistanceToBox(const glm::dvec3& p, const glm::dvec3& low, const glm::dvec3& high) {
    glm::dvec3 outside = glm::max(glm::max(low - p, p - high), glm::dvec3(0.0));
    return glm::dot(outside, outside);
}

}  // namespace dovetail
