#version 450 core
// Mesh triangles fetched by gl_VertexID from storage buffers, so a slab bucket
// is drawn as one list of triangle indices with no index buffer.
struct Vertex {
    vec4 position;  // mesh frame; w holds the mesh index
    vec4 normal;
};
struct MeshRecord {
    mat4 eyeFromMesh;
    mat4 normalFromMesh;
    vec4 color;    // not premultiplied
    vec4 options;  // x: lit
    vec4 bandLimits;  // x: red below, y: amber below, z: 1 when coloured by bands
    vec4 bandRed, bandAmber, bandGreen;
};
layout(std430, binding = 0) readonly buffer Vertices { Vertex vertices[]; };
layout(std430, binding = 1) readonly buffer Entries { uint entries[]; };
layout(std430, binding = 2) readonly buffer Meshes { MeshRecord meshes[]; };
// Per vertex, the value a mesh coloured by bands is banded by
// (scene/vertex_bands.h); the BSP pieces' interpolated from their source
// triangles' (mesh_buffers.h); extra triangles past its end have none.
layout(std430, binding = 4) readonly buffer BandValues { float bandValues[]; };

uniform mat4 projection;
uniform bool useEntries;     // false: gl_VertexID / 3 is the triangle itself
uniform bool clipToSlab;
uniform vec2 slabRange;      // [near, far) in eye depth
uniform float clipMargin;    // the least margin around the slab, in depth
uniform vec2 viewportSize;   // pixels
uniform float unclippedSlabs;  // triangles at most this many slabs deep are not clipped

out float eyeDepth;
sample out vec3 eyePosition;
// The unclipped triangle's plane (n, n . p) and depth range in eye space: the
// fragment shader takes each sample's depth from them, so it does not depend
// on how clipping cut the triangle (see polygon.frag).
flat out vec4 trianglePlane;
flat out vec2 triangleDepthRange;
sample out vec3 eyeNormal;
flat out vec4 meshColor;
flat out float lit;
// Interpolated per sample and banded in the fragment shader, so a band edge
// is where the interpolated value crosses the limit (not a colour blend).
sample out float bandValue;
flat out vec3 bandLimits;
flat out vec3 bandRed, bandAmber, bandGreen;
// The triangle's place in the vertex buffer: meshes in scene order, each
// mesh's triangles in order. The per-pixel order breaks ties of depth by it.
flat out uint drawIndex;
out float gl_ClipDistance[2];

// How far in depth the triangle's surface moves across one and a half pixels.
// Clipping may cut a fragment's samples by a pixel's worth of depth away from
// where its depth is evaluated, so the clip planes stand that far outside the
// slab; the exact test in the fragment shader does the rest.
float pixelDepthMargin(vec4 eye[3]) {
    vec3 screen[3];
    for (int i = 0; i < 3; ++i) {
        vec4 clip = projection * eye[i];
        if (clip.w <= 0.0) return 3.0e38;
        screen[i] = vec3(clip.xy / clip.w * 0.5 * viewportSize, -eye[i].z);
    }
    vec3 n = cross(screen[1] - screen[0], screen[2] - screen[0]);
    if (abs(n.z) < 1e-12 * (abs(n.x) + abs(n.y))) return 3.0e38;
    return 1.5 * length(n.xy) / abs(n.z);
}

void main() {
    uint slot = uint(gl_VertexID) / 3u;
    uint triangle = useEntries ? entries[slot] : slot;
    uint corner = uint(gl_VertexID) % 3u;
    Vertex v = vertices[3u * triangle + corner];
    MeshRecord mesh = meshes[int(v.position.w)];
    vec4 eye = mesh.eyeFromMesh * vec4(v.position.xyz, 1.0);
    float margin = clipMargin;
    vec4 corners[3];
    for (uint i = 0u; i < 3u; ++i)
        corners[i] = mesh.eyeFromMesh * vec4(vertices[3u * triangle + i].position.xyz, 1.0);
    // Clip planes only for triangles deep enough to cross many slabs: the
    // clipper computes a shared edge's cut in each triangle on its own, and
    // after snapping the two cuts can leave a hairline wedge between them
    // (measured: isolated pixels missing a layer). Shallower triangles are
    // drawn whole in each of their slabs, the exact per-sample test keeping
    // each sample in one; their shared edges stay watertight. (The naive
    // assignment, every triangle in every slab, clips everything: 0 here.)
    float span = max(max(-corners[0].z, -corners[1].z), -corners[2].z) -
                 min(min(-corners[0].z, -corners[1].z), -corners[2].z);
    bool clip = clipToSlab && span > unclippedSlabs * (slabRange.y - slabRange.x);
    if (clip) {
        // A triangle crossing the eye plane (or seen edge-on) has no pixel
        // margin: it is drawn whole, the per-sample test alone keeping each
        // sample in one slab. (Clipped with an infinite margin, its clip
        // distances overflowed in the outer slabs and the near-plane cut
        // made them NaN: the triangle vanished.)
        float pixelMargin = pixelDepthMargin(corners);
        clip = pixelMargin < 1.0e30;
        margin = max(margin, pixelMargin);
    }
    vec3 normal = cross(corners[1].xyz - corners[0].xyz, corners[2].xyz - corners[0].xyz);
    trianglePlane = vec4(normal, dot(normal, corners[0].xyz));
    triangleDepthRange = vec2(-max(max(corners[0].z, corners[1].z), corners[2].z),
                              -min(min(corners[0].z, corners[1].z), corners[2].z));
    eyePosition = eye.xyz;
    eyeDepth = -eye.z;
    eyeNormal = mat3(mesh.normalFromMesh) * v.normal.xyz;
    meshColor = mesh.color;
    lit = mesh.options.x;
    uint valueIndex = 3u * triangle + corner;
    bool banded = mesh.bandLimits.z > 0.5 && valueIndex < uint(bandValues.length());
    bandValue = banded ? bandValues[valueIndex] : 0.0;
    bandLimits = vec3(mesh.bandLimits.xy, banded ? 1.0 : 0.0);
    bandRed = mesh.bandRed.rgb;
    bandAmber = mesh.bandAmber.rgb;
    bandGreen = mesh.bandGreen.rgb;
    drawIndex = triangle;
    gl_ClipDistance[0] = clip ? eyeDepth - (slabRange.x - margin) : 1.0;
    gl_ClipDistance[1] = clip ? (slabRange.y + margin) - eyeDepth : 1.0;
    gl_Position = projection * eye;
}
