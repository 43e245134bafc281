#include "vision/EdgeSharpness.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "vision/Segmenter.h"

namespace visguide {

namespace {

constexpr int kWindow = 2;  // px either side of a crossing where the steepest slope is taken

float squaredSobel(const cv::Mat& gx, const cv::Mat& gy, int y, int x) {
    const float a = gx.at<short>(y, x), b = gy.at<short>(y, x);
    return a * a + b * b;
}

// The steepest squared Sobel magnitude within kWindow of (y, x) along the step (dy, dx).
float steepestNear(const cv::Mat& gx, const cv::Mat& gy, int y, int x, int dy, int dx) {
    float best = 0;
    for (int k = -kWindow; k <= kWindow; ++k) {
        const int yy = y + k * dy, xx = x + k * dx;
        if (yy < 0 || xx < 0 || yy >= gx.rows || xx >= gx.cols) continue;
        best = std::max(best, squaredSobel(gx, gy, yy, xx));
    }
    return best;
}

}  // namespace

double weakEdgeSlope(const cv::Mat& grey, const cv::Mat& gx, const cv::Mat& gy,
                     const cv::Mat& mask) {
    CV_Assert(grey.type() == CV_8U && gx.type() == CV_16S && gy.type() == CV_16S &&
              mask.type() == CV_8U && gx.size() == mask.size() && gy.size() == mask.size() &&
              grey.size() == mask.size());
    // Where the camera clipped both sides of a crossing (a highlight running into a clipped belt)
    // the mask's boundary lies on no edge at all.
    auto clipped = [&](int y0, int x0, int y1, int x1) {
        const int a = grey.at<uchar>(y0, x0), b = grey.at<uchar>(y1, x1);
        return (a >= kClippedGrey && b >= kClippedGrey) || (a == 0 && b == 0);
    };
    std::vector<float> across_columns, across_rows;  // crossings met scanning rows, columns
    for (int y = 0; y < mask.rows; y += 2) {
        const uchar* m = mask.ptr<uchar>(y);
        for (int x = 1; x < mask.cols; ++x)
            if ((m[x] != 0) != (m[x - 1] != 0) && !clipped(y, x - 1, y, x))
                across_columns.push_back(steepestNear(gx, gy, y, x, 0, 1));
    }
    for (int y = 1; y < mask.rows; ++y) {
        const uchar* m = mask.ptr<uchar>(y);
        const uchar* above = mask.ptr<uchar>(y - 1);
        for (int x = 0; x < mask.cols; x += 2)
            if ((m[x] != 0) != (above[x] != 0) && !clipped(y - 1, x, y, x))
                across_rows.push_back(steepestNear(gx, gy, y, x, 1, 0));
    }
    // Motion blurs one direction only: the weaker of the two directions' quartiles, so that the
    // few edges across the motion (an upright blade among lying ones) are not outvoted.
    double weakest = 0;
    for (std::vector<float>* peaks : {&across_columns, &across_rows}) {
        if (static_cast<int>(peaks->size()) < kMinEdgeCrossings / 2) continue;
        auto quarter = peaks->begin() + static_cast<std::ptrdiff_t>(peaks->size() / 4);
        std::nth_element(peaks->begin(), quarter, peaks->end());
        const double slope = std::sqrt(*quarter) / 8;  // a 3x3 Sobel is 8 times the slope
        weakest = weakest > 0 ? std::min(weakest, slope) : slope;
    }
    if (static_cast<int>(across_columns.size() + across_rows.size()) < kMinEdgeCrossings) return 0;
    return weakest;
}

EdgeThresholds edgeThresholds(double contrast, double weak_level1_slope, double faintest) {
    // Sharp edges (the usual case) keep these shares; a step blurred over b full-resolution
    // pixels has a slope of about c / b there and 2c / b at level 1.
    constexpr double kLevelShare = 0.15, kRefineShare = 0.1;
    // Lower than this share of the weak edges' slope is not needed to keep them, and flattens the
    // tracking score's peak: a unit-gradient score is as high anywhere within the band where the
    // gradient passes the threshold (a coin's soft rim, coins.png, tracked 4.6 px off centre at
    // half the slope).
    constexpr double kBelowWeakEdges = 0.75;
    double level1 = kLevelShare * contrast, refine = kRefineShare * contrast;
    // Never below these: a blur of more than about 40 px is not a picture to locate in, and a
    // mask whose boundary runs off the parts' edges (crossings through a flat belt) says nothing.
    constexpr double kLowestLevelShare = 0.05, kLowestRefineShare = 0.04;
    if (weak_level1_slope > 0) {
        level1 =
            std::clamp(kBelowWeakEdges * weak_level1_slope, kLowestLevelShare * contrast, level1);
        // A blurred edge's slope at full resolution is half its slope at level 1.
        refine = std::clamp(0.5 * kBelowWeakEdges * weak_level1_slope,
                            kLowestRefineShare * contrast, refine);
    }
    EdgeThresholds t;
    t.level1 = static_cast<float>(std::max(3.0, level1));
    t.other_levels =
        static_cast<float>(std::max(3.0, kLevelShare * (faintest > 0 ? faintest : contrast)));
    t.refine = static_cast<float>(std::max(2.0, refine));
    return t;
}

}  // namespace visguide
