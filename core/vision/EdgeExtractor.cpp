#include "vision/EdgeExtractor.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace visguide {

float EdgeExtractor::sample(const cv::Mat& g, float x, float y)
{
    x = std::clamp(x, 0.0f, static_cast<float>(g.cols - 1) - 1e-3f);
    y = std::clamp(y, 0.0f, static_cast<float>(g.rows - 1) - 1e-3f);
    const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
    const float fx = x - x0, fy = y - y0;
    const uchar* r0 = g.ptr<uchar>(y0) + x0;
    const uchar* r1 = r0 + g.step[0];
    const float a = r0[0] + fx * (r0[1] - r0[0]);
    const float b = r1[0] + fx * (r1[1] - r1[0]);
    return a + fy * (b - a);
}

std::vector<EdgePoint> EdgeExtractor::extract(const cv::Mat& grey8, double min_magnitude,
                                              const cv::Mat& roi)
{
    cv::Mat gx, gy;
    cv::Sobel(grey8, gx, CV_32F, 1, 0, 3, 0.125);
    cv::Sobel(grey8, gy, CV_32F, 0, 1, 3, 0.125);
    cv::Mat mag;
    cv::magnitude(gx, gy, mag);
    std::vector<EdgePoint> out;
    auto magAt = [&](float x, float y) {
        x = std::clamp(x, 0.0f, mag.cols - 1.001f);
        y = std::clamp(y, 0.0f, mag.rows - 1.001f);
        const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
        const float fx = x - x0, fy = y - y0;
        const float* r0 = mag.ptr<float>(y0) + x0;
        const float* r1 = mag.ptr<float>(y0 + 1) + x0;
        return (1 - fy) * (r0[0] + fx * (r0[1] - r0[0])) + fy * (r1[0] + fx * (r1[1] - r1[0]));
    };
    for (int y = 1; y < grey8.rows - 1; ++y) {
        const float* m = mag.ptr<float>(y);
        const float* px = gx.ptr<float>(y);
        const float* py = gy.ptr<float>(y);
        const uchar* r = roi.empty() ? nullptr : roi.ptr<uchar>(y);
        for (int x = 1; x < grey8.cols - 1; ++x) {
            if (m[x] < min_magnitude || (r && !r[x]))
                continue;
            const float nx = px[x] / m[x], ny = py[x] / m[x];
            const float a = magAt(x - nx, y - ny), b = magAt(x + nx, y + ny);
            if (m[x] < a || m[x] <= b)
                continue;
            const float den = a - 2 * m[x] + b;
            const float t = den < 0 ? std::clamp(0.5f * (a - b) / den, -0.5f, 0.5f) : 0.0f;
            out.push_back({{x + t * nx, y + t * ny}, {nx, ny}, m[x]});
        }
    }
    return out;
}

bool EdgeExtractor::searchAlong(const cv::Mat& g, cv::Point2f p, cv::Point2f n, float range,
                                float sign, float min_slope, float& t, float& slope,
                                float bright_over_dark)
{
    constexpr float h = 0.5f;  // sample spacing along the normal, px
    const int K = static_cast<int>(std::ceil(range / h)) + 2;
    float prof[64];
    if (2 * K + 1 > 64)
        return false;
    for (int k = -K; k <= K; ++k)
        prof[k + K] = sample(g, p.x + k * h * n.x, p.y + k * h * n.y);
    // Derivative over one pixel (two samples) each side, signed by the expected polarity.
    float d[64];
    int best = 0;
    bool found = false;
    float bestV = min_slope;
    const int kr = static_cast<int>(range / h);
    for (int k = -K + 1; k <= K - 1; ++k) {
        d[k + K] = sign * (prof[k + K + 1] - prof[k + K - 1]) / (2 * h);
        if (std::abs(k) <= kr && d[k + K] > bestV) {
            bestV = d[k + K];
            best = k;
            found = true;
        }
    }
    if (!found)
        return false;
    // Centroid of the derivative peak, over the samples above half of it, for a phase-neutral
    // sub-pixel position.
    float sw = 0, swk = 0;
    const float half = 0.5f * bestV;
    int lo = best, hi = best + 1;
    for (; lo >= -K + 1 && d[lo + K] > half; --lo) {
        sw += d[lo + K] - half;
        swk += (d[lo + K] - half) * lo;
    }
    for (; hi <= K - 1 && d[hi + K] > half; ++hi) {
        sw += d[hi + K] - half;
        swk += (d[hi + K] - half) * hi;
    }
    t = (sw > 0 ? swk / sw : static_cast<float>(best)) * h;
    slope = bestV;
    if (bright_over_dark > 1) {
        // Saturation within the peak's samples or up to 1.5 px beyond, where the transition's
        // tail is (a clipped tail already compresses the peak's bright flank).
        bool clipped = false;
        for (int k = std::max(-K, lo - 3); k <= std::min(K, hi + 3); ++k)
            clipped = clipped || prof[k + K] >= 253.0f;
        if (clipped) {
            // The grey level rises along the profile index when sign > 0.
            const float dir = sign > 0 ? 1.0f : -1.0f;
            const int kd = dir > 0 ? lo : hi;
            // The dark level, 3.5-4.5 px beyond the dark end of the peak (past a few pixels
            // of blur, still on the same surface for any part wider than 10 px).
            float dark = 0;
            for (float s : {3.5f, 4.0f, 4.5f}) {
                const float at = kd * h - dir * s;
                dark += sample(g, p.x + at * n.x, p.y + at * n.y) / 3;
            }
            const float mid = 0.5f * dark * (1 + bright_over_dark);
            if (mid < 250.0f) {
                // The crossing of `mid` nearest the centroid, interpolated between samples.
                float bestT = 0, bestD = 1e9f;
                for (int k = -K; k < K; ++k) {
                    const float a = prof[k + K] - mid, b = prof[k + 1 + K] - mid;
                    if ((a <= 0) == (b <= 0) || dir * (b - a) <= 0)
                        continue;
                    const float tc = (k + a / (a - b)) * h;
                    if (std::abs(tc - t) < bestD) {
                        bestD = std::abs(tc - t);
                        bestT = tc;
                    }
                }
                if (bestD < 2.0f)
                    t = bestT;
            }
        }
    }
    return std::abs(t) <= range + h;
}

}  // namespace visguide
