#include "render/reference/reference_renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>

#include <glm/gtc/matrix_inverse.hpp>

#include "render/frame_view.h"
#include "render/reference/triangle_bvh.h"
#include "render/shown_objects.h"
#include "scene/view_ray.h"

namespace dovetail {

bool parseReferenceMode(const std::string& name, ReferenceMode& mode) {
    if (name == "exact") mode = ReferenceMode::Exact;
    else if (name == "slab") mode = ReferenceMode::Slab;
    else return false;
    return true;
}

std::vector<glm::dvec2> samplePositions(int samples) {
    if (samples <= 1) return {{0.5, 0.5}};
    if (samples == 4)  // the standard 4x pattern (Direct3D, used by Mesa)
        return {{0.375, 0.125}, {0.875, 0.375}, {0.125, 0.625}, {0.625, 0.875}};
    int side = static_cast<int>(std::ceil(std::sqrt(double(samples))));
    std::vector<glm::dvec2> positions;
    for (int y = 0; y < side; ++y)
        for (int x = 0; x < side; ++x) positions.push_back({(x + 0.5) / side, (y + 0.5) / side});
    return positions;
}

namespace {

struct SceneTriangle {
    uint32_t mesh;
    uint32_t triangle;  // within the mesh
};

// One volume seen along a ray, in its index space.
struct VolumeOnRay {
    glm::dvec3 origin, direction;  // index coordinates at t = 0 and per unit t
    double tEnter, tExit;
};

class Tracer {
public:
    Tracer(const Scene& scene, const ReferenceOptions& options) : scene_(scene), options_(options) {
        view_ = makeFrameView(scene, scene.render.width, scene.render.height);
        frame_ = eyeFrame(scene.camera);
        for (size_t m = 0; m < scene.meshes.size(); ++m) {
            const Mesh& mesh = scene.meshes[m];
            if (!drawn(mesh)) continue;
            glm::dmat3 normalMatrix = glm::inverseTranspose(glm::dmat3(mesh.transform));
            for (size_t t = 0; t < mesh.triangleCount(); ++t) {
                for (int c = 0; c < 3; ++c) {
                    worldVertices_.push_back(glm::dvec3(mesh.transform * glm::dvec4(mesh.positions[3 * t + c], 1.0)));
                    glm::dvec3 n = mesh.normals.empty() ? glm::dvec3(0, 0, 1) : glm::dvec3(mesh.normals[3 * t + c]);
                    worldNormals_.push_back(normalMatrix * n);
                }
                triangles_.push_back({static_cast<uint32_t>(m), static_cast<uint32_t>(t)});
            }
        }
        bvh_.build(worldVertices_);
        for (const Volume& volume : scene.volumes) worldToIndex_.push_back(glm::inverse(volume.indexToWorld()));
        setUpSlices();
    }

    glm::dvec3 tracePixel(int x, int y, std::vector<RayHit>& hits) const {
        std::vector<glm::dvec2> positions = samplePositions(scene_.render.msaa);
        glm::dvec3 sum(0.0);
        for (const glm::dvec2& p : positions)
            sum += traceSample(x + p.x + options_.sampleOffset.x, y + p.y + options_.sampleOffset.y, hits);
        return sum / double(positions.size());
    }

private:
    // The slice planes of the GL renderer, from the same definition
    // (slab_layout.h): N equal intervals over the volumes' depth range, cut at
    // the near plane, slices at the midpoints.
    void setUpSlices() {
        if (scene_.volumes.empty()) return;
        double low = std::numeric_limits<double>::max(), high = -low;
        bool any = false;
        for (const Volume& volume : scene_.volumes) {
            if (!contributes(volume)) continue;
            any = true;
            for (const glm::dvec3& corner : volume.worldCorners()) {
                double d = view_.depth(corner);
                low = std::min(low, d);
                high = std::max(high, d);
            }
        }
        if (!any) return;
        double front = view_.orthographic ? low : std::max(low, view_.nearDepth * (1.0 + 1e-6));
        if (!(high > front)) return;
        sliceCount_ = scene_.render.slices;
        sliceBack_ = high;
        sliceSpacing_ = (high - front) / sliceCount_;
        volumeFront_ = front;
    }

