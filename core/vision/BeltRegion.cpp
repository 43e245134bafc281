#include "vision/BeltRegion.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace visguide {

namespace {

constexpr int kReduction = 8;
constexpr double kMinCover = 0.20, kMaxCover = 0.85;
constexpr double kMinBorderSurrounded = 0.25;
constexpr double kMinStep = 0.30;
constexpr double kMinSolidity = 0.95;
constexpr double kMinEdgeStepShare = 0.5;
constexpr double kMinPartShare = 0.02;

// `region` (CV_8U 0/255) with its holes filled: the components of its complement that do not
// touch the image border.
cv::Mat withHolesFilled(const cv::Mat& region) {
    cv::Mat padded;
    cv::copyMakeBorder(region, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
    cv::floodFill(padded, cv::Point(0, 0), cv::Scalar(128));  // the complement open to the border
    return padded(cv::Rect(1, 1, region.cols, region.rows)) != 128;
}

// The largest 4-connected component of `cls` (CV_8U 0/255), or an empty Mat.
cv::Mat largestComponent(const cv::Mat& cls) {
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(cls, labels, stats, centroids, 4, CV_32S);
    int best = 0, best_area = 0;
    for (int i = 1; i < n; ++i)
        if (stats.at<int>(i, cv::CC_STAT_AREA) > best_area) {
            best_area = stats.at<int>(i, cv::CC_STAT_AREA);
            best = i;
        }
    if (best == 0) return {};
    return labels == best;
}

// Of the image border's pixels, the share outside `region`.
double borderShareOutside(const cv::Mat& region) {
    int outside = 0, total = 0;
    for (int x = 0; x < region.cols; ++x)
        for (int y : {0, region.rows - 1}) {
            outside += region.at<uchar>(y, x) == 0;
            ++total;
        }
    for (int y = 1; y < region.rows - 1; ++y)
        for (int x : {0, region.cols - 1}) {
            outside += region.at<uchar>(y, x) == 0;
            ++total;
        }
    return total > 0 ? static_cast<double>(outside) / total : 0;
}

// Area over the area of its convex hull: a table or a belt is convex, a region of a natural
// scene that happens to share a grey class is not.
double solidity(const cv::Mat& region) {
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(region.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    if (contours.size() != 1) return 0;
    std::vector<cv::Point> hull;
    cv::convexHull(contours[0], hull);
    const double hull_area = cv::contourArea(hull);
    return hull_area > 0 ? cv::contourArea(contours[0]) / hull_area : 0;
}

// The 25th percentile over the region's edge of the grey step across it, read a pixel beyond
// the edge pixel on either side: large at a table's frame all round, small where a lighting
// gradient crosses a threshold over a quarter of the edge or more (the median was fooled by a
// belt whose gradient split it where dark parts lay across the split: the parts' edges made
// the upper half of the steps).
double lowerQuartileEdgeStep(const cv::Mat& small, const cv::Mat& region) {
    std::vector<float> steps;
    const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
    for (int y = 0; y < region.rows; ++y)
        for (int x = 0; x < region.cols; ++x) {
            if (!region.at<uchar>(y, x)) continue;
            for (int k = 0; k < 4; ++k) {
                const int ox = x + dx[k], oy = y + dy[k];    // the neighbour outside
                const int ix = x - dx[k], iy = y - dy[k];    // a pixel further inside
                const int fx = ox + dx[k], fy = oy + dy[k];  // a pixel further outside
                if (fx < 0 || fy < 0 || fx >= region.cols || fy >= region.rows) continue;
                if (ix < 0 || iy < 0 || ix >= region.cols || iy >= region.rows) continue;
                if (region.at<uchar>(oy, ox)) continue;
                steps.push_back(std::abs(static_cast<float>(small.at<uchar>(iy, ix)) -
                                         static_cast<float>(small.at<uchar>(fy, fx))));
            }
        }
    if (steps.empty()) return 0;
    std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 4),
                     steps.end());
    return steps[steps.size() / 4];
}

// The candidate table of one grey class (CV_8U 0/255 over `small`), or an empty Mat when it
// does not qualify (see the header).
cv::Mat tableOfClass(const cv::Mat& small, const cv::Mat& cls) {
    const cv::Mat largest = largestComponent(cls);
    if (largest.empty()) return {};
    const cv::Mat table = withHolesFilled(largest);
    const int table_area = cv::countNonZero(table);
    // A table without parts on it cannot be told from one large part on a belt.
    if (table_area - cv::countNonZero(largest) < kMinPartShare * table_area) return {};
    const double cover = table_area / static_cast<double>(table.total());
    if (cover < kMinCover || cover > kMaxCover) return {};
    if (borderShareOutside(table) < kMinBorderSurrounded) return {};
    if (solidity(table) < kMinSolidity) return {};
    const double table_grey = cv::mean(small, largest)[0];
    const double beyond_grey = cv::mean(small, table == 0)[0];
    const double contrast = std::abs(table_grey - beyond_grey);
    if (contrast < kMinStep * std::max(table_grey, beyond_grey)) return {};
    if (lowerQuartileEdgeStep(small, table) < kMinEdgeStepShare * contrast) return {};
    return table;
}

// The two thresholds that split `small`'s grey levels into three classes with the largest
// between-class variance (Otsu's rule for three classes): a mid-grey belt between darker parts
// and brighter surroundings (or the reverse), which two classes put together with one of them.
std::pair<int, int> threeClassThresholds(const cv::Mat& small) {
    std::vector<double> count(257, 0), sum(257, 0);  // prefix sums over grey 0..255
    for (int y = 0; y < small.rows; ++y)
        for (int x = 0; x < small.cols; ++x) count[small.at<uchar>(y, x) + 1] += 1;
    for (int g = 1; g <= 256; ++g) {
        sum[g] = sum[g - 1] + (g - 1) * count[g];
        count[g] += count[g - 1];
    }
    auto term = [&](int from, int to) {  // grey levels [from, to): n * mean^2
        const double n = count[to] - count[from];
        const double s = sum[to] - sum[from];
        return n > 0 ? s * s / n : 0.0;
    };
    double best = -1;
    std::pair<int, int> out{85, 170};
    for (int t1 = 1; t1 < 255; ++t1)
        for (int t2 = t1 + 1; t2 < 256; ++t2) {
            const double v = term(0, t1) + term(t1, t2) + term(t2, 256);
            if (v > best) {
                best = v;
                out = {t1, t2};
            }
        }
    return out;
}

}  // namespace

