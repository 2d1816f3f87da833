#include "render/reference/reference_renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>

#include <glm/gtc/matrix_inverse.hpp>

#include "render/frame_view.h"
#include "render/reference/exact_volume_integration.h"
#include "geometry/triangle_bvh.h"
#include "render/preintegration_table.h"
#include "render/shown_objects.h"
#include "scene/view_ray.h"

namespace dovetail {

bool parseReferenceMode(const std::string& name, ReferenceMode& mode) {
    if (name == "exact") mode = ReferenceMode::Exact;
    else if (name == "slab") mode = ReferenceMode::Slab;
    else return false;
    return true;
}

namespace {

struct SceneTriangle {
    uint32_t mesh;
    uint32_t triangle;  // within the mesh
};

class Tracer {
public:
    Tracer(const Scene& scene, const ReferenceOptions& options)
        : scene_(scene), options_(options), exact_(scene.volumes, options.stepFraction, options.transmittanceCutoff) {
        // Contexts place (and count) samples their own way: no pattern is assumed.
        if (options_.samplePositions.empty()) {
            if (scene.render.msaa > 1)
                throw std::invalid_argument("the reference needs the GL context's sample positions for MSAA " +
                                            std::to_string(scene.render.msaa) + " (render/sample_positions.h)");
            options_.samplePositions = {{0.5, 0.5}};
        }
        if (scene.volumes.size() > kMaxVolumes)
            throw std::invalid_argument("a scene holds at most " + std::to_string(kMaxVolumes) + " volumes, this one " +
                                        std::to_string(scene.volumes.size()));
        view_ = makeFrameView(scene, scene.render.width, scene.render.height);
        frame_ = eyeFrame(scene.camera);
        for (size_t m = 0; m < scene.meshes.size(); ++m) {
            const Mesh& mesh = scene.meshes[m];
            if (!drawn(mesh)) continue;
            auto banded = options.vertexBands.find(mesh.id);
            if (banded != options.vertexBands.end() && !banded->second.values.empty() &&
                banded->second.values.size() != mesh.positions.size())
                throw std::invalid_argument("mesh '" + mesh.name + "': " +
                                            std::to_string(banded->second.values.size()) + " band values for " +
                                            std::to_string(mesh.positions.size()) + " vertices");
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
        setUpSlices();
        // The GL path's tables (render.preintegration), read the same way.
        if (options_.mode == ReferenceMode::Slab && scene.render.preintegration)
            for (const Volume& volume : scene.volumes) {
                glm::dvec2 range = volume.scalarRange();
                tables_.emplace_back(volume.transfer, range.x, range.y);
            }
    }

    glm::dvec3 tracePixel(int x, int y, std::vector<RayHit>& hits) const {
        glm::dvec3 sum(0.0);
        for (const glm::dvec2& p : options_.samplePositions)
            sum += traceSample(x + p.x + options_.sampleOffset.x, y + p.y + options_.sampleOffset.y, hits);
        return sum / double(options_.samplePositions.size());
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
        orderFrontToBack(hits);
        // Every hit counts, coincident triangles too, as GL draws them: a ray
        // through an edge two neighbours share hits one of them (watertight_ray.h).
        VolumeOnRay volumes[kMaxVolumes];
        size_t volumeCount = scene_.volumes.size();
        for (size_t i = 0; i < volumeCount; ++i) volumes[i] = exact_.onRay(i, origin, direction, tNear, tFar);

        glm::dvec3 color(0.0);
        double transmittance = 1.0;
        double t = volumeStartT(tNear, depthPerT, origin);
        int nextSlice = 0;  // slab mode: slices run front to back from the last one
        if (options_.mode == ReferenceMode::Slab) nextSlice = sliceCount_ - 1;
        if (!tables_.empty() && scene_.render.attenuationCorrection) {
            compositeRewrittenShares(volumes, volumeCount, origin, direction, depthPerT, hits, color, transmittance);
            return color + transmittance * scene_.background;
        }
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

    // Front to back. Layers at one depth have the scene's order (docs/scene-format.md):
    // the later mesh in front, and within a mesh the later triangle, as GL's
    // storage order paints them. One depth: within a billionth of the distance,
    // far above the rounding of a hit's distance in double (a few 1e-16 times
    // the ratio of the distance to the triangle's size) and far below what a
    // float depth tells apart (1e-7); the layers then share the nearest one's
    // distance.
    static void orderFrontToBack(std::vector<RayHit>& hits) {
        std::sort(hits.begin(), hits.end(), [](const RayHit& a, const RayHit& b) { return a.t < b.t; });
        for (size_t first = 0; first < hits.size();) {
            const double depth = hits[first].t, limit = depth + 1e-9 * std::abs(depth);
            size_t end = first + 1;
            while (end < hits.size() && hits[end].t <= limit) ++end;
            if (end - first > 1) {
                // Triangles are numbered mesh by mesh in scene order: later is larger.
                std::sort(hits.begin() + first, hits.begin() + end,
                          [](const RayHit& a, const RayHit& b) { return a.triangle > b.triangle; });
                for (size_t i = first; i < end; ++i) hits[i].t = depth;
            }
            first = end;
        }
    }

    double volumeStartT(double tNear, double depthPerT, const glm::dvec3& origin) const {
        // GL sees no medium in front of the first slice interval's front.
        double depthAtOrigin = glm::dot(origin - frame_.eye, frame_.forward);
        return std::max(tNear, (volumeFront_ - depthAtOrigin) / depthPerT);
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
            glm::dvec3 index = volumes[i].origin + volumes[i].direction * t;
            emission += s * (s > 0 ? exact_.emittedColor(volumes[i], i, index, glm::dvec3(rgba)) : glm::dvec3(rgba));
        }
    }

    // Composites the medium over [t0, t1), front to back.
    void integrate(const VolumeOnRay* volumes, size_t count, const glm::dvec3& origin, const glm::dvec3&,
                   double depthPerT, double t0, double t1, int& nextSlice, glm::dvec3& color,
                   double& transmittance, bool last) const {
        if (count == 0 || transmittance < options_.transmittanceCutoff) return;
        if (options_.mode == ReferenceMode::Slab && scene_.render.attenuationCorrection) {
            integrateShares(volumes, count, origin, depthPerT, t0, last ? 1e300 : t1, nextSlice, color,
                            transmittance);
            return;
        }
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
                if (!tables_.empty()) {
                    glm::dvec3 premultiplied;
                    double alpha = piece(volumes, count, t - 0.5 * rayLength, t + 0.5 * rayLength, premultiplied);
                    color += transmittance * premultiplied;
                    transmittance *= 1.0 - alpha;
                    sigma = 0.0;
                } else {
                    medium(volumes, count, t, sigma, emission);
                }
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
        exact_.integrate(volumes, t0, t1, color, transmittance);
    }

    // Slab mode with the attenuation correction, as the GL path intends it:
    // each slice's sample stands for the medium of its share of the ray (half
    // a slab either side of its plane, in depth), homogeneous. Composites the
    // parts of the shares that lie in [t0, t1) along the ray, front to back;
    // `share` is the slice whose share the ray is in, and a share that goes on
    // behind t1 is left for the next call. A hit inside a share so splits it
    // at the hit's distance along the ray, the part in front composited in
    // front of the hit and the rest behind it. The shares tile the volumes'
    // depth range, so in a homogeneous medium this is Beer-Lambert.
    void integrateShares(const VolumeOnRay* volumes, size_t count, const glm::dvec3& origin, double depthPerT,
                         double t0, double t1, int& share, glm::dvec3& color, double& transmittance) const {
        double depthAtOrigin = glm::dot(origin - frame_.eye, frame_.forward);
        auto tAtDepth = [&](double depth) { return (depth - depthAtOrigin) / depthPerT; };
        while (share >= 0) {
            double sliceDepth = sliceBack_ - (share + 0.5) * sliceSpacing_;
            double shareBack = tAtDepth(sliceDepth + 0.5 * sliceSpacing_);
            double front = std::max(t0, tAtDepth(sliceDepth - 0.5 * sliceSpacing_)), back = std::min(t1, shareBack);
            if (back > front) {
                double sigma;
                glm::dvec3 emission;
                medium(volumes, count, tAtDepth(sliceDepth), sigma, emission);
                if (sigma > 0) {
                    double alpha = -std::expm1(-sigma * (back - front));
                    color += transmittance * emission / sigma * alpha;
                    transmittance *= 1.0 - alpha;
                    if (transmittance < options_.transmittanceCutoff) return;
                }
            }
            if (shareBack > t1) return;
            --share;
        }
    }

    // Pre-integrated (render.preintegration): the piece of ray [tFront,
    // tBack] as GL composites it (preintegration_shader.h): cut into
    // render.preintegration_substeps equal ramps between the scalars at their
    // ends, clamped to the volume as GL's clamped texture reads them, each
    // ramp's medium the sum of the table means of the volumes whose box holds
    // the ramp's middle, composited front to back. Returns the opacity;
    // `premultiplied` the colour.
    double piece(const VolumeOnRay* volumes, size_t count, double tFront, double tBack,
                 glm::dvec3& premultiplied) const {
        auto indexAt = [&](size_t i, double t) { return volumes[i].origin + volumes[i].direction * t; };
        auto scalarAt = [&](size_t i, double t) {
            glm::dvec3 index = glm::clamp(indexAt(i, t), glm::dvec3(-0.5), glm::dvec3(scene_.volumes[i].dims) - 0.5);
            bool within = false;
            return scene_.volumes[i].sampleIndex(index, within);
        };
        double scale[kMaxVolumes], previous[kMaxVolumes];
        for (size_t i = 0; i < count; ++i) {
            scale[i] = contributes(scene_.volumes[i]) ? extinctionScale(scene_.volumes[i]) : 0.0;
            if (scale[i] > 0) previous[i] = scalarAt(i, tFront);
        }
        const int substeps = scene_.render.preintegrationSubsteps;
        const double stepLength = (tBack - tFront) / substeps;
        premultiplied = glm::dvec3(0.0);
        double transmittance = 1.0;
        for (int j = 1; j <= substeps; ++j) {
            const double t = tFront + (tBack - tFront) * j / substeps,
                         middle = tFront + (tBack - tFront) * (j - 0.5) / substeps;
            double sigma = 0.0;
            glm::dvec3 emission(0.0);
            for (size_t i = 0; i < count; ++i) {
                if (!(scale[i] > 0)) continue;
                const double next = scalarAt(i, t);
                bool inside = false;
                scene_.volumes[i].sampleIndex(indexAt(i, middle), inside);
                if (inside) {
                    glm::dvec4 mean = tables_[i].lookup(previous[i], next);
                    sigma += scale[i] * mean.a;
                    emission += scale[i] * glm::dvec3(mean);
                }
                previous[i] = next;
            }
            if (!(sigma > 0)) continue;
            const double alpha = -std::expm1(-sigma * stepLength);
            premultiplied += transmittance * emission / sigma * alpha;
            transmittance *= 1.0 - alpha;
        }
        return 1.0 - transmittance;
    }

    // Slab mode, corrected and pre-integrated: exactly what the GL path
    // composites. Each slice's whole share (half a slab either side of its
    // plane) is one pre-integrated medium W; a hit inside a share is the
    // fragment rewritten by the correction for the part M of the share on the
    // wrong side of it (polygon.frag), M pre-integrated from the scalars at
    // its own ends: a hit in front of the slice, drawn after it, as
    // (1 - a_M) c + a m_M; one behind it, drawn before it, as
    // (c - a m_M) / (1 - a_M). As maps on the colour below that is M c M^-1
    // and M^-1 c M (docs/design.md): in a homogeneous medium the split shares
    // of the unintegrated reference; with a ramp, M and the rest of W are no
    // longer two pieces of one ramp, so this and not the split is GL's image.
    void compositeRewrittenShares(const VolumeOnRay* volumes, size_t count, const glm::dvec3& origin,
                                  const glm::dvec3& direction, double depthPerT, const std::vector<RayHit>& hits,
                                  glm::dvec3& color, double& transmittance) const {
        const double depthAtOrigin = glm::dot(origin - frame_.eye, frame_.forward);
        auto tAtDepth = [&](double depth) { return (depth - depthAtOrigin) / depthPerT; };
        auto depthOf = [&](const RayHit& hit) { return depthAtOrigin + hit.t * depthPerT; };
        // The premultiplied medium of [tFront, tBack] and its opacity.
        auto piece = [&](double tFront, double tBack, glm::dvec3& premultiplied) {
            return this->piece(volumes, count, tFront, tBack, premultiplied);
        };
        // A hit, its colour rewritten for the medium m of opacity aM.
        auto compositeHit = [&](const RayHit& hit, const glm::dvec3& m, double aM, bool behindSlice) {
            glm::dvec4 surface = shade(hit, direction);
            glm::dvec3 c = glm::dvec3(surface) * surface.a;
            if (aM > 0) c = behindSlice ? (c - surface.a * m) / std::max(1.0 - aM, 1e-4) : (1.0 - aM) * c + surface.a * m;
            color += transmittance * c;
            transmittance *= 1.0 - surface.a;
        };
        const double cutoff = options_.transmittanceCutoff;
        glm::dvec3 m(0.0);
        size_t next = 0;
        for (; next < hits.size() && depthOf(hits[next]) < volumeFront_; ++next) {
            compositeHit(hits[next], m, 0.0, false);
            if (transmittance < cutoff) return;
        }
        for (int share = sliceCount_ - 1; share >= 0; --share) {
            const double sliceDepth = sliceBack_ - (share + 0.5) * sliceSpacing_;
            const double tFront = tAtDepth(sliceDepth - 0.5 * sliceSpacing_), tBack = tAtDepth(sliceDepth + 0.5 * sliceSpacing_);
            for (; next < hits.size() && depthOf(hits[next]) < sliceDepth; ++next) {
                double aM = piece(tFront, hits[next].t, m);
                compositeHit(hits[next], m, aM, false);
                if (transmittance < cutoff) return;
            }
            double aW = piece(tFront, tBack, m);
            color += transmittance * m;
            transmittance *= 1.0 - aW;
            for (; next < hits.size() && depthOf(hits[next]) < sliceDepth + 0.5 * sliceSpacing_; ++next) {
                double aM = piece(hits[next].t, tBack, m);
                compositeHit(hits[next], m, aM, true);
            }
            if (transmittance < cutoff) return;
        }
        for (; next < hits.size() && transmittance >= cutoff; ++next) compositeHit(hits[next], m, 0.0, false);
    }

    // Colour (not premultiplied) and opacity of a surface hit, as the GL shader shades it.
    glm::dvec4 shade(const RayHit& hit, const glm::dvec3& direction) const {
        const SceneTriangle& triangle = triangles_[hit.triangle];
        const Mesh& mesh = scene_.meshes[triangle.mesh];
        glm::dvec3 rgb(mesh.color);
        // Banded by the value interpolated at the hit, as polygon.frag does per sample.
        auto banded = options_.vertexBands.find(mesh.id);
        if (banded != options_.vertexBands.end() && !banded->second.values.empty()) {
            const float* v = &banded->second.values.at(3 * size_t(triangle.triangle));
            rgb = glm::dvec3(bandColor(banded->second, (1.0 - hit.u - hit.v) * v[0] + hit.u * v[1] + hit.v * v[2]));
        }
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
    TriangleBvh bvh_;
    ExactVolumeIntegration exact_;  // after options_: built from them
    int sliceCount_ = 0;
    double sliceBack_ = 0, sliceSpacing_ = 1, volumeFront_ = -1e300;
    std::vector<PreintegrationTable> tables_;  // slab mode with render.preintegration, per volume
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
