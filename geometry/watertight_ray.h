#pragma once
// The watertight ray-triangle test of Woop, Benthin and Wald (JCGT 2013),
// in double precision. The ray is moved to the origin and sheared so that it
// runs along +z; every vertex is transformed once, the same way for every
// triangle it belongs to, and the 2D edge functions of the triangle around
// the origin decide the hit. Their signs are computed exactly (from the
// transformed vertices), so the two triangles of a shared edge always see the
// ray on opposite sides of it: no ray slips between neighbours. A ray exactly
// on an edge (an edge function exactly zero) belongs to one of the two
// triangles by a tie rule on the edge's direction, like the rasteriser's
// top-left rule: a ray through a shared edge or vertex hits once.
#include <glm/glm.hpp>

namespace dovetail {

class WatertightRay {
public:
    WatertightRay(const glm::dvec3& origin, const glm::dvec3& direction);

    // True if the ray hits the triangle at a distance t in (tMin, tMax), t in
    // units of `direction`; u and v are the barycentric weights of p1 and p2.
    // Triangles of zero area seen along the ray hit nothing.
    bool intersect(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2, double tMin, double tMax,
                   double& t, double& u, double& v) const;

private:
    glm::dvec3 origin_;
    int kx_ = 0, ky_ = 1, kz_ = 2;  // the axes the ray's frame takes x, y and z from
    double shearX_ = 0, shearY_ = 0, scaleZ_ = 1;
};

// The sign of a * b - c * d, exact for any doubles (no overflow or underflow):
// where rounding could flip it, it is computed with fused multiply-adds.
double exactSignDifferenceOfProducts(double a, double b, double c, double d);

}  // namespace dovetail
