#pragma once
// Pre-integrated transfer functions (Engel, Kraus and Ertl 2001): a piece of
// ray whose scalar runs linearly from `front` to `back` gets its medium from a
// 2D table over (front, back) instead of one sample. The table holds the means
// over the ramp of the extinction sigma(s) and of the extinction-weighted
// emission sigma(s) rgb(s), per mm. The means do not depend on the piece's
// length, so one table serves every ray length (perspective rays, partial
// slabs of the slab attenuation correction) and any slice spacing; the piece
// of length L then has opacity 1 - exp(-mean sigma L), which is exact for the
// ramp, and colour (mean emission / mean sigma) times that opacity, which
// leaves out the self-attenuation inside the piece (exact when the colour is
// constant over the ramp). No GL here: the GL path uploads the table, the
// slab reference reads the same entries (render/reference/).
#include <vector>

#include <glm/glm.hpp>

#include "scene/transfer_function.h"

namespace dovetail {

// The means over a ramp from `front` to `back` (any order; equal: the values
// at that scalar), rgb: emission, a: extinction, per mm. Integrated
// numerically between the transfer function's points (Simpson's rule on each
// piece, where the integrand is smooth).
glm::dvec4 rampMeans(const TransferFunction& function, double front, double back);

class PreintegrationTable {
public:
    // Entries per side: 512 keeps the bilinear interpolation of the means
    // between nodes a fraction of a segment of any transfer function the
    // scene format allows over 16-bit data.
    static constexpr int kDefaultSize = 512;

    // Nodes at `size` equal steps over the scalars [low, high] (the volume's
    // value range); low == high gives one value everywhere.
    PreintegrationTable(const TransferFunction& function, double low, double high, int size = kDefaultSize);

    int size() const { return size_; }
    // The node coordinate of a scalar (0 at low, size - 1 at high), clamped.
    double node(double scalar) const;
    // The means, interpolated bilinearly between nodes as GL filters the
    // texture (texel centres at the nodes), from the float entries.
    glm::dvec4 lookup(double front, double back) const;
    // Row-major, back scalar by rows: entry (front i, back j) at j * size + i.
    const std::vector<glm::vec4>& entries() const { return entries_; }
    double low() const { return low_; }
    double high() const { return high_; }

private:
    int size_;
    double low_, high_;
    std::vector<glm::vec4> entries_;
};

}  // namespace dovetail