    glm::dvec3 traceSample(double px, double py, std::vector<RayHit>& hits) const {
        const Ray ray = pixelRay(scene_.camera, scene_.render.width, scene_.render.height, px, py);
        const glm::dvec3 origin = ray.origin, direction = ray.direction;
        double tNear, tFar;
        if (view_.orthographic) {
            tNear = view_.nearDepth;
            tFar = view_.farDepth;
        } else {
            double cosine = glm::dot(direction, frame_.forward);
            tNear = view_.nearDepth / cosine;
            tFar = view_.farDepth / cosine;
        }
        double depthPerT = glm::dot(direction, frame_.forward);

        hits.clear();
        bvh_.intersectAll(origin, direction, tNear, tFar, hits);
        std::sort(hits.begin(), hits.end(), [&](const RayHit& a, const RayHit& b) {
            if (a.t != b.t) return a.t < b.t;
            const SceneTriangle &ta = triangles_[a.triangle], &tb = triangles_[b.triangle];
            return ta.mesh != tb.mesh ? ta.mesh < tb.mesh : ta.triangle < tb.triangle;
        });
        // Two triangles of one mesh hit at one distance meet at an edge the ray
        // passes through: that is one surface point, composited once.
        hits.erase(std::unique(hits.begin(), hits.end(),
                               [&](const RayHit& a, const RayHit& b) {
                                   return triangles_[a.triangle].mesh == triangles_[b.triangle].mesh &&
                                          std::abs(a.t - b.t) <= 1e-9 * std::max(1.0, std::abs(a.t));
                               }),
                   hits.end());

        VolumeOnRay volumes[16];
        size_t volumeCount = std::min<size_t>(scene_.volumes.size(), 16);
        for (size_t i = 0; i < volumeCount; ++i) volumes[i] = volumeOnRay(i, origin, direction, tNear, tFar);

        glm::dvec3 color(0.0);
        double transmittance = 1.0;
        double t = volumeStartT(tNear, depthPerT, origin);
        int nextSlice = 0;  // slab mode: slices run front to back from the last one
        if (options_.mode == ReferenceMode::Slab) nextSlice = sliceCount_ - 1;
        for (const RayHit& hit : hits) {
            integrate(volumes, volumeCount, origin, direction, depthPerT, t, hit.t, nextSlice, color,
                      transmittance, false);
            t = hit.t;
            glm::dvec4 surface = shade(hit, direction);
            color += transmittance * glm::dvec3(surface) * surface.a;
            transmittance *= 1.0 - surface.a;
            if (transmittance < options_.transmittanceCutoff) return color;
        }
        integrate(volumes, volumeCount, origin, direction, depthPerT, t, tFar, nextSlice, color, transmittance, true);
        return color + transmittance * scene_.background;
    }

    double volumeStartT(double tNear, double depthPerT, const glm::dvec3& origin) const {
        // GL sees no medium in front of the first slice interval's front.
        double depthAtOrigin = glm::dot(origin - frame_.eye, frame_.forward);
        return std::max(tNear, (volumeFront_ - depthAtOrigin) / depthPerT);
    }

    VolumeOnRay volumeOnRay(size_t i, const glm::dvec3& origin, const glm::dvec3& direction, double tNear,
                            double tFar) const {
        const Volume& volume = scene_.volumes[i];
        VolumeOnRay r;
        r.origin = glm::dvec3(worldToIndex_[i] * glm::dvec4(origin, 1.0));
        r.direction = glm::dvec3(worldToIndex_[i] * glm::dvec4(direction, 0.0));
        r.tEnter = tNear;
        r.tExit = tFar;
        if (!contributes(volume)) r.tEnter = r.tExit + 1;  // never entered: the ray meets no medium of it
        for (int a = 0; a < 3; ++a) {
            double low = -0.5, high = volume.dims[a] - 0.5;
            if (std::abs(r.direction[a]) < 1e-300) {
                if (r.origin[a] < low || r.origin[a] > high) r.tEnter = r.tExit + 1;
                continue;
            }
            double t0 = (low - r.origin[a]) / r.direction[a], t1 = (high - r.origin[a]) / r.direction[a];
            if (t0 > t1) std::swap(t0, t1);
            r.tEnter = std::max(r.tEnter, t0);
            r.tExit = std::min(r.tExit, t1);
        }
        return r;
    }

    // Extinction per mm and extinction-weighted emission at ray parameter t.
    void medium(const VolumeOnRay* volumes, size_t count, double t, double& sigma, glm::dvec3& emission) const {
        sigma = 0.0;
        emission = glm::dvec3(0.0);
        for (size_t i = 0; i < count; ++i) {
            if (t < volumes[i].tEnter || t > volumes[i].tExit) continue;
            const Volume& volume = scene_.volumes[i];
            if (!contributes(volume)) continue;
            bool inside = false;
            double scalar = volume.sampleIndex(volumes[i].origin + volumes[i].direction * t, inside);
            if (!inside) continue;
            glm::dvec4 rgba = volume.transfer.evaluate(scalar);
            double s = extinctionFromOpacity(rgba.a, volume.transfer.unitDistance) * extinctionScale(volume);
            sigma += s;
            emission += s * glm::dvec3(rgba);
        }
    }

