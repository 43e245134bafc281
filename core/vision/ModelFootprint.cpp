#include "vision/ModelFootprint.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "limits/InputLimits.h"

namespace visguide {

ModelFootprint::ModelFootprint(const ShapeModel& model) {
    // ShapeModel::fromJson bounds the radius and keeps every sample within it; a cell outside
    // the grid is still skipped, never written (issue 12: a crafted model wrote past the end).
    const double radius = std::min(std::max(model.radius(), 0.0), limits::kMaxModelRadiusPx);
    half_ = static_cast<int>(std::ceil(radius * 0.5)) + 2;
    cells_ = cv::Mat::zeros(2 * half_ + 1, 2 * half_ + 1, CV_8U);
    for (const auto& q : model.interiorSamples()) {
        const int cx = cell(q.x), cy = cell(q.y);
        if (cx >= 0 && cy >= 0) cells_.at<uchar>(cy, cx) = 255;
    }
    cv::morphologyEx(cells_, cells_, cv::MORPH_CLOSE,
                     cv::getStructuringElement(cv::MORPH_ELLIPSE, {7, 7}));

    {
        // Holes filled: whatever the flood from the border does not reach.
        cv::Mat outside = cells_.clone();
        cv::copyMakeBorder(outside, outside, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
        cv::floodFill(outside, cv::Point(0, 0), 128);
        outside = outside(cv::Rect(1, 1, cells_.cols, cells_.rows)) == 128;
        cv::erode(~outside, deep_, cv::getStructuringElement(cv::MORPH_RECT, {5, 5}));
    }

    holes_ = cv::Mat::zeros(cells_.size(), CV_8U);
    for (const auto& q : model.holeSamples()) {
        const int cx = cell(q.x), cy = cell(q.y);
        if (cx >= 0 && cy >= 0) holes_.at<uchar>(cy, cx) = 255;
    }
    // The samples are thinned (gaps between them) and lie >= 2 px inside the rims: closed, then
    // eroded by a cell so that a point on a rim never falls in a hole cell.
    cv::morphologyEx(holes_, holes_, cv::MORPH_CLOSE,
                     cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
    cv::erode(holes_, holes_, cv::getStructuringElement(cv::MORPH_CROSS, {3, 3}));

    constexpr int kSectors = 16;
    std::vector<double> nearest(kSectors, -1);
    for (const auto& q : model.interiorSamples()) {
        if (!std::isfinite(q.x) || !std::isfinite(q.y)) continue;
        const double d = std::hypot(q.x, q.y);
        const double a = std::atan2(q.y, q.x) + CV_PI;
        const int k = std::min(kSectors - 1, static_cast<int>(a / (2 * CV_PI) * kSectors));
        if (nearest[static_cast<size_t>(k)] < 0 || d < nearest[static_cast<size_t>(k)])
            nearest[static_cast<size_t>(k)] = d;
    }
    origin_to_material_ = model.interiorSamples().empty() ? model.radius() : 0.0;
    for (double d : nearest) origin_to_material_ = std::max(origin_to_material_, d);
}

int ModelFootprint::cell(double c) const {
    const double k = std::floor(c * 0.5 + 0.5) + half_;
    return std::isfinite(k) && k >= 0 && k <= 2 * half_ ? static_cast<int>(k) : -1;
}

bool ModelFootprint::covers(double x, double y) const {
    const int cx = cell(x), cy = cell(y);
    return cx >= 0 && cy >= 0 && cx < cells_.cols && cy < cells_.rows &&
           cells_.at<uchar>(cy, cx) != 0;
}

}  // namespace visguide

namespace visguide {

bool ModelFootprint::inHole(double x, double y) const {
    const int cx = cell(x), cy = cell(y);
    return cx >= 0 && cy >= 0 && cx < holes_.cols && cy < holes_.rows &&
           holes_.at<uchar>(cy, cx) != 0;
}

bool ModelFootprint::deepInside(double x, double y) const {
    const int cx = cell(x), cy = cell(y);
    return cx >= 0 && cy >= 0 && cx < deep_.cols && cy < deep_.rows && deep_.at<uchar>(cy, cx) != 0;
}

}  // namespace visguide
