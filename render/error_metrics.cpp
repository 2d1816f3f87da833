#include "render/error_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace dovetail {
namespace {
double pixelError(const glm::vec4& a, const glm::vec4& b) {
    return std::max({std::abs(double(a.r) - b.r), std::abs(double(a.g) - b.g), std::abs(double(a.b) - b.b)});
}
}  // namespace

ErrorMetrics compareImages(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height)
        throw std::invalid_argument("images differ in size: " + std::to_string(a.width) + "x" +
                                    std::to_string(a.height) + " and " + std::to_string(b.width) + "x" +
                                    std::to_string(b.height));
    ErrorMetrics m;
    double squares = 0.0;
    size_t over1 = 0, over4 = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const glm::vec4 &p = a.at(x, y), &q = b.at(x, y);
            for (int c = 0; c < 3; ++c) squares += (double(p[c]) - q[c]) * (double(p[c]) - q[c]);
            double e = pixelError(p, q);
            if (e > m.maxAbs) {
                m.maxAbs = e;
                m.worstX = x;
                m.worstY = y;
            }
            over1 += e > 1.0 / 255;
            over4 += e > 4.0 / 255;
        }
    double pixels = double(a.width) * a.height;
    m.rmse = std::sqrt(squares / (3.0 * pixels));
    m.psnr = m.rmse > 0 ? 20.0 * std::log10(1.0 / m.rmse) : std::numeric_limits<double>::infinity();
    m.shareOver1 = over1 / pixels;
    m.shareOver4 = over4 / pixels;
    return m;
}

std::string ErrorMetrics::line() const {
    char text[256];
    std::snprintf(text, sizeof(text),
                  "RMSE %.3g, max %.3g (%.2f/255) at (%d, %d), PSNR %.1f dB, %.2f%% of pixels > 1/255, %.2f%% > 4/255",
                  rmse, maxAbs, maxAbs * 255, worstX, worstY, psnr, 100 * shareOver1, 100 * shareOver4);
    return text;
}

std::string ErrorMetrics::json() const {
    char text[320];
    std::snprintf(text, sizeof(text),
                  "{\"rmse\": %.6g, \"max_abs\": %.6g, \"psnr_db\": %.4g, \"share_over_1_255\": %.6g, "
                  "\"share_over_4_255\": %.6g, \"worst_pixel\": [%d, %d]}",
                  rmse, maxAbs, std::isinf(psnr) ? 999.0 : psnr, shareOver1, shareOver4, worstX, worstY);
    return text;
}

Image errorHeatmap(const Image& a, const Image& b) {
    ErrorMetrics check = compareImages(a, b);  // validates the sizes
    (void)check;
    Image heat(a.width, a.height);
    for (size_t i = 0; i < a.pixels.size(); ++i) {
        double e = pixelError(a.pixels[i], b.pixels[i]) * 255.0;  // in 1/255 units
        // 0..1: black to red; 1..4: red to yellow; 4..16: yellow to white.
        glm::vec3 c = e <= 1 ? glm::vec3(e, 0, 0)
                      : e <= 4 ? glm::vec3(1, (e - 1) / 3, 0)
                               : glm::vec3(1, 1, std::min(1.0, (e - 4) / 12));
        heat.pixels[i] = glm::vec4(c, 1.0f);
    }
    return heat;
}

}  // namespace dovetail
