#include "render/slab_renderer.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <stdexcept>
#include <string>

#include "render/shown_objects.h"
#include "scene/scene_objects.h"

namespace dovetail {
namespace {

// Depths beyond any scene, standing in for the infinite ends of the outer buckets.
constexpr float kFarAway = 3.0e38f;

float finiteOrFar(double depth) {
    if (depth >= kFarAway) return kFarAway;
    if (depth <= -kFarAway) return -kFarAway;
    return static_cast<float>(depth);
}

double milliseconds(std::chrono::steady_clock::duration d) {
    return std::chrono::duration<double, std::milli>(d).count();
}

// The meshes drawOpaqueMeshes draws.
bool opaqueMeshDrawn(const Scene& scene, const MeshBuffers& meshes) {
    for (size_t m = 0; m < scene.meshes.size(); ++m)
        if (!scene.meshes[m].translucent() && drawn(scene.meshes[m]) && meshes.triangleCount(m)) return true;
    return false;
}

}  // namespace

SlabRenderer::SlabRenderer() {
    gl::GenVertexArrays(1, &emptyArray_);
    gl::GenVertexArrays(1, &sliceArray_);
    gl::GenBuffers(1, &sliceBuffer_);
    gl::BindVertexArray(sliceArray_);
    gl::BindBuffer(GL_ARRAY_BUFFER, sliceBuffer_);
    gl::EnableVertexAttribArray(0);
    gl::VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
    gl::BindVertexArray(0);
    stats_.renderer = reinterpret_cast<const char*>(gl::GetString(GL_RENDERER));
}

SlabRenderer::~SlabRenderer() {
    gl::DeleteVertexArrays(1, &emptyArray_);
    gl::DeleteVertexArrays(1, &sliceArray_);
    gl::DeleteBuffers(1, &sliceBuffer_);
}

void SlabRenderer::setScene(const Scene& scene) {
    if (scene.volumes.size() > kMaxVolumes)
        throw std::invalid_argument("a scene holds at most " + std::to_string(kMaxVolumes) + " volumes, this one " +
                                    std::to_string(scene.volumes.size()));
    GLint units = 0;  // one sampler per volume; OpenGL 4.5 guarantees kMaxVolumes
    gl::GetIntegerv(GL_MAX_TEXTURE_IMAGE_UNITS, &units);
    if (static_cast<GLint>(scene.volumes.size()) > units)
        throw std::runtime_error("this GL context can sample at most " + std::to_string(units) + " volumes at once");
    volumes_.upload(scene.volumes);
    meshes_.upload(scene.meshes);
    meshesUploaded();

    // The programs for the volumes that contribute now, rather than in the first frame.
    programCache_.reset(scene);
    programs_ = &programCache_.forScene(scene, volumes_, scene.render.preintegration);
    lists_.resetLayers();
    slices_.setScene(scene);
    bucketing_.resize(scene.meshes.size());
}

// The orderings' state that depends on the triangles (the bsp trees, the
// pieces after the meshes' triangles) is stale.
void SlabRenderer::meshesUploaded() {
    bspOrder_.meshesChanged();
    if (paperAssignment_) paperAssignment_->meshesChanged();
    extraTriangles_.owner = nullptr;
}

void SlabRenderer::setTransferHeadroom(int points) { programCache_.setTransferHeadroom(points); }

void SlabRenderer::updateTransferFunctions(const Scene& scene) {
    slices_.transferFunctionsChanged(scene);
    programCache_.transferFunctionsChanged(scene, volumes_);
}

void SlabRenderer::update(const Scene& scene, const ChangeReport& changes) {
    if (scene.meshes.size() != bucketing_.records().size() || scene.volumes.size() != volumes_.count()) {
        setScene(scene);  // objects came or went: not an edit of these
        return;
    }
    bool meshGeometry = false, volumeGeometry = false, transfer = false;
    for (const auto& [id, change] : changes.objects()) {
        bool isVolume = findVolume(scene, id) != nullptr;
        if (contains(change, Change::Geometry)) (isVolume ? volumeGeometry : meshGeometry) = true;
        // Shading is generated code and uniforms, as a transfer function is.
        if (isVolume && (contains(change, Change::TransferFunction) || contains(change, Change::Shading))) transfer = true;
    }
    if (volumeGeometry) {
        setScene(scene);  // new voxels: their textures, ranges and bricks
        return;
    }
    if (meshGeometry) {
        meshes_.uploadChanged(scene.meshes, changes);  // each changed mesh alone
        // The orderings keep what the other meshes' triangles gave (their bsp trees).
        for (size_t m = 0; m < scene.meshes.size(); ++m) {
            auto change = changes.objects().find(scene.meshes[m].id);
            if (change == changes.objects().end() || !contains(change->second, Change::Geometry)) continue;
            bspOrder_.meshChanged(m);
            if (paperAssignment_) paperAssignment_->meshChanged(m);
        }
        extraTriangles_.owner = nullptr;
    }
    if (transfer) {
        // The shaders unroll each transfer function point by point, with spare
        // points: rebuilt only past those (transfer_capacity.h).
        programCache_.makeRoom(scene);
        updateTransferFunctions(scene);
    }
}

// The paper's alternatives replace bucketing in storage order only; the other
// orders always bucket.
SlabOrdering& SlabRenderer::ordering(const RenderSettings& settings) {
    switch (order_) {
        case IntraSlabOrder::Bsp: return bspOrder_;
        case IntraSlabOrder::Adaptive: return adaptiveOrder_;
        case IntraSlabOrder::PerPixel: return storageOrder_;
        case IntraSlabOrder::None: break;
    }
    if (settings.slabAssignment == SlabAssignment::Buckets) return storageOrder_;
    if (!paperAssignment_ || paperAssignmentKind_ != settings.slabAssignment) {
        paperAssignment_ = makeSlabAssignment(settings.slabAssignment);
        paperAssignmentKind_ = settings.slabAssignment;
    }
    return *paperAssignment_;
}

void SlabRenderer::render(const Scene& scene) { render(scene, scene.render); }

void SlabRenderer::render(const Scene& scene, const RenderSettings& settings) {
    settings_ = settings;
    order_ = settings_.intraSlabOrder;
    stats_.fragmentOverflow = 0;
    stats_.fragmentListsRedrawn = stats_.fragmentFallbackToBsp = false;
    renderOnce(scene);
    if (order_ != IntraSlabOrder::PerPixel) {
        stats_.fragmentBudgetAsked = stats_.fragmentBudgetUsed = stats_.fragmentLayersUsed = 0;
        return;
    }
    // What did not fit the lists: grow them and draw the frame again (the
    // same fragments, so the nodes fit at once; the layers double until they
    // do), or, past what the GPU can bind or the resolve can sort, draw it
    // in the bsp order. Either way the image is complete.
    stats_.fragmentOverflow = lists_.overflow();
    double bucketing = 0.0, upload = 0.0, drawing = 0.0;
    for (int redrawing = 0; lists_.overflowed(); ++redrawing) {
        bucketing += stats_.bucketingMs;
        upload += stats_.uploadMs;
        drawing += stats_.drawingMs;
        // Layers double from 32 to at most 256: three more drawings, a fourth to spare.
        if (redrawing == 4 || !lists_.grow(settings_)) {
            order_ = IntraSlabOrder::Bsp;
            renderOnce(scene);
            stats_.fragmentFallbackToBsp = true;
            break;
        }
        renderOnce(scene);
        stats_.fragmentListsRedrawn = true;
    }
    // The frame's cost is every drawing of it.
    stats_.bucketingMs += bucketing;
    stats_.uploadMs += upload;
    stats_.drawingMs += drawing;
    stats_.fragmentBudgetAsked = settings_.fragmentBudget;
    stats_.fragmentBudgetUsed = lists_.budget();
    stats_.fragmentLayersUsed = lists_.layers();
}

void SlabRenderer::renderOnce(const Scene& scene) {
    using Clock = std::chrono::steady_clock;
    const RenderSettings& settings = settings_;
    Clock::time_point start = Clock::now();
    view_ = makeFrameView(scene, settings.width, settings.height);
    programs_ = &programCache_.forScene(scene, volumes_, settings.preintegration);
    stats_.mediumProgramsBuilt = programCache_.built();
    // Skipping only without MSAA: with it, a pixel a box's edge crosses is
    // shaded at the centroid of each polygon's samples, not once, which moves
    // it (docs/design.md, "Empty-space skipping").
    slices_.build(scene, view_, settings.slices, settings.preintegration,
                  settings.emptySpaceSkipping && settings.msaa == 1);
    stats_.proxyBoxes = slices_.boxCount();
    stats_.sliceTriangles = slices_.polygons().vertices().size() / 3;
    SlabOrdering& ordering = this->ordering(settings);
    frameOrdering_ = &ordering;
    const SlabLayout& layout = slices_.layout();
    bucketing_.build(scene, view_, layout, meshes_, ordering.usesStorageBuckets(), stats_);
    stats_.slabsSorted = 0;
    stats_.largestUnsortedBound = 0.0;
    stats_.trianglesAfterSplit = stats_.translucentTriangles;
    ordering.order({scene, settings, view_, layout, bucketing_, meshes_, volumes_, extraTriangles_, stats_}, drawList_);
    // Every order lists a bucket back to front (the later drawn in front);
    // the frame composites front to back.
    for (int b = 0; b < layout.bucketCount(); ++b)
        std::reverse(drawList_.entries.begin() + drawList_.offsets[b], drawList_.entries.begin() + drawList_.offsets[b + 1]);
    stats_.trianglesDrawn = drawList_.entries.size();
    stats_.slices = layout.sliceCount;
    Clock::time_point bucketed = Clock::now();

    meshes_.uploadRecords(bucketing_.records());
    meshes_.uploadEntries(drawList_.entries);
    uploadSlices();
    Clock::time_point uploaded = Clock::now();

    draw(scene);
    gl::Finish();
    Clock::time_point drawn = Clock::now();
    stats_.bucketingMs = milliseconds(bucketed - start);
    stats_.uploadMs = milliseconds(uploaded - bucketed);
    stats_.drawingMs = milliseconds(drawn - uploaded);
    stats_.fragmentsCounted = false;
    if (countFragments_) countFragments();
}

void SlabRenderer::uploadSlices() {
    const std::vector<glm::vec3>& sliceVertices = slices_.polygons().vertices();
    size_t sliceBytes = sliceVertices.size() * sizeof(glm::vec3);
    // Skipping: the bound's slices after the boxes' (early termination marks under them).
    const std::vector<glm::vec3>& boundVertices = slices_.boundPolygons().vertices();
    boundOffset_ = slices_.skipping() ? static_cast<int>(sliceVertices.size()) : 0;
    size_t boundBytes = slices_.skipping() ? boundVertices.size() * sizeof(glm::vec3) : 0;
    sliceBytes += boundBytes;
    gl::BindBuffer(GL_ARRAY_BUFFER, sliceBuffer_);
    if (sliceBytes > sliceBufferCapacity_ || sliceBufferCapacity_ == 0) {
        sliceBufferCapacity_ = std::max({sliceBytes, 2 * sliceBufferCapacity_, size_t(1024)});
        gl::BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(sliceBufferCapacity_), nullptr, GL_DYNAMIC_DRAW);
    }
    if (sliceBytes > boundBytes)
        gl::BufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(sliceBytes - boundBytes), sliceVertices.data());
    if (boundBytes)
        gl::BufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(sliceBytes - boundBytes),
                          static_cast<GLsizeiptr>(boundBytes), boundVertices.data());
}

