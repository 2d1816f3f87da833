#pragma once
// The paper's bound on the error of compositing two translucent layers in
// the wrong order, a_i a_j |C_i - C_j| (per channel, C not premultiplied),
// taken over the colours the layers can be composited with: the mesh's colour
// shaded by the headlight and, with the slab attenuation correction, rewritten
// by the medium on the fragment's wrong side (polygon.frag, correctForSlab).
// Same-coloured layers then no longer commute: their corrected colours depend
// on their depths.
#include <vector>

#include <glm/glm.hpp>

#include "scene/mesh.h"
#include "scene/vertex_bands.h"
#include "scene/volume.h"

namespace dovetail {

// Per channel, the least and the largest colour a mesh's fragments can have.
struct ColorRange {
    glm::dvec3 low{0.0}, high{0.0};
};

// What the correction can meet: the largest extinction of the volumes
// together (per mm) and the range of their emission colours.
struct MediumBounds {
    double extinction = 0.0;
    ColorRange color;
};

// `scalarRanges`: each volume's lowest and highest scalar.
MediumBounds mediumBounds(const std::vector<Volume>& volumes, const std::vector<glm::dvec2>& scalarRanges);

// The mesh's colour, times the headlight's [0.3, 1] when lit.
ColorRange shadedRange(const Mesh& mesh);
// The same over the band colours of a mesh coloured by bands (polygon.frag
// replaces its colour by one of them), per channel from the least to the largest.
ColorRange bandedRange(const Mesh& mesh, const BandColors& colors);

// The colours after the correction, for a medium share of opacity up to
// `mediumOpacity` on the wrong side: c' = (c - a_m E) / (1 - a_m) for medium
// behind the fragment drawn in front of it, c' = (1 - a_m) c + a_m E for
// medium in front drawn behind. Both are monotone in c, E and a_m, so the
// extremes lie at the corners of their ranges.
ColorRange correctedRange(const ColorRange& shaded, const MediumBounds& medium, double mediumOpacity);

// The largest a_i a_j |C_i - C_j| over the two ranges, on the worst channel.
double pairBound(double alphaI, const ColorRange& i, double alphaJ, const ColorRange& j);

}  // namespace dovetail
