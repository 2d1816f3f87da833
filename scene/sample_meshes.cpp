#include "scene/sample_meshes.h"

#include <cmath>

#include <glm/gtc/constants.hpp>

namespace dovetail {
namespace {

void addTriangle(Mesh& mesh, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    mesh.positions.insert(mesh.positions.end(), {a, b, c});
}
void addQuad(Mesh& mesh, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
    addTriangle(mesh, a, b, c);
    addTriangle(mesh, a, c, d);
}

// The angle of corner i of `segments` around a ring; corner `segments` is
// corner 0 again, bit for bit (sin 2 pi is not 0 in double): the seam welds.
double ringAngle(int i, int segments) { return 2.0 * glm::pi<double>() * (i % segments) / segments; }

// A ring of a surface of revolution about z: radius r at height z.
glm::dvec3 onRing(double r, double z, int i, int segments) {
    double phi = ringAngle(i, segments);
    return {r * std::cos(phi), r * std::sin(phi), z};
}

}  // namespace

Mesh cranialPlate(double radius, double halfAngleDegrees, double thickness, int rings, int segments) {
    Mesh mesh;
    mesh.name = "cranial plate";
    double half = glm::radians(halfAngleDegrees);
    auto point = [&](double r, int ring, int i) {
        double theta = half * ring / rings, phi = ringAngle(i, segments);
        glm::dvec3 d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
        return r * d - glm::dvec3(0, 0, radius);  // the outer cap's top at the origin
    };
    double inner = radius - thickness;
    for (int i = 0; i < segments; ++i) {  // about the pole, where ring 0 is one point: triangles
        addTriangle(mesh, point(radius, 0, 0), point(radius, 1, i), point(radius, 1, i + 1));
        addTriangle(mesh, point(inner, 0, 0), point(inner, 1, i + 1), point(inner, 1, i));
    }
    for (int ring = 1; ring < rings; ++ring)
        for (int i = 0; i < segments; ++i) {
            addQuad(mesh, point(radius, ring, i), point(radius, ring + 1, i), point(radius, ring + 1, i + 1),
                    point(radius, ring, i + 1));
            addQuad(mesh, point(inner, ring, i), point(inner, ring, i + 1), point(inner, ring + 1, i + 1),
                    point(inner, ring + 1, i));
        }
    for (int i = 0; i < segments; ++i)  // the rim
        addQuad(mesh, point(radius, rings, i), point(inner, rings, i), point(inner, rings, i + 1),
                point(radius, rings, i + 1));
    computeSmoothNormals(mesh);
    return mesh;
}

Mesh scalpel(double bladeLength, double handleLength) {
    Mesh mesh;
    mesh.name = "scalpel";
    // Blade: a curved, tapered plate in the x-y plane, tip at the origin, 0.6 mm
    // thick, a closed solid: faces outward, one corner at the tip, its end
    // against the handle closed.
    const int steps = 24;
    auto edge = [&](int k, bool upper, double z) {
        double t = double(k) / steps, x = bladeLength * t;
        double belly = 9.0 * std::sin(glm::pi<double>() * 0.5 * t);  // the cutting edge curves out
        double back = 2.0 * t;
        return glm::dvec3(x, k == 0 ? 0.0 : upper ? back : -belly, z);
    };
    for (int k = 0; k < steps; ++k) {
        for (double z : {0.3, -0.3}) {
            glm::dvec3 a = edge(k, true, z), b = edge(k + 1, true, z), c = edge(k + 1, false, z), d = edge(k, false, z);
            bool top = z > 0;
            if (k == 0) top ? addTriangle(mesh, a, c, b) : addTriangle(mesh, a, b, c);  // a == d: the tip
            else top ? addQuad(mesh, a, d, c, b) : addQuad(mesh, a, b, c, d);
        }
        addQuad(mesh, edge(k, true, 0.3), edge(k + 1, true, 0.3), edge(k + 1, true, -0.3), edge(k, true, -0.3));
        addQuad(mesh, edge(k, false, 0.3), edge(k, false, -0.3), edge(k + 1, false, -0.3), edge(k + 1, false, 0.3));
    }
    addQuad(mesh, edge(steps, true, 0.3), edge(steps, false, 0.3), edge(steps, false, -0.3), edge(steps, true, -0.3));
    // Handle: a tapered octagonal bar behind the blade.
    const int sides = 8, sections = 16;
    auto ring = [&](int s, int i) {
        double t = double(s) / sections;
        double r = 4.0 - 1.0 * t;
        double phi = ringAngle(i, sides);
        return glm::dvec3(bladeLength + handleLength * t, -3.0 + r * std::cos(phi), r * 0.45 * std::sin(phi));
    };
    for (int s = 0; s < sections; ++s)
        for (int i = 0; i < sides; ++i) addQuad(mesh, ring(s, i), ring(s, i + 1), ring(s + 1, i + 1), ring(s + 1, i));
    for (int i = 1; i + 1 < sides; ++i) {
        addTriangle(mesh, ring(0, 0), ring(0, i + 1), ring(0, i));
        addTriangle(mesh, ring(sections, 0), ring(sections, i), ring(sections, i + 1));
    }
    computeSmoothNormals(mesh);
    return mesh;
}

Mesh glassContainer(double radius, double height, double wall, int segments) {
    Mesh mesh;
    mesh.name = "glass container";
    double inner = radius - wall;
    for (int i = 0; i < segments; ++i) {
        // Faces outward of the glass itself: the inner wall towards the axis.
        addQuad(mesh, onRing(radius, 0, i, segments), onRing(radius, 0, i + 1, segments), onRing(radius, height, i + 1, segments), onRing(radius, height, i, segments));
        addQuad(mesh, onRing(inner, wall, i, segments), onRing(inner, height, i, segments), onRing(inner, height, i + 1, segments), onRing(inner, wall, i + 1, segments));
        addQuad(mesh, onRing(radius, height, i, segments), onRing(radius, height, i + 1, segments), onRing(inner, height, i + 1, segments), onRing(inner, height, i, segments));
        addTriangle(mesh, glm::dvec3(0, 0, 0), onRing(radius, 0, i + 1, segments), onRing(radius, 0, i, segments));
        addTriangle(mesh, glm::dvec3(0, 0, wall), onRing(inner, wall, i, segments), onRing(inner, wall, i + 1, segments));
    }
    computeSmoothNormals(mesh);
    return mesh;
}

Mesh containerLiquid(double radius, double level, int segments) {
    Mesh mesh;
    mesh.name = "liquid";
    double bottom = 2.5;  // clear of the glass bottom (2 mm thick)
    for (int i = 0; i < segments; ++i) {
        addQuad(mesh, onRing(radius, bottom, i, segments), onRing(radius, bottom, i + 1, segments), onRing(radius, level, i + 1, segments), onRing(radius, level, i, segments));
        addTriangle(mesh, glm::dvec3(0, 0, level), onRing(radius, level, i, segments), onRing(radius, level, i + 1, segments));
        addTriangle(mesh, glm::dvec3(0, 0, bottom), onRing(radius, bottom, i + 1, segments), onRing(radius, bottom, i, segments));
    }
    computeSmoothNormals(mesh);
    return mesh;
}

}  // namespace dovetail
