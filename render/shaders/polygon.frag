#version 450 core
// Premultiplied colour for the over operator. Inside a slab the exact
// half-open test decides: a fragment on a slice plane lands in one slab only.
in float eyeDepth;
// Per sample, so with MSAA each sample is shaded and assigned to its slab by
// its own depth.
sample in vec3 eyePosition;
flat in vec4 trianglePlane;
flat in vec2 triangleDepthRange;
in vec3 eyeNormal;
flat in vec4 meshColor;
flat in float lit;

uniform bool clipToSlab;
uniform vec2 slabRange;  // [near, far) in eye depth
uniform bool opaquePass;
uniform mat4 inverseProjection;
uniform vec2 viewportSize;

out vec4 fragmentColor;

// The depth of the triangle's plane along this sample's ray. The interpolated
// depth would depend on the clipped polygon's vertices, which differ from slab
// to slab by rounding: a sample next to a slab boundary could then fall into
// both slabs or neither. This depends only on the sample position and the
// unclipped triangle, so each sample lands in exactly one slab.
float sampleDepth() {
    vec2 ndc = 2.0 * gl_FragCoord.xy / viewportSize - 1.0;
    vec4 nearPoint = inverseProjection * vec4(ndc, -1.0, 1.0);
    vec4 farPoint = inverseProjection * vec4(ndc, 1.0, 1.0);
    vec3 a = nearPoint.xyz / nearPoint.w, b = farPoint.xyz / farPoint.w;
    float along = dot(trianglePlane.xyz, b - a);
    if (abs(along) < 1e-20) return eyeDepth;  // the ray lies in the plane
    vec3 p = a + (b - a) * ((trianglePlane.w - dot(trianglePlane.xyz, a)) / along);
    return clamp(-p.z, triangleDepthRange.x, triangleDepthRange.y);
}

void main() {
    if (clipToSlab) {
        float depth = sampleDepth();
        if (!(depth >= slabRange.x && depth < slabRange.y)) discard;
    }
    vec3 color = meshColor.rgb;
    if (lit > 0.5) {
        // A headlight: two-sided diffuse plus ambient.
        vec3 n = normalize(eyeNormal);
        float diffuse = abs(dot(n, normalize(-eyePosition)));
        color *= 0.3 + 0.7 * diffuse;
    }
    float alpha = opaquePass ? 1.0 : meshColor.a;
    fragmentColor = vec4(color * alpha, alpha);
}