    // Composites the medium over [t0, t1), front to back.
    void integrate(const VolumeOnRay* volumes, size_t count, const glm::dvec3& origin, const glm::dvec3&,
                   double depthPerT, double t0, double t1, int& nextSlice, glm::dvec3& color,
                   double& transmittance, bool last) const {
        if (count == 0 || transmittance < options_.transmittanceCutoff) return;
        if (options_.mode == ReferenceMode::Slab) {
            // Slices whose plane the ray meets in [t0, t1): a polygon exactly
            // on slice k's plane lies behind it (bucket [D_k, D_k-1)).
            double depthAtOrigin = glm::dot(origin - frame_.eye, frame_.forward);
            double rayLength = sliceSpacing_ / depthPerT;
            while (nextSlice >= 0) {
                double sliceDepth = sliceBack_ - (nextSlice + 0.5) * sliceSpacing_;
                double t = (sliceDepth - depthAtOrigin) / depthPerT;
                // A slice at the polygon's own depth comes first, front to back.
                if (!last && t > t1 + 1e-9 * std::max(1.0, std::abs(t1))) break;
                double sigma;
                glm::dvec3 emission;
                medium(volumes, count, t, sigma, emission);
                if (sigma > 0) {
                    double alpha = -std::expm1(-sigma * rayLength);
                    color += transmittance * emission / sigma * alpha;
                    transmittance *= 1.0 - alpha;
                }
                --nextSlice;
                if (transmittance < options_.transmittanceCutoff) return;
            }
            return;
        }
        // Exact: midpoint rule on equal sub-steps no longer than the step.
        double enter = 1e300, exit = -1e300;
        for (size_t i = 0; i < count; ++i) {
            enter = std::min(enter, volumes[i].tEnter);
            exit = std::max(exit, volumes[i].tExit);
        }
        double a = std::max(t0, enter), b = std::min(t1, exit);
        if (!(b > a)) return;
        double step = options_.stepFraction * sliceSpacing_ / depthPerT;
        int steps = std::max(1, static_cast<int>(std::ceil((b - a) / step)));
        double h = (b - a) / steps;
        for (int i = 0; i < steps; ++i) {
            double sigma;
            glm::dvec3 emission;
            medium(volumes, count, a + (i + 0.5) * h, sigma, emission);
            if (sigma <= 0) continue;
            double alpha = -std::expm1(-sigma * h);
            color += transmittance * emission / sigma * alpha;
            transmittance *= 1.0 - alpha;
            if (transmittance < options_.transmittanceCutoff) return;
        }
    }

    // Colour (not premultiplied) and opacity of a surface hit, as the GL shader shades it.
    glm::dvec4 shade(const RayHit& hit, const glm::dvec3& direction) const {
        const SceneTriangle& triangle = triangles_[hit.triangle];
        const Mesh& mesh = scene_.meshes[triangle.mesh];
        glm::dvec3 rgb(mesh.color);
        if (mesh.lit) {
            const glm::dvec3* n = &worldNormals_[3 * hit.triangle];
            glm::dvec3 normal = glm::normalize((1.0 - hit.u - hit.v) * n[0] + hit.u * n[1] + hit.v * n[2]);
            rgb *= 0.3 + 0.7 * std::abs(glm::dot(normal, -direction));
        }
        double alpha = mesh.translucent() ? mesh.color.a : 1.0;
        return glm::dvec4(rgb, alpha);
    }

    const Scene& scene_;
    ReferenceOptions options_;
    FrameView view_;
    EyeFrame frame_;
    std::vector<glm::dvec3> worldVertices_, worldNormals_;
    std::vector<SceneTriangle> triangles_;
    std::vector<glm::dmat4> worldToIndex_;
    TriangleBvh bvh_;
    int sliceCount_ = 0;
    double sliceBack_ = 0, sliceSpacing_ = 1, volumeFront_ = -1e300;
};

}  // namespace

Image renderReference(const Scene& scene, const ReferenceOptions& options) {
    Tracer tracer(scene, options);
    Image image(scene.render.width, scene.render.height);
    int threads = options.threads > 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency());
    std::vector<std::thread> workers;
    for (int w = 0; w < threads; ++w)
        workers.emplace_back([&, w] {
            std::vector<RayHit> hits;
            for (int y = w; y < image.height; y += threads)
                for (int x = 0; x < image.width; ++x)
                    image.at(x, y) = glm::vec4(glm::vec3(tracer.tracePixel(x, y, hits)), 1.0f);
        });
    for (std::thread& worker : workers) worker.join();
    return image;
}

}  // namespace dovetail
