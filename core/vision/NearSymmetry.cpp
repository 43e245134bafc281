#include "vision/NearSymmetry.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <utility>

namespace visguide {

namespace {

// Unit normals of the outline drawn into a square grid centred on the model origin, each point
// also on its 8 neighbours (a pixel's tolerance); (0, 0) where there is no outline.
cv::Mat outlineNormals(const std::vector<ModelPoint>& points, int half) {
    cv::Mat normals(2 * half + 1, 2 * half + 1, CV_32FC2, cv::Scalar(0, 0));
    for (const ModelPoint& q : points) {
        const int x = static_cast<int>(std::lround(q.x)) + half;
        const int y = static_cast<int>(std::lround(q.y)) + half;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
                if (x + dx >= 0 && y + dy >= 0 && x + dx < normals.cols && y + dy < normals.rows)
                    normals.at<cv::Vec2f>(y + dy, x + dx) = cv::Vec2f(q.nx, q.ny);
    }
    return normals;
}

double agreementAt(const std::vector<ModelPoint>& points, const cv::Mat& normals, int half,
                   double turn) {
    const double c = std::cos(turn), s = std::sin(turn);
    double sum = 0;
    for (const ModelPoint& q : points) {
        const int x = static_cast<int>(std::lround(c * q.x - s * q.y)) + half;
        const int y = static_cast<int>(std::lround(s * q.x + c * q.y)) + half;
        if (x < 0 || y < 0 || x >= normals.cols || y >= normals.rows) continue;
        const cv::Vec2f n = normals.at<cv::Vec2f>(y, x);
        sum += std::fabs(n[0] * (c * q.nx - s * q.ny) + n[1] * (s * q.nx + c * q.ny));
    }
    return points.empty() ? 0 : sum / static_cast<double>(points.size());
}

}  // namespace

std::vector<NearTurn> nearSymmetricTurns(const ShapeModel& model, double min_agreement,
                                         double max_agreement) {
    if (model.isRound() || model.levels() == 0) return {};
    const std::vector<ModelPoint>& points = model.level(0).points;
    const int half = static_cast<int>(std::ceil(model.radius())) + 2;
    const cv::Mat normals = outlineNormals(points, half);
    std::vector<double> agreement(361);
    for (int d = 0; d <= 360; ++d)
        agreement[static_cast<size_t>(d)] = agreementAt(points, normals, half, d * CV_PI / 180);
    std::vector<std::pair<double, double>> peaks;  // (agreement, turn)
    // Turns within 10 degrees of none are the part itself, slightly off.
    for (int d = 10; d <= 350; ++d) {
        const double a = agreement[static_cast<size_t>(d)];
        if (a >= min_agreement && a < max_agreement && a >= agreement[static_cast<size_t>(d - 1)] &&
            a > agreement[static_cast<size_t>(d + 1)])
            peaks.emplace_back(a, d * CV_PI / 180);
    }
    std::sort(peaks.begin(), peaks.end(), [](const auto& a, const auto& b) { return a > b; });
    if (peaks.size() > kMaxNearSymmetricTurns) peaks.resize(kMaxNearSymmetricTurns);
    std::vector<NearTurn> turns;
    for (const auto& p : peaks) turns.push_back({p.second, p.first});
    return turns;
}

}  // namespace visguide
