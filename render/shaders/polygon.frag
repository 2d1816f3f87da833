#version 450 core
// Premultiplied colour for the over operator. Inside a slab the exact
// half-open test decides: a fragment on a slice plane lands in one slab only.
in float eyeDepth;
// Per sample, so with MSAA each sample is shaded and assigned to its slab by
// its own depth.
sample in vec3 eyePosition;
flat in vec4 trianglePlane;
flat in vec2 triangleDepthRange;
sample in vec3 eyeNormal;
flat in vec4 meshColor;
flat in float lit;
sample in float bandValue;
flat in vec3 bandLimits;  // x: red below, y: amber below, z: 1 when coloured by bands
flat in vec3 bandRed, bandAmber, bandGreen;
flat in uint drawIndex;

uniform bool clipToSlab;
uniform bool piecesClippedOnCpu;  // the cpu-clip slab assignment
uniform vec2 slabRange;  // [near, far) in eye depth
uniform bool opaquePass;
uniform mat4 inverseProjection;
uniform vec2 viewportSize;
// The slab attenuation correction (below); the medium's uniforms and
// mediumAt() come from slice_shader.cpp.
uniform bool correctAttenuation;
uniform float sliceSpacing;
uniform bool orthographic;  // also for the headlight's direction
uniform vec2 sliceExtent;  // depths of the first (farthest) and the last slice

out vec4 fragmentColor;

#ifdef FRAGMENT_LISTS
// The per-pixel order: fragments are stored in per-pixel linked lists (heads
// in an image, nodes in a storage buffer of a fixed budget) instead of being
// blended; fragment_resolve.frag sorts and composites each slab's lists.
// Early tests: a fragment behind the opaque depth is never stored.
layout(early_fragment_tests) in;
struct ListNode {
    vec4 color;
    float depth;
    uint next;
    uint drawIndex;  // ties of depth: the later drawn in front
    uint unused;
};
// As in fragment_resolve.frag.
layout(std430, binding = 3) buffer FragmentNodes {
    uint nodeCount;      // this slab's fragments so far, also those beyond the capacity
    uint droppedNodes;   // fragments beyond the capacity, over the frame
    uint capacity;
    uint overflowedPixels;  // pixels of a slab with more fragments than the resolve's layers
    uint unused0, unused1, unused2, unused3;
    ListNode nodes[];
};
layout(r32ui, binding = 0) uniform coherent uimage2D listHeads;
#endif

// The depth of the triangle's plane along this sample's ray. The interpolated
// depth would depend on the clipped polygon's vertices, which differ from slab
// to slab by rounding: a sample next to a slab boundary could then fall into
// both slabs or neither. This depends only on the sample position and the
// unclipped triangle, so each sample lands in exactly one slab.
float sampleDepth() {
    vec2 ndc = 2.0 * gl_FragCoord.xy / viewportSize - 1.0;
    // Reversed depth: the near plane at 1, the far one at 0.
    vec4 nearPoint = inverseProjection * vec4(ndc, 1.0, 1.0);
    vec4 farPoint = inverseProjection * vec4(ndc, 0.0, 1.0);
    vec3 a = nearPoint.xyz / nearPoint.w, b = farPoint.xyz / farPoint.w;
    float along = dot(trianglePlane.xyz, b - a);
    if (abs(along) < 1e-20) return eyeDepth;  // the ray lies in the plane
    vec3 p = a + (b - a) * ((trianglePlane.w - dot(trianglePlane.xyz, a)) / along);
    return clamp(-p.z, triangleDepthRange.x, triangleDepthRange.y);
}

// The slab [near, far) a depth lies in, as slab_layout.h defines them (for
// opaque fragments, which are not bucketed).
vec2 slabOf(float depth) {
    if (depth >= sliceExtent.x) return vec2(sliceExtent.x, 3.0e38);
    if (depth < sliceExtent.y) return vec2(-3.0e38, sliceExtent.y);
    float k = clamp(floor((sliceExtent.x - depth) / sliceSpacing), 0.0, 1e9);
    float far = sliceExtent.x - k * sliceSpacing;
    return vec2(far - sliceSpacing, far);
}