void SlabRenderer::draw(const Scene& scene) {
    const RenderSettings& settings = settings_;
    const SlabLayout& layout = slices_.layout();
    target_.resize(settings.width, settings.height, settings.msaa, settings.earlyTermination);
    target_.bindForDrawing();
    gl::ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl::DepthMask(GL_TRUE);
    gl::StencilMask(0xFF);
    // Front to back from transparent black; the background goes under at the end.
    gl::ClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    gl::ClearStencil(SaturationMask::kLive);
    // Reversed float depth (frame_view.h): 1 at the near plane, 0 at the far one.
    gl::ClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    gl::ClearDepth(0.0);
    gl::Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    gl::Disable(GL_STENCIL_TEST);
    gl::Enable(GL_DEPTH_TEST);
    gl::DepthFunc(GL_GREATER);
    gl::Enable(GL_CLIP_DISTANCE0);
    gl::Enable(GL_CLIP_DISTANCE1);
    glm::mat4 projection(view_.projection);

    MediumPrograms& programs = *programs_;
    programs.sampling.setFrame(scene, view_, volumes_);
    programs.sampling.setPreintegrationSubsteps(settings.preintegrationSubsteps);
    if (layout.sliceCount > 0) {
        volumes_.bind(programCache_.volumes());  // the others are not sampled
        programs.slice.use();
        const SliceUniforms& slice = programs.sliceUniforms;
        setUniform(slice.projection, projection);
        setUniform(slice.sliceSpacing, static_cast<float>(layout.spacing));
        setUniform(slice.orthographic, view_.orthographic ? 1 : 0);
    }
    bool correct = settings.attenuationCorrection && layout.sliceCount > 0;
    for (auto [program, u] : {std::pair{&programs.list, &programs.listUniforms},
                              std::pair{&programs.polygon, &programs.polygonUniforms}}) {
        program->use();
        setUniform(u->projection, projection);
        setUniform(u->inverseProjection, glm::mat4(glm::inverse(view_.projection)));
        setUniform(u->viewportSize, glm::vec2(settings.width, settings.height));
        setUniform(u->correctAttenuation, correct ? 1 : 0);
        setUniform(u->orthographic, view_.orthographic ? 1 : 0);  // the headlight's direction, and the correction
        setUniform(u->useEntries, 1);
        setUniform(u->clipToSlab, layout.sliceCount > 0 ? 1 : 0);
        setUniform(u->piecesClippedOnCpu, frameOrdering_->piecesClippedOnCpu() ? 1 : 0);
        setUniform(u->unclippedSlabs, frameOrdering_->unclippedSlabs());
        setUniform(u->opaquePass, 0);
        // Covers float rounding of depth between clipping and the fragment test.
        setUniform(u->clipMargin, static_cast<float>(0.01 * layout.spacing));
        if (correct) {
            setUniform(u->sliceSpacing, static_cast<float>(layout.spacing));
            setUniform(u->sliceExtent, glm::vec2(layout.sliceDepth(0), layout.sliceDepth(layout.sliceCount - 1)));
        }
    }
    // The polygon program is in use now.
    perPixel_ = order_ == IntraSlabOrder::PerPixel;
    if (perPixel_) lists_.prepare(settings);
    setUniform(programs.polygonUniforms.useEntries, 0);
    setUniform(programs.polygonUniforms.clipToSlab, 0);
    setUniform(programs.polygonUniforms.opaquePass, 1);

    // (a) opaque meshes write depth; everything after only tests against it.
    // Their colour comes last, under what lies in front of them.
    meshes_.bind();
    gl::BindVertexArray(emptyArray_);
    gl::Disable(GL_BLEND);
    gl::ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    drawOpaqueMeshes(scene);
    gl::ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

    // (b) to (d): premultiplied under, front to back: dst += (1 - dst.a) src.
    const PolygonUniforms& polygon = programs.polygonUniforms;
    gl::Enable(GL_BLEND);
    gl::BlendFuncSeparate(GL_ONE_MINUS_DST_ALPHA, GL_ONE, GL_ONE_MINUS_DST_ALPHA, GL_ONE);
    gl::DepthMask(GL_FALSE);
    setUniform(polygon.useEntries, 1);
    setUniform(polygon.clipToSlab, layout.sliceCount > 0 ? 1 : 0);
    setUniform(polygon.opaquePass, 0);
    currentProgram_ = 0;
    // With no opaque depth every fragment passes the test (the depth is the
    // far plane's): llvmpipe spares its per-fragment depth read (1.7% of the
    // bench frame). The stencil test, when on, runs without it; the mask and
    // list passes turn it back on after theirs, which is as exact.
    const bool opaqueDepth = opaqueMeshDrawn(scene, meshes_);
    if (!opaqueDepth) gl::Disable(GL_DEPTH_TEST);
    saturation_.begin(settings.earlyTermination);
    passesBefore_.assign(static_cast<size_t>(layout.bucketCount()), 0);
    const int interval = SaturationMask::sliceInterval(layout.sliceCount);
    int slicesSincePass = 0;
    for (int b = layout.bucketCount() - 1; b >= 0; --b) {
        passesBefore_[b] = saturation_.passes();
        if (b < layout.sliceCount) drawSlice(b), ++slicesSincePass;
        drawBucket(b);
        // Between a bucket and the next slice: what is left is a whole composite
        // (saturation_mask.h); marked at the next slice's plane, behind every drawn bucket.
        if (saturation_.enabled() && b > 0 && slicesSincePass >= interval) {
            gl::BindVertexArray(sliceArray_);
            const SlicePolygons& bound = slices_.boundPolygons();
            saturation_.mark(target_, projection, boundOffset_ + bound.first(b - 1), bound.count(b - 1));
            slicesSincePass = 0;
            currentProgram_ = 0;
        }
    }
    stats_.terminationPasses = saturation_.passes();

    // (e) the opaque colour where the depth is the opaque meshes', then the background.
    programs.polygon.use();
    meshes_.bind();
    gl::BindVertexArray(emptyArray_);
    setUniform(polygon.useEntries, 0);
    setUniform(polygon.clipToSlab, 0);
    setUniform(polygon.opaquePass, 1);
    if (!opaqueDepth) gl::Enable(GL_DEPTH_TEST);
    gl::DepthFunc(GL_EQUAL);
    drawOpaqueMeshes(scene);
    gl::DepthFunc(GL_GREATER);
    gl::Disable(GL_STENCIL_TEST);
    background_.composite(glm::vec3(scene.background));
    gl::BindVertexArray(0);
    currentProgram_ = 0;
    if (perPixel_) lists_.readCounters();
    target_.resolve();
    gl::ClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);  // GL's default, for whoever draws next (the viewer's panel)
}

