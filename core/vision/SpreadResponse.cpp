#include "vision/SpreadResponse.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace visguide {

int SpreadResponse::binOf(double nx, double ny)
{
    double a = std::atan2(ny, nx);
    if (a < 0)
        a += CV_PI;
    if (a >= CV_PI)
        a -= CV_PI;
    return std::min(kBins - 1, static_cast<int>(a / CV_PI * kBins));
}

namespace {

// OR of `bits` over the window [x + x0, x + x1] x [y + y0, y + y1] at every pixel (zero outside).
cv::Mat spreadBits(const cv::Mat& bits, int x0, int x1, int y0, int y1)
{
    cv::Mat spread = cv::Mat::zeros(bits.size(), CV_8U);
    for (int dy = y0; dy <= y1; ++dy)
        for (int dx = x0; dx <= x1; ++dx) {
            const int w = bits.cols - std::abs(dx), h = bits.rows - std::abs(dy);
            if (w <= 0 || h <= 0)
                continue;
            const cv::Rect src(std::max(0, dx), std::max(0, dy), w, h);
            const cv::Rect dst(std::max(0, -dx), std::max(0, -dy), w, h);
            cv::Mat part = spread(dst);
            cv::bitwise_or(part, bits(src), part);
        }
    return spread;
}

// Per bin o, the similarity (0..4) of a feature of bin o to the best orientation in a set.
std::vector<cv::Mat> similarityLuts()
{
    static const int weight[5] = {4, 3, 1, 0, 0};  // by bin distance
    std::vector<cv::Mat> luts;
    for (int o = 0; o < SpreadResponse::kBins; ++o) {
        cv::Mat lut(1, 256, CV_8U);
        for (int m = 0; m < 256; ++m) {
            int best = 0;
            for (int b = 0; b < SpreadResponse::kBins; ++b)
                if (m & (1 << b)) {
                    const int d = std::min(std::abs(o - b), SpreadResponse::kBins - std::abs(o - b));
                    best = std::max(best, weight[d]);
                }
            lut.at<uchar>(m) = static_cast<uchar>(best);
        }
        luts.push_back(lut);
    }
    return luts;
}

}  // namespace

void SpreadResponse::compute(const cv::Mat& gradient, int pad)
{
    CV_Assert(gradient.type() == CV_32FC2 && pad >= 0);
    pad_ = pad;
    width_ = gradient.cols;
    height_ = gradient.rows;
    cv::Mat bits(gradient.size(), CV_8U, cv::Scalar(0));
    for (int y = 0; y < bits.rows; ++y) {
        const float* g = gradient.ptr<float>(y);
        uchar* b = bits.ptr<uchar>(y);
        for (int x = 0; x < bits.cols; ++x)
            if (g[2 * x] != 0 || g[2 * x + 1] != 0)
                b[x] = static_cast<uchar>(1u << binOf(g[2 * x], g[2 * x + 1]));
    }
    static const std::vector<cv::Mat> luts = similarityLuts();

    const cv::Mat spread3 = spreadBits(bits, -1, 1, -1, 1);
    dense_.resize(kBins);
    for (int o = 0; o < kBins; ++o) {
        cv::Mat r;
        cv::LUT(spread3, luts[static_cast<size_t>(o)], r);
        cv::copyMakeBorder(r, dense_[static_cast<size_t>(o)], pad, pad, pad, pad,
                           cv::BORDER_CONSTANT, 0);
    }

    // The screen spread is needed up to 1 px outside the image too (a grid point's 2x2 pixels
    // may reach in where it is just out), so it is computed on the bits with a zero border.
    constexpr int border = 2;
    cv::Mat bitsBordered;
    cv::copyMakeBorder(bits, bitsBordered, border, border, border, border, cv::BORDER_CONSTANT, 0);
    const cv::Mat spread4 = spreadBits(bitsBordered, -1, 2, -1, 2);
    screen_pad_ = (pad + 1) / 2 + 1;
    // 16 more zero columns on the right: row segments are summed in whole 16-byte vectors.
    const int mapW = gridWidth() + 2 * screen_pad_ + 16, mapH = gridHeight() + 2 * screen_pad_;
    screen_.resize(static_cast<size_t>(kBins * 4));
    cv::Mat phase(mapH, mapW, CV_8U);
    for (int py = 0; py < 2; ++py)
        for (int px = 0; px < 2; ++px) {
            // Map cell (ii, jj) holds the image pixel (2 (ii - pad) + px, 2 (jj - pad) + py).
            phase.setTo(0);
            for (int jj = 0; jj < mapH; ++jj) {
                const int y = 2 * (jj - screen_pad_) + py + border;
                if (y < 0 || y >= spread4.rows)
                    continue;
                const uchar* s = spread4.ptr<uchar>(y);
                uchar* d = phase.ptr<uchar>(jj);
                for (int ii = 0; ii < mapW; ++ii) {
                    const int x = 2 * (ii - screen_pad_) + px + border;
                    if (x >= 0 && x < spread4.cols)
                        d[ii] = s[x];
                }
            }
            for (int o = 0; o < kBins; ++o)
                cv::LUT(phase, luts[static_cast<size_t>(o)],
                        screen_[static_cast<size_t>((o * 2 + py) * 2 + px)]);
        }
}

}  // namespace visguide