cv::Mat findBeltRegion(const cv::Mat& grey) {
    CV_Assert(grey.type() == CV_8UC1);
    if (grey.cols < 4 * kReduction || grey.rows < 4 * kReduction) return {};
    cv::Mat small;
    cv::resize(grey, small, cv::Size(grey.cols / kReduction, grey.rows / kReduction), 0, 0,
               cv::INTER_AREA);
    cv::Mat bright;
    cv::threshold(small, bright, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
    const std::pair<int, int> t = threeClassThresholds(small);
    const cv::Mat middle = (small >= t.first) & (small < t.second);
    cv::Mat best;
    int best_cover = 0;
    for (const cv::Mat& cls : {bright, cv::Mat(bright == 0), middle}) {
        const cv::Mat table = tableOfClass(small, cls);
        if (!table.empty() && cv::countNonZero(table) > best_cover) {
            best_cover = cv::countNonZero(table);
            best = table;
        }
    }
    if (best.empty()) return {};
    cv::erode(best, best, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}), {-1, -1}, 1,
              cv::BORDER_CONSTANT, cv::Scalar(0));
    cv::Mat full;
    cv::resize(best, full, grey.size(), 0, 0, cv::INTER_NEAREST);
    return full;
}

cv::Mat beltRegionOr(const cv::Mat& roi, const cv::Mat& grey) {
    return roi.empty() ? findBeltRegion(grey) : roi;
}

}  // namespace visguide