// With the polygon program in use, the meshes' records and triangles bound.
void SlabRenderer::drawOpaqueMeshes(const Scene& scene) {
    for (size_t m = 0; m < scene.meshes.size(); ++m)
        if (!scene.meshes[m].translucent() && drawn(scene.meshes[m]) && meshes_.triangleCount(m))
            gl::DrawArrays(GL_TRIANGLES, static_cast<GLint>(3 * meshes_.firstTriangle(m)),
                           static_cast<GLsizei>(3 * meshes_.triangleCount(m)));
}

// The frame drawn again with colour writes off, each draw counted twice: with
// the stencil test it had (the pixels still live then, saturation_mask.h) and
// without. The depth and stencil are the frame's own, which slices and
// polygons never write.
void SlabRenderer::countFragments() {
    const SlabLayout& layout = slices_.layout();
    target_.bindForDrawing();
    gl::ClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    gl::ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    gl::Disable(GL_BLEND);
    gl::DepthMask(GL_FALSE);
    gl::Enable(GL_DEPTH_TEST);
    gl::DepthFunc(GL_GREATER);
    gl::StencilMask(0);
    const bool perPixel = perPixel_;
    perPixel_ = false;  // the polygon program: the lists' would store fragments
    const PolygonUniforms& polygon = programs_->polygonUniforms;
    programs_->polygon.use();
    setUniform(polygon.useEntries, 1);
    setUniform(polygon.clipToSlab, layout.sliceCount > 0 ? 1 : 0);
    setUniform(polygon.opaquePass, 0);
    currentProgram_ = programs_->polygon.id();
    gl::BindVertexArray(emptyArray_);
    meshes_.bind();
    for (bool live : {true, false}) {
        live ? gl::Enable(GL_STENCIL_TEST) : gl::Disable(GL_STENCIL_TEST);
        queries_.begin(live ? FragmentQueries::SlicesShaded : FragmentQueries::SlicesInAll);
        for (int b = 0; b < layout.sliceCount; ++b) {
            SaturationMask::testLiveAfter(passesBefore_[b]);
            drawSlice(b);
        }
        queries_.end();
        queries_.begin(live ? FragmentQueries::PolygonsShaded : FragmentQueries::PolygonsInAll);
        for (int b = 0; b < layout.bucketCount(); ++b) {
            SaturationMask::testLiveAfter(passesBefore_[b]);
            drawBucket(b);
        }
        queries_.end();
    }
    perPixel_ = perPixel;
    gl::Disable(GL_STENCIL_TEST);
    countEmptySpace();
    gl::ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl::BindVertexArray(0);
    currentProgram_ = 0;
    gl::ClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
    std::array<uint64_t, FragmentQueries::kKinds> counts = queries_.results();
    stats_.fragmentsCounted = true;
    stats_.sliceFragmentsShaded = counts[FragmentQueries::SlicesShaded];
    stats_.sliceFragmentsSkipped = counts[FragmentQueries::SlicesInAll] - counts[FragmentQueries::SlicesShaded];
    stats_.polygonFragmentsShaded = counts[FragmentQueries::PolygonsShaded];
    stats_.polygonFragmentsSkipped = counts[FragmentQueries::PolygonsInAll] - counts[FragmentQueries::PolygonsShaded];
    stats_.sliceFragmentsInBound = counts[FragmentQueries::BoundCovered];
    stats_.sliceFragmentsOutsideProxy = counts[FragmentQueries::BoundCovered] - counts[FragmentQueries::ProxyCovered];
}

