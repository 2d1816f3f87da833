#include "geometry/watertight_ray.h"

#include <cfloat>
#include <cmath>

namespace dovetail {

double exactSignDifferenceOfProducts(double a, double b, double c, double d) {
    double ab = a * b, cd = c * d, difference = ab - cd;
    // Each of the three roundings errs by at most half an ulp: past twice
    // DBL_EPSILON of the terms' size the sign is the exact one.
    if (std::abs(difference) > 2 * DBL_EPSILON * (std::abs(ab) + std::abs(cd))) return difference;
    // Kahan's difference of products: within 2 ulp of the exact value, so of
    // its sign, and zero only where a b = c d exactly.
    double error = std::fma(-c, d, cd);  // cd - c d, exactly
    return std::fma(a, b, -cd) + error;
}

WatertightRay::WatertightRay(const glm::dvec3& origin, const glm::dvec3& direction) : origin_(origin) {
    glm::dvec3 size = glm::abs(direction);
    kz_ = size.x > size.y ? (size.x > size.z ? 0 : 2) : (size.y > size.z ? 1 : 2);
    // Both facings hit, so the frame need not keep the triangles' winding.
    kx_ = (kz_ + 1) % 3;
    ky_ = (kx_ + 1) % 3;
    shearX_ = direction[kx_] / direction[kz_];
    shearY_ = direction[ky_] / direction[kz_];
    scaleZ_ = 1.0 / direction[kz_];
}

namespace {

// An edge from `start` to `end` whose line passes exactly through the ray
// belongs to the triangle on one side of it only: the side is named by the
// edge's direction with the triangle on its right (orientation: the sign of
// the triangle's determinant). The two triangles of an edge see opposite
// directions, and exactly one of two opposite directions lies in the half-open
// half-plane below. Around a shared vertex the directions of the fan's edges
// enter and leave that half-plane once, so one triangle of the fan owns it.
// The differences are exact in sign, so the rule holds bit for bit.
bool ownsEdge(const glm::dvec2& start, const glm::dvec2& end, double orientation) {
    double dx = end.x - start.x, dy = end.y - start.y;
    if (orientation < 0) {
        dx = -dx;
        dy = -dy;
    }
    return dy > 0 || (dy == 0 && dx > 0);
}

}  // namespace

bool WatertightRay::intersect(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2, double tMin,
                              double tMax, double& t, double& u, double& v) const {
    const glm::dvec3 a = p0 - origin_, b = p1 - origin_, c = p2 - origin_;
    const glm::dvec2 a2(a[kx_] - shearX_ * a[kz_], a[ky_] - shearY_ * a[kz_]);
    const glm::dvec2 b2(b[kx_] - shearX_ * b[kz_], b[ky_] - shearY_ * b[kz_]);
    const glm::dvec2 c2(c[kx_] - shearX_ * c[kz_], c[ky_] - shearY_ * c[kz_]);
    // Edge functions of the edges b->c, c->a and a->b at the ray: twice the
    // signed areas of the triangles the ray forms with each edge.
    double edgeBc = exactSignDifferenceOfProducts(c2.x, b2.y, c2.y, b2.x);
    double edgeCa = exactSignDifferenceOfProducts(a2.x, c2.y, a2.y, c2.x);
    double edgeAb = exactSignDifferenceOfProducts(b2.x, a2.y, b2.y, a2.x);
    // Both facings hit: the ray must be on the same side of all three edges.
    if ((edgeBc < 0 || edgeCa < 0 || edgeAb < 0) && (edgeBc > 0 || edgeCa > 0 || edgeAb > 0)) return false;
    double determinant = edgeBc + edgeCa + edgeAb;
    if (determinant == 0) return false;  // no area seen along the ray
    if (edgeBc == 0 && !ownsEdge(b2, c2, determinant)) return false;
    if (edgeCa == 0 && !ownsEdge(c2, a2, determinant)) return false;
    if (edgeAb == 0 && !ownsEdge(a2, b2, determinant)) return false;
    double distance =
        (edgeBc * a[kz_] + edgeCa * b[kz_] + edgeAb * c[kz_]) * scaleZ_ / determinant;
    if (!(distance > tMin && distance < tMax)) return false;
    t = distance;
    u = edgeCa / determinant;
    v = edgeAb / determinant;
    return true;
}

}  // namespace dovetail
