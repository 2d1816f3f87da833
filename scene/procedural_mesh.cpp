#include <cmath>

#include <glm/gtc/constants.hpp>

#include "scene/procedural.h"

namespace dovetail {
namespace {

struct MeshBuilder {
    Mesh& mesh;
    void triangle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                  const glm::dvec3& na, const glm::dvec3& nb, const glm::dvec3& nc) {
        mesh.positions.insert(mesh.positions.end(), {a, b, c});
        mesh.normals.insert(mesh.normals.end(), {glm::vec3(na), glm::vec3(nb), glm::vec3(nc)});
    }
    // Quad a b c d counter-clockwise seen from outside.
    void quad(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d,
              const glm::dvec3& na, const glm::dvec3& nb, const glm::dvec3& nc,
              const glm::dvec3& nd) {
        triangle(a, b, c, na, nb, nc);
        triangle(a, c, d, na, nc, nd);
    }
};

// A surface of revolution sampled on a (u, v) grid; `point` and `normal` map
// it. u wraps around: the seam's vertices are the very same numbers on both
// sides, so neighbours share edges exactly (a closed mesh stays closed).
template <typename Point, typename Normal>
void gridSurface(MeshBuilder& builder, int uCount, int vCount, Point point, Normal normal) {
    for (int v = 0; v < vCount; ++v)
        for (int u = 0; u < uCount; ++u) {
            int next = (u + 1) % uCount;
            glm::dvec3 p00 = point(u, v), p10 = point(next, v), p11 = point(next, v + 1),
                       p01 = point(u, v + 1);
            glm::dvec3 n00 = normal(u, v), n10 = normal(next, v), n11 = normal(next, v + 1),
                       n01 = normal(u, v + 1);
            // Skip the degenerate half of quads that touch a pole.
            if (glm::length(p10 - p00) > 1e-12)
                builder.triangle(p00, p10, p11, n00, n10, n11);
            if (glm::length(p11 - p01) > 1e-12)
                builder.triangle(p00, p11, p01, n00, n11, n01);
        }
}

}  // namespace

void generateMesh(const ProceduralMesh& d, Mesh& mesh) {
    mesh.positions.clear();
    mesh.normals.clear();
    MeshBuilder builder{mesh};
    const double pi = glm::pi<double>();
    switch (d.shape) {
        case MeshShape::Quad: {
            glm::dvec3 h = 0.5 * d.size;
            glm::dvec3 n(0, 0, 1);
            builder.quad({-h.x, -h.y, 0}, {h.x, -h.y, 0}, {h.x, h.y, 0}, {-h.x, h.y, 0}, n, n, n, n);
            break;
        }
        case MeshShape::Box: {
            glm::dvec3 h = 0.5 * d.size;
            for (int axis = 0; axis < 3; ++axis)
                for (int sign = -1; sign <= 1; sign += 2) {
                    glm::dvec3 n(0.0);
                    n[axis] = sign;
                    glm::dvec3 u(0.0), v(0.0);
                    u[(axis + 1) % 3] = h[(axis + 1) % 3];
                    v[(axis + 2) % 3] = h[(axis + 2) % 3];
                    if (sign < 0) std::swap(u, v);
                    glm::dvec3 c = n * h;
                    builder.quad(c - u - v, c + u - v, c + u + v, c - u + v, n, n, n, n);
                }
            break;
        }
        case MeshShape::Sphere: {
            auto direction = [&](int u, int v) {
                if (v == 0 || v == d.rings) return glm::dvec3(0.0, 0.0, v == 0 ? -1.0 : 1.0);  // exact poles
                double phi = 2 * pi * u / d.segments, theta = pi * v / d.rings;
                return glm::dvec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                                  -std::cos(theta));
            };
            gridSurface(builder, d.segments, d.rings,
                        [&](int u, int v) { return d.radius * direction(u, v); }, direction);
            break;
        }
        case MeshShape::Cylinder: {
            auto radial = [&](int u) {
                double phi = 2 * pi * u / d.segments;
                return glm::dvec3(std::cos(phi), std::sin(phi), 0.0);
            };
            double h = 0.5 * d.height;
            gridSurface(builder, d.segments, 1,
                        [&](int u, int v) { return d.radius * radial(u) + glm::dvec3(0, 0, v ? h : -h); },
                        [&](int u, int) { return radial(u); });
            for (int u = 0; u < d.segments; ++u) {
                glm::dvec3 a = d.radius * radial(u), b = d.radius * radial((u + 1) % d.segments);
                glm::dvec3 top(0, 0, h), up(0, 0, 1);
                builder.triangle(top, a + top, b + top, up, up, up);
                builder.triangle(-top, b - top, a - top, -up, -up, -up);
            }
            break;
        }
        case MeshShape::Torus: {
            auto frame = [&](int u, int v, bool wantNormal) {
                double phi = 2 * pi * u / d.segments, theta = 2 * pi * (v % d.rings) / d.rings;
                glm::dvec3 radial(std::cos(phi), std::sin(phi), 0.0);
                glm::dvec3 normal = std::cos(theta) * radial + glm::dvec3(0, 0, std::sin(theta));
                return wantNormal ? normal : d.radius * radial + d.tubeRadius * normal;
            };
            gridSurface(builder, d.segments, d.rings,
                        [&](int u, int v) { return frame(u, v, false); },
                        [&](int u, int v) { return frame(u, v, true); });
            break;
        }
    }
}

}  // namespace dovetail