// The samples in front of the opaque depth covered by the slices drawn and by
// the bound's, with a program that discards nothing (proxy_coverage.h).
void SlabRenderer::countEmptySpace() {
    if (!coverage_) coverage_ = std::make_unique<ProxyCoverage>();
    coverage_->use(glm::mat4(view_.projection));
    gl::Disable(GL_CLIP_DISTANCE0);  // its vertex shader writes none
    gl::Disable(GL_CLIP_DISTANCE1);
    currentProgram_ = 0;
    gl::BindVertexArray(sliceArray_);
    const SlicePolygons& drawn = slices_.polygons();
    const SlicePolygons& bound = slices_.boundPolygons();
    queries_.begin(FragmentQueries::ProxyCovered);
    if (!drawn.vertices().empty()) gl::DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(drawn.vertices().size()));
    queries_.end();
    queries_.begin(FragmentQueries::BoundCovered);
    if (!bound.vertices().empty())
        gl::DrawArrays(GL_TRIANGLES, boundOffset_, static_cast<GLsizei>(bound.vertices().size()));
    queries_.end();
    gl::Enable(GL_CLIP_DISTANCE0);
    gl::Enable(GL_CLIP_DISTANCE1);
}

void SlabRenderer::drawBucket(int bucket) {
    uint32_t size = drawList_.bucketSize(bucket);
    if (size == 0) return;
    const ShaderProgram& program = perPixel_ ? programs_->list : programs_->polygon;
    const PolygonUniforms& polygonUniforms = perPixel_ ? programs_->listUniforms : programs_->polygonUniforms;
    if (currentProgram_ != program.id()) {
        program.use();
        gl::BindVertexArray(emptyArray_);
        currentProgram_ = program.id();
    }
    double low, high;
    slices_.layout().bucketRange(bucket, low, high);
    // Hardware clipping cuts the geometry a little outside the slab; the exact
    // half-open test in the fragment shader then decides each fragment.
    setUniform(polygonUniforms.slabRange, glm::vec2(finiteOrFar(low), finiteOrFar(high)));
    // Per-pixel: store this slab's fragments, then sort and composite them per pixel.
    if (perPixel_) lists_.beginSlab();
    gl::DrawArrays(GL_TRIANGLES, static_cast<GLint>(3 * drawList_.offsets[bucket]), static_cast<GLsizei>(3 * size));
    if (perPixel_) {
        lists_.resolveSlab();
        currentProgram_ = lists_.resolveProgram();
    }
}

void SlabRenderer::drawSlice(int slice) {
    const SlicePolygons& polygons = slices_.polygons();
    int count = polygons.count(slice);
    if (count == 0) return;
    const ShaderProgram& program = programs_->slice;
    if (currentProgram_ != program.id()) {
        program.use();
        gl::BindVertexArray(sliceArray_);
        currentProgram_ = program.id();
    }
    gl::DrawArrays(GL_TRIANGLES, polygons.first(slice), count);
}

void SlabRenderer::readImage(Image& image) const {
    target_.readResolved(image);
    for (glm::vec4& p : image.pixels) p.a = 1.0f;
}

}  // namespace dovetail
