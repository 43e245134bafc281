#include "vision/ModelFootprint.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace visguide {

ModelFootprint::ModelFootprint(const ShapeModel& model)
{
    half_ = static_cast<int>(std::ceil(model.radius() * 0.5)) + 2;
    cells_ = cv::Mat::zeros(2 * half_ + 1, 2 * half_ + 1, CV_8U);
    for (const auto& q : model.interiorSamples())
        cells_.at<uchar>(static_cast<int>(std::floor(q.y * 0.5 + 0.5)) + half_,
                         static_cast<int>(std::floor(q.x * 0.5 + 0.5)) + half_) = 255;
    cv::morphologyEx(cells_, cells_, cv::MORPH_CLOSE,
                     cv::getStructuringElement(cv::MORPH_ELLIPSE, {7, 7}));

    constexpr int kSectors = 16;
    std::vector<double> nearest(kSectors, -1);
    for (const auto& q : model.interiorSamples()) {
        const double d = std::hypot(q.x, q.y);
        const double a = std::atan2(q.y, q.x) + CV_PI;
        const int k = std::min(kSectors - 1, static_cast<int>(a / (2 * CV_PI) * kSectors));
        if (nearest[static_cast<size_t>(k)] < 0 || d < nearest[static_cast<size_t>(k)])
            nearest[static_cast<size_t>(k)] = d;
    }
    origin_to_material_ = model.interiorSamples().empty() ? model.radius() : 0.0;
    for (double d : nearest)
        origin_to_material_ = std::max(origin_to_material_, d);
}

bool ModelFootprint::covers(double x, double y) const
{
    const int cx = static_cast<int>(std::floor(x * 0.5 + 0.5)) + half_;
    const int cy = static_cast<int>(std::floor(y * 0.5 + 0.5)) + half_;
    return cx >= 0 && cy >= 0 && cx < cells_.cols && cy < cells_.rows && cells_.at<uchar>(cy, cx) != 0;
}

}  // namespace visguide
