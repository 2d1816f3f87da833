#version 450 core
// Premultiplied colour for the over operator. Inside a slab the exact
// half-open test decides: a fragment on a slice plane lands in one slab only.
// Per sample, so with MSAA each sample is assigned to its slab by its own depth.
sample in float eyeDepth;
in vec3 eyePosition;
in vec3 eyeNormal;
flat in vec4 meshColor;
flat in float lit;

uniform bool clipToSlab;
uniform vec2 slabRange;  // [near, far) in eye depth
uniform bool opaquePass;

out vec4 fragmentColor;

void main() {
    if (clipToSlab && !(eyeDepth >= slabRange.x && eyeDepth < slabRange.y)) discard;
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
