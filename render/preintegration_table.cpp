#include "render/preintegration_table.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dovetail {

namespace {

// sigma and sigma * rgb at a scalar, per mm.
glm::dvec4 integrand(const TransferFunction& function, double scalar) {
    glm::dvec4 rgba = function.evaluate(scalar);
    double sigma = extinctionFromOpacity(rgba.a, function.unitDistance);
    return glm::dvec4(sigma * glm::dvec3(rgba), sigma);
}

// Simpson's rule over [a, b], on which the transfer function is linear.
glm::dvec4 simpson(const TransferFunction& function, double a, double b) {
    constexpr int kIntervals = 32;  // even
    double h = (b - a) / kIntervals;
    glm::dvec4 sum = integrand(function, a) + integrand(function, b);
    for (int k = 1; k < kIntervals; ++k) sum += (k % 2 ? 4.0 : 2.0) * integrand(function, a + k * h);
    return sum * (h / 3.0);
}

// The integral of the integrand over [a, b], a <= b, cut at the points.
glm::dvec4 integral(const TransferFunction& function, double a, double b) {
    glm::dvec4 total(0.0);
    double start = a;
    for (const TransferPoint& point : function.points) {
        if (point.scalar <= start || point.scalar >= b) continue;
        total += simpson(function, start, point.scalar);
        start = point.scalar;
    }
    return total + simpson(function, start, b);
}

}  // namespace

glm::dvec4 rampMeans(const TransferFunction& function, double front, double back) {
    double a = std::min(front, back), b = std::max(front, back);
    if (!(b > a)) return integrand(function, a);
    return integral(function, a, b) / (b - a);
}

PreintegrationTable::PreintegrationTable(const TransferFunction& function, double low, double high, int size)
    : size_(size), low_(low), high_(std::max(low, high)) {
    if (size < 2) throw std::invalid_argument("a pre-integration table needs at least 2 entries a side");
    std::vector<double> scalars(size);
    for (int i = 0; i < size; ++i) scalars[i] = low_ + (high_ - low_) * i / (size - 1);
    // Integrals from the first node, so a ramp's mean is one difference.
    std::vector<glm::dvec4> prefix(size, glm::dvec4(0.0));
    for (int i = 1; i < size; ++i) prefix[i] = prefix[i - 1] + integral(function, scalars[i - 1], scalars[i]);
    entries_.resize(static_cast<size_t>(size) * size);
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
            glm::dvec4 mean = i == j || !(high_ > low_)
                                  ? integrand(function, scalars[i])
                                  : (prefix[std::max(i, j)] - prefix[std::min(i, j)]) / std::abs(scalars[j] - scalars[i]);
            entries_[static_cast<size_t>(j) * size + i] = glm::vec4(mean);
        }
}

double PreintegrationTable::node(double scalar) const {
    if (!(high_ > low_)) return 0.0;
    return std::clamp((scalar - low_) / (high_ - low_) * (size_ - 1), 0.0, double(size_ - 1));
}

glm::dvec4 PreintegrationTable::lookup(double front, double back) const {
    double x = node(front), y = node(back);
    int i = std::min(static_cast<int>(x), size_ - 2), j = std::min(static_cast<int>(y), size_ - 2);
    double u = x - i, v = y - j;
    auto at = [&](int a, int b) { return glm::dvec4(entries_[static_cast<size_t>(b) * size_ + a]); };
    return (1 - v) * ((1 - u) * at(i, j) + u * at(i + 1, j)) + v * ((1 - u) * at(i, j + 1) + u * at(i + 1, j + 1));
}

}  // namespace dovetail