// Each slice stands for the medium within half a slab of it, and the slab
// order puts a fragment behind the whole of the nearer slice's share and in
// front of the whole of the farther one's: a step in attenuation at the
// boundary between them (the paper's Fig. 13). The part on the wrong side is
// `l` of medium (the slice's own sample, homogeneous over its share); the
// fragment's premultiplied colour c (opacity a) is rewritten so the over
// operator gives the exact order:
//   medium of colour m, opacity a_m, behind the fragment but drawn in front:
//     c' = (c - a m) / (1 - a_m)          (the slice then adds m back over it)
//   medium in front of the fragment but drawn behind it:
//     c' = (1 - a_m) c + a m
vec4 correctForSlab(vec4 color, float depth, vec2 slab) {
#if HAS_VOLUMES
    vec3 ray = eyePosition / max(depth, 1e-30);  // eye point per unit depth (perspective)
    float perDepth = orthographic ? 1.0 : length(eyePosition) / max(depth, 1e-30);
    float halfSlab = 0.5 * sliceSpacing;
    bool behindNearSlice = slab.x > -1.0e37 && depth < slab.x + halfSlab;
    bool beforeFarSlice = !behindNearSlice && slab.y < 1.0e37 && depth >= slab.y - halfSlab;
    if (!behindNearSlice && !beforeFarSlice) return color;
    float sliceDepth = behindNearSlice ? slab.x : slab.y;
    vec3 slicePoint = orthographic ? vec3(eyePosition.xy, -sliceDepth) : ray * sliceDepth;
    float extinction;
    vec3 emission;
    float nearEnd = behindNearSlice ? depth : slab.y - halfSlab, farEnd = behindNearSlice ? slab.x + halfSlab : depth;
#ifdef PREINTEGRATED
    // The wrong part from the scalars at its two ends (preintegration_shader.h).
    vec3 nearPoint = orthographic ? vec3(eyePosition.xy, -nearEnd) : ray * nearEnd;
    vec3 farPoint = orthographic ? vec3(eyePosition.xy, -farEnd) : ray * farEnd;
    mediumBetween(nearPoint, farPoint, extinction, emission);
#else
    mediumAt(slicePoint, extinction, emission);
#endif
    if (extinction <= 0.0) return color;
    float wrongSide = (farEnd - nearEnd) * perDepth;
    float mediumAlpha = 1.0 - exp(-extinction * wrongSide);
    vec3 medium = emission / extinction * mediumAlpha;
    if (behindNearSlice) color.rgb = (color.rgb - color.a * medium) / max(1.0 - mediumAlpha, 1e-4);
    else color.rgb = (1.0 - mediumAlpha) * color.rgb + color.a * medium;
#endif
    return color;
}

void main() {
    // Once for every use: llvmpipe runs both sides of a branch (with lane
    // masks), even on a uniform, so two calls would cost two.
    float depth = sampleDepth();
    // Pieces the CPU cut to this slab meet edge to edge on the cuts; the
    // test against their own (rounded) planes would drop samples there.
    if (clipToSlab && !piecesClippedOnCpu && !(depth >= slabRange.x && depth < slabRange.y)) discard;
    vec3 color = meshColor.rgb;
    if (bandLimits.z > 0.5)
        color = bandValue < bandLimits.x ? bandRed : (bandValue < bandLimits.y ? bandAmber : bandGreen);
    if (lit > 0.5) {
        // A headlight: two-sided diffuse plus ambient, along the ray (from the
        // eye point in perspective, the view axis in orthographic views).
        vec3 n = normalize(eyeNormal);
        vec3 towardEye = orthographic ? vec3(0.0, 0.0, 1.0) : normalize(-eyePosition);
        float diffuse = abs(dot(n, towardEye));
        color *= 0.3 + 0.7 * diffuse;
    }
    float alpha = opaquePass ? 1.0 : meshColor.a;
    fragmentColor = vec4(color * alpha, alpha);
#ifdef FRAGMENT_LISTS
    float listDepth = depth;
#endif
    // Opaque fragments are not bucketed: their slab from their depth (per
    // sample: the interpolated eyePosition is off by up to 0.5% under MSAA on
    // llvmpipe). One call for both kinds, for the reason above.
    if (correctAttenuation) fragmentColor = correctForSlab(fragmentColor, depth, opaquePass ? slabOf(depth) : slabRange);
#ifdef FRAGMENT_LISTS
    if (!opaquePass) {
        uint index = atomicAdd(nodeCount, 1u);
        if (index >= capacity) {
            atomicAdd(droppedNodes, 1u);  // beyond the budget: counted, and the frame drawn again
            return;
        }
        nodes[index].color = fragmentColor;
        nodes[index].depth = listDepth;
        nodes[index].drawIndex = drawIndex;
        nodes[index].next = imageAtomicExchange(listHeads, ivec2(gl_FragCoord.xy), index);
    }
#endif
}
