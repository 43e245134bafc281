#include "vision/Segmenter.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "vision/GreyImage.h"

namespace visguide {

cv::Mat toGrey8(const cv::Mat& image, const char* who) {
    try {
        return toGreyImage8(image);
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(std::string(who) + ": " + e.what());
    }
}

namespace {

double medianOf(std::vector<float>& v) {
    if (v.empty()) return 0;
    auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    return *mid;
}

// medianOf for values >= 0 (not -0): the same element (the (n/2)-th smallest), found through a
// histogram of the values' top 16 bits -- monotonic for non-negative floats -- and nth_element
// over the one bin that holds it: a few times faster than nth_element on a whole frame's
// subsample. `v` is left unchanged.
double medianOfNonNegative(const std::vector<float>& v) {
    constexpr size_t kBins = 1u << 16;
    if (v.size() < kBins) {
        std::vector<float> copy = v;
        return medianOf(copy);
    }
    // Scratch buffers are kept per thread: a frame's worth of fresh pages on every call cost
    // more in page faults than the work itself.
    thread_local std::vector<std::uint32_t> count;
    count.assign(kBins, 0);
    for (float f : v) {
        std::uint32_t bits;
        std::memcpy(&bits, &f, sizeof bits);
        ++count[bits >> 16];
    }
    if (std::accumulate(count.begin() + kBins / 2, count.end(), std::uint64_t{0}) > 0) {
        std::vector<float> copy = v;  // a negative value: not for this shortcut
        return medianOf(copy);
    }
    const size_t k = v.size() / 2;
    size_t below = 0, bin = 0;
    for (; bin < kBins; ++bin) {
        if (below + count[bin] > k) break;
        below += count[bin];
    }
    thread_local std::vector<float> inBin;
    inBin.clear();
    for (float f : v) {
        std::uint32_t bits;
        std::memcpy(&bits, &f, sizeof bits);
        if ((bits >> 16) == bin) inBin.push_back(f);
    }
    auto mid = inBin.begin() + static_cast<std::ptrdiff_t>(k - below);
    std::nth_element(inBin.begin(), mid, inBin.end());
    return *mid;
}

// N = pol * (I / max(B, 1) - 1) at pixels x0, x0 + step, ... < x1 of row y, into out[0..]: the
// one formula behind the frame mask, every window mask and the threshold's statistics, so that
// they agree bit for bit.
class RowFlattener {
  public:
    explicit RowFlattener(const BeltModel& belt)
        : belt_(belt),
          gain_(static_cast<float>(belt.reference_gain)),
          pol_(static_cast<float>(belt.polarity)) {}

    void operator()(const uchar* grey_row, int y, int x0, int x1, int step, float* out) const {
        if (!belt_.reference.empty()) {
            const float* r = belt_.reference.ptr<float>(y);
            for (int x = x0; x < x1; x += step)
                *out++ =
                    pol_ * (static_cast<float>(grey_row[x]) / std::max(r[x] * gain_, 1.0f) - 1.0f);
        } else {
            const float* b = belt_.background.ptr<float>(y);
            for (int x = x0; x < x1; x += step)
                *out++ = pol_ * (static_cast<float>(grey_row[x]) / std::max(b[x], 1.0f) - 1.0f);
        }
    }

  private:
    const BeltModel& belt_;
    float gain_, pol_;
};

}  // namespace

Segmenter::Segmenter(SegmenterSettings settings) : settings_(settings) {
    if (settings_.polynomial_order < 0 || settings_.polynomial_order > 4)
        throw std::invalid_argument("Segmenter: polynomial order " +
                                    std::to_string(settings_.polynomial_order) +
                                    " out of range 0..4");
    if (settings_.model_downsample < 1)
        throw std::invalid_argument("Segmenter: model_downsample must be >= 1");
    if (settings_.expected_polarity < -1 || settings_.expected_polarity > 1)
        throw std::invalid_argument("Segmenter: expected_polarity must be -1, 0 or +1");
    if (settings_.polarity < -1 || settings_.polarity > 1)
        throw std::invalid_argument("Segmenter: polarity must be -1, 0 or +1");
    if (!(settings_.max_reference_gain_change > 1))
        throw std::invalid_argument("Segmenter: max_reference_gain_change must be > 1");
}

Segmenter Segmenter::withPolarity(int polarity) const {
    SegmenterSettings settings = settings_;
    settings.polarity = polarity;
    Segmenter out(settings);  // checks it
    out.reference_ = reference_;
    out.reference_small_ = reference_small_;
    out.reference_mean_ = reference_mean_;
    return out;
}

void Segmenter::setReference(const cv::Mat& empty_scene) {
    // A new buffer: belt models fitted earlier share the old one and must keep it.
    cv::Mat reference;
    toGrey8(empty_scene, "Segmenter::setReference").convertTo(reference, CV_32F);
    reference_ = reference;
    reference_mean_ = cv::mean(reference_)[0];
    cv::resize(reference_, reference_small_, modelSize(reference_.size()), 0, 0, cv::INTER_AREA);
}

cv::Size Segmenter::modelSize(const cv::Size& image) const {
    const int ds =
        std::max(1, std::min(settings_.model_downsample, std::min(image.width, image.height) / 16));
    return {std::max(1, image.width / ds), std::max(1, image.height / ds)};
}

void Segmenter::clearReference() {
    reference_.release();
    reference_small_.release();
    reference_mean_ = 0;
}

BeltModel Segmenter::fitBelt(const cv::Mat& image) const {
    return fitBeltOnGrey(toGrey8(image, "Segmenter::segment"), cv::Mat());
}

BeltModel Segmenter::fitBelt(const cv::Mat& image, const cv::Mat& roi) const {
    return fitBeltOnGrey(toGrey8(image, "Segmenter::segment"), roi);
}

namespace {

void requireRoiFor(const cv::Mat& grey, const cv::Mat& roi) {
    if (roi.empty()) return;
    if (roi.type() != CV_8UC1 || roi.size() != grey.size())
        throw std::invalid_argument(
            "Segmenter::segment: the region of interest must be an 8-bit "
            "mask of the image's size (" +
            std::to_string(grey.cols) + "x" + std::to_string(grey.rows) + "), got " +
            std::to_string(roi.cols) + "x" + std::to_string(roi.rows));
}

// Otsu's threshold and the part level (the median above it) of kSign * `sample`'s positive
// values, `max_value` their maximum.
struct SideLevel {
    double otsu = 0, level = 0;
};
template <int kSign>
SideLevel otsuLevel(const std::vector<float>& sample, float max_value) {
    constexpr float sign = static_cast<float>(kSign);
    constexpr int bins = 256;
    // Per-thread scratch (see medianOfNonNegative).
    thread_local std::vector<float> fg;
    thread_local std::vector<std::uint8_t> binOf;
    // The bins first (a loop the compiler vectorises, divisions included), then counted in four
    // interleaved integer histograms (no store-to-load chain on one counter).
    binOf.resize(sample.size());
    for (size_t i = 0; i < sample.size(); ++i)
        binOf[i] = static_cast<std::uint8_t>(
            std::clamp(static_cast<int>(std::max(0.0f, sign * sample[i]) / max_value * (bins - 1)),
                       0, bins - 1));
    std::vector<int> counts(4 * bins, 0);
    for (size_t i = 0; i < sample.size(); ++i) ++counts[(i & 3) * bins + binOf[i]];
    std::vector<double> hist(bins, 0.0);
    for (int b = 0; b < bins; ++b)
        hist[static_cast<size_t>(b)] =
            counts[static_cast<size_t>(b)] + counts[bins + static_cast<size_t>(b)] +
            counts[2 * bins + static_cast<size_t>(b)] + counts[3 * bins + static_cast<size_t>(b)];
    double total = 0, sumAll = 0;
    for (int i = 0; i < bins; ++i) {
        total += hist[static_cast<size_t>(i)];
        sumAll += i * hist[static_cast<size_t>(i)];
    }
    double wB = 0, sumB = 0, best = -1;
    int bestT = 1;
    for (int t = 0; t < bins - 1; ++t) {
        wB += hist[static_cast<size_t>(t)];
        sumB += t * hist[static_cast<size_t>(t)];
        const double wF = total - wB;
        if (wB <= 0 || wF <= 0) continue;
        const double mB = sumB / wB, mF = (sumAll - sumB) / wF;
        const double between = wB * wF * (mB - mF) * (mB - mF);
        if (between > best) {
            best = between;
            bestT = t;
        }
    }
    SideLevel out;
    out.otsu = (bestT + 0.5) / (bins - 1) * max_value;
    fg.clear();
    for (float v : sample)
        if (sign * v > out.otsu) fg.push_back(sign * v);
    out.level = fg.empty() ? out.otsu : medianOfNonNegative(fg);
    return out;
}

// Parts of the other polarity (SegmenterSettings::min_part_area_px): on the 2x2 subsample `grid`
// of N (belt.polarity's sign), a region where -N passes the other side's threshold, as large as
// a part, not mostly clipped, and bordered mostly by belt rather than by this side's parts (a
// highlight on a dark part, a print on a light one). `sample`: N's values inside the region of
// interest.
// The other side's part level must be this share of this side's at least.
constexpr double kMinOtherContrast = 0.2;
// ... and this many times the threshold's noise floor (a dark cloth's shadows and gaps on
// skimage's coins.png lie at 0.76 of it).
constexpr double kMinOtherNoise = 1.5;
// The border looked at, in subsample pixels: wider than the rim of a highlight on a part, where
// the highlight's light and the part's dark add up to the belt's grey.
constexpr int kBorderWidth = 3;
// ... and of the region's own size (the square root of its area): a wide soft highlight's rim
// is wide.
constexpr double kBorderShare = 0.25;
// A part's plateau share at least (see plateauShare): flat rendered plates 0.94-0.95, the soft
// highlight over a dark part's end in VisionBench's glare scene 8 0.71.
constexpr double kMinPlateauShare = 0.8;
// Whether most of a region of the subsample (`region` at `tl` on it) is clipped in `grey`: a
// specular highlight's core, not a part.
bool mostlyClipped(const cv::Mat& region, const cv::Point& tl, const cv::Mat& grey) {
    int inside = 0, clipped = 0;
    for (int y = 0; y < region.rows; ++y)
        for (int x = 0; x < region.cols; ++x) {
            if (!region.at<uchar>(y, x)) continue;
            ++inside;
            clipped += grey.at<uchar>(2 * (tl.y + y), 2 * (tl.x + x)) >= kClippedGrey ? 1 : 0;
        }
    return 2 * clipped > inside;
}

// The values of `levels` over a region (`region`, 255 inside, of the same size).
std::vector<float> regionValues(const cv::Mat& region, const cv::Mat& levels) {
    std::vector<float> values;
    for (int y = 0; y < region.rows; ++y)
        for (int x = 0; x < region.cols; ++x)
            if (region.at<uchar>(y, x)) values.push_back(levels.at<float>(y, x));
    return values;
}

// The share of a region's `values` at half its high level (their 90th percentile) or more: a
// part is a plateau ending at its sharp edge, a highlight's light fades over its width.
double plateauShare(std::vector<float> values) {
    if (values.empty()) return 0;
    auto high = values.begin() + static_cast<std::ptrdiff_t>(values.size() * 9 / 10);
    std::nth_element(values.begin(), high, values.end());
    const float half = 0.5f * *high;
    const auto at_least_half =
        std::count_if(values.begin(), values.end(), [&](float v) { return v >= half; });
    return static_cast<double>(at_least_half) / static_cast<double>(values.size());
}

// The median of a region's `values`.
double medianLevel(std::vector<float> values) {
    if (values.empty()) return 0;
    auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), mid, values.end());
    return *mid;
}

// Of the connected regions of `candidates` (CV_8U, the subsample) as large as a part, those that
// look like parts lying on the belt rather than light on one: not mostly clipped, a plateau, and
// bordered mostly by belt rather than by `stronger` parts. Their median `levels`, where `wanted`
// (given that level) holds. `candidates` is 0 outside the region of interest.
std::vector<double> partRegionLevels(const cv::Mat& candidates, const cv::Mat& levels,
                                     const cv::Mat& stronger, const cv::Mat& grey, double min_area,
                                     const std::function<bool(double)>& wanted) {
    std::vector<double> out;
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(candidates, labels, stats, centroids, 8, CV_32S);
    for (int i = 1; i < n; ++i) {
        if (stats.at<int>(i, cv::CC_STAT_AREA) < min_area) continue;
        const int w = std::max(kBorderWidth,
                               static_cast<int>(std::lround(
                                   kBorderShare * std::sqrt(stats.at<int>(i, cv::CC_STAT_AREA)))));
        const cv::Rect box =
            cv::Rect(stats.at<int>(i, cv::CC_STAT_LEFT) - w, stats.at<int>(i, cv::CC_STAT_TOP) - w,
                     stats.at<int>(i, cv::CC_STAT_WIDTH) + 2 * w,
                     stats.at<int>(i, cv::CC_STAT_HEIGHT) + 2 * w) &
            cv::Rect(0, 0, candidates.cols, candidates.rows);
        const cv::Mat region = labels(box) == i;
        const std::vector<float> values = regionValues(region, levels(box));
        const double level = medianLevel(values);
        if (!wanted(level) || mostlyClipped(region, box.tl(), grey)) continue;
        if (plateauShare(values) < kMinPlateauShare) continue;
        cv::Mat ring;
        cv::dilate(region, ring,
                   cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * w + 1, 2 * w + 1}));
        ring &= ~region;
        const int border = cv::countNonZero(ring);
        if (border > 0 && cv::countNonZero(ring & stronger(box)) < 0.5 * border)
            out.push_back(level);
    }
    return out;
}

// `mask` (the subsample) set to 0 outside `roi` (the image's; empty: everywhere inside).
cv::Mat insideRoi(cv::Mat mask, const cv::Mat& roi) {
    if (roi.empty()) return mask;
    cv::Mat inside;
    cv::resize(roi, inside, mask.size(), 0, 0, cv::INTER_NEAREST);
    mask.setTo(0, inside == 0);
    return mask;
}

// Parts of the other polarity (SegmenterSettings::min_part_area_px): on the 2x2 subsample `grid`
// of N (belt.polarity's sign), a region where -N passes the other side's threshold that is a
// part (partRegionLevels), not a highlight on a dark part or a print on a light one.
// `sample`: N's values inside the region of interest.
void findOtherSide(const cv::Mat& grey, const std::vector<float>& sample, const cv::Mat& grid,
                   const cv::Mat& roi, double floorT, const SegmenterSettings& settings,
                   BeltModel& belt) {
    // Too few pixels of the other sign off the noise for a part: most frames stop here.
    const double min_area = settings.min_part_area_px / 4;  // subsample pixels
    const float below = static_cast<float>(-floorT);
    float otherMax = 0;
    std::size_t off = 0;
    for (float v : sample) {
        off += v < below ? 1 : 0;
        otherMax = std::max(otherMax, -v);
    }
    if (static_cast<double>(off) < min_area) return;
    const SideLevel side = otsuLevel<-1>(sample, otherMax);
    // A part's contrast, not the belt's unevenness, a soft light on it or its noise.
    if (side.level < kMinOtherContrast * belt.part_contrast || side.level < kMinOtherNoise * floorT)
        return;
    const double threshold =
        std::max(floorT, std::min(side.otsu, settings.max_edge_fraction * side.level));
    const cv::Mat other = insideRoi(-grid > threshold, roi);
    if (partRegionLevels(other, -grid, grid > belt.threshold, grey, min_area, [](double) {
            return true;
        }).empty())
        return;
    belt.two_sided = true;
    belt.other_threshold = threshold;
    belt.other_contrast = side.level;
    belt.faintest_contrast = std::min(belt.faintest_contrast, side.level);
}

// Parts of this polarity too faint for the frame's threshold (parts of another colour, a light
// grey part among black ones): a region off the noise floor that is a part (partRegionLevels),
// at most kMaxFaintShare of the frame's part level, whose level the threshold would cut above
// max_edge_fraction of its own. The threshold comes down to that fraction of the faintest one's
// level, the noise floor at least; the part level stays the frame's.
// A part at most this share of the frame's part level is faint (the frame's threshold, at 30% of
// that level, would cut at 60% of this part's or more).
constexpr double kMaxFaintShare = 0.5;
void findFainterParts(const cv::Mat& grey, const cv::Mat& grid, const cv::Mat& roi, double floorT,
                      const SegmenterSettings& settings, BeltModel& belt) {
    const double fraction = settings.max_edge_fraction;
    if (belt.threshold <= floorT) return;  // at the floor already
    // Apart from the stronger parts and their edges' blur (a faint part may touch one).
    cv::Mat stronger;
    cv::dilate(grid > kMaxFaintShare * belt.part_contrast, stronger,
               cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5}));
    const std::vector<double> faint = partRegionLevels(
        insideRoi((grid > floorT) & ~stronger, roi), grid, stronger, grey,
        settings.min_part_area_px / 4, [&](double level) {
            return level < kMaxFaintShare * belt.part_contrast &&
                   level * fraction < belt.threshold && level >= kMinOtherNoise * floorT;
        });
    if (faint.empty()) return;
    const double faintest = *std::min_element(faint.begin(), faint.end());
    belt.threshold = std::max(floorT, fraction * faintest);
    belt.faintest_contrast = std::min(belt.faintest_contrast, faintest);
}
}  // namespace

BeltModel Segmenter::fitBeltOnGrey(const cv::Mat& grey, const cv::Mat& roi) const {
    requireRoiFor(grey, roi);
    if (!reference_.empty() && reference_.size() != grey.size())
        throw std::invalid_argument(
            "Segmenter::segment: image is " + std::to_string(grey.cols) + "x" +
            std::to_string(grey.rows) + " but the empty-scene reference is " +
            std::to_string(reference_.cols) + "x" + std::to_string(reference_.rows));

    cv::Mat small;
    cv::resize(grey, small, modelSize(grey.size()), 0, 0, cv::INTER_AREA);
    small.convertTo(small, CV_32F);
    const int n = small.rows * small.cols;

    cv::Mat bgSmall(small.size(), CV_32F);
    // Inside the region of interest: small pixels wholly inside it.
    std::vector<uchar> inRoi(static_cast<size_t>(n), 1);
    if (!roi.empty()) {
        cv::Mat roiSmall;
        cv::resize(roi > 0, roiSmall, small.size(), 0, 0, cv::INTER_AREA);
        int inside = 0;
        for (int i = 0; i < n; ++i)
            inside += inRoi[static_cast<size_t>(i)] = roiSmall.ptr<uchar>()[i] > 250 ? 1 : 0;
        if (inside < 16)
            throw std::invalid_argument(
                "Segmenter::segment: the region of interest holds too little of the image to "
                "model the belt (" +
                std::to_string(cv::countNonZero(roi)) + " px)");
    }
    std::vector<uchar> inlier = inRoi;
    std::vector<float> tmp(static_cast<size_t>(n));
    std::vector<float> abs;
    abs.reserve(static_cast<size_t>(n));
    double sigmaSmall = 0.01;
    int pass = 0;

    auto updateInliers = [&]() {
        // Robust sigma of the ratio residual over the current inliers, then a new inlier set.
        const float* sm = small.ptr<float>();
        const float* bg = bgSmall.ptr<float>();
        for (int i = 0; i < n; ++i)
            tmp[static_cast<size_t>(i)] = sm[i] / std::max(1.0f, bg[i]) - 1.0f;
        abs.clear();
        for (int i = 0; i < n; ++i)
            if (inlier[static_cast<size_t>(i)])
                abs.push_back(std::fabs(tmp[static_cast<size_t>(i)]));
        sigmaSmall = std::max(0.002, 1.4826 * medianOf(abs));
        // Parts may cover a third of the view: a capped, shrinking window keeps them out of the
        // first fits, where the MAD alone would still be inflated by them.
        static const double caps[] = {0.35, 0.25, 0.15, 0.1};
        const double cap = pass < 4 ? caps[pass] : 1.0;
        ++pass;
        const double lim = std::min(cap, std::max(3.0 * sigmaSmall, 0.02));
        for (int i = 0; i < n; ++i)
            inlier[static_cast<size_t>(i)] =
                inRoi[static_cast<size_t>(i)] && std::fabs(tmp[static_cast<size_t>(i)]) < lim;
    };

    const cv::Mat& refSmall = reference_small_;

    {
        // Start from a flat belt at the median: the belt covers most of the view.
        std::vector<float> all;
        for (int i = 0; i < n; ++i)
            if (inRoi[static_cast<size_t>(i)]) all.push_back(small.ptr<float>()[i]);
        bgSmall.setTo(medianOf(all));
        if (!refSmall.empty()) {
            std::vector<float> ratio;
            for (int i = 0; i < n; ++i)
                if (inRoi[static_cast<size_t>(i)])
                    ratio.push_back(small.ptr<float>()[i] /
                                    std::max(1.0f, refSmall.ptr<float>()[i]));
            bgSmall = refSmall * medianOf(ratio);
        }
        updateInliers();
    }

    const int order = settings_.polynomial_order;
    const int nt = (order + 1) * (order + 2) / 2;
    // The polynomial terms x^i y^j of every small pixel, once (the same at every iteration),
    // from the powers of each column's x and each row's y (coordinates scaled to [-1, 1]).
    std::vector<double> termsAt;
    if (refSmall.empty()) {
        const size_t po = static_cast<size_t>(order) + 1;
        std::vector<double> xPow(static_cast<size_t>(small.cols) * po),
            yPow(static_cast<size_t>(small.rows) * po);
        for (int x = 0; x < small.cols; ++x)
            for (int i = 0; i <= order; ++i)
                xPow[static_cast<size_t>(x) * po + static_cast<size_t>(i)] =
                    std::pow(2.0 * (x + 0.5) / small.cols - 1, i);
        for (int y = 0; y < small.rows; ++y)
            for (int i = 0; i <= order; ++i)
                yPow[static_cast<size_t>(y) * po + static_cast<size_t>(i)] =
                    std::pow(2.0 * (y + 0.5) / small.rows - 1, i);
        termsAt.resize(static_cast<size_t>(n) * static_cast<size_t>(nt));
        for (int y = 0; y < small.rows; ++y)
            for (int x = 0; x < small.cols; ++x) {
                double* t = termsAt.data() + static_cast<size_t>(y * small.cols + x) * nt;
                const double* xp = xPow.data() + static_cast<size_t>(x) * po;
                const double* yp = yPow.data() + static_cast<size_t>(y) * po;
                int k = 0;
                for (int d = 0; d <= order; ++d)
                    for (int i = d; i >= 0; --i)
                        t[k++] = xp[i] * yp[d - i];  // as terms() orders them
            }
    }
    cv::Mat coeffs;
    for (int iter = 0; iter < 6; ++iter) {
        if (!refSmall.empty()) {
            double sw = 0, swr = 0;
            for (int i = 0; i < n; ++i)
                if (inlier[static_cast<size_t>(i)]) {
                    sw += refSmall.ptr<float>()[i] * refSmall.ptr<float>()[i];
                    swr += refSmall.ptr<float>()[i] * small.ptr<float>()[i];
                }
            if (sw <= 0) break;
            bgSmall = refSmall * (swr / sw);
        } else {
            cv::Mat A = cv::Mat::zeros(nt, nt, CV_64F), b = cv::Mat::zeros(nt, 1, CV_64F);
            int used = 0;
            for (int i = 0; i < n; ++i) {
                if (!inlier[static_cast<size_t>(i)]) continue;
                const double* t = termsAt.data() + static_cast<size_t>(i) * nt;
                const double z = small.ptr<float>()[i];
                for (int r = 0; r < nt; ++r) {
                    b.at<double>(r) += t[r] * z;
                    double* Ar = A.ptr<double>(r);
                    for (int c = 0; c < nt; ++c) Ar[c] += t[r] * t[c];
                }
                ++used;
            }
            if (used < 4 * nt) break;
            if (!cv::solve(A, b, coeffs, cv::DECOMP_SVD)) break;
            const double* co = coeffs.ptr<double>();
            float* bg = bgSmall.ptr<float>();
            for (int i = 0; i < n; ++i) {
                const double* t = termsAt.data() + static_cast<size_t>(i) * nt;
                double z = 0;
                for (int r = 0; r < nt; ++r) z += co[r] * t[r];
                bg[i] = static_cast<float>(z);
            }
        }
        updateInliers();
    }

    // Polarity: the sign most outliers share.
    double pos = 0, neg = 0;
    for (int i = 0; i < n; ++i) {
        const float r = tmp[static_cast<size_t>(i)];
        if (inRoi[static_cast<size_t>(i)] && std::fabs(r) > 5 * sigmaSmall)
            (r > 0 ? pos : neg) += std::fabs(r);
    }
    BeltModel belt;
    belt.image_size = grey.size();
    belt.polarity = settings_.polarity != 0 ? settings_.polarity : pos >= neg ? 1 : -1;

    if (!reference_.empty()) {
        belt.reference = reference_;
        belt.reference_gain = cv::mean(bgSmall)[0] / std::max(1e-6, cv::mean(refSmall)[0]);
        belt.background_level = belt.reference_gain * reference_mean_;
    } else {
        cv::resize(bgSmall, belt.background, grey.size(), 0, 0, cv::INTER_LINEAR);
        belt.background_level = cv::mean(belt.background)[0];
    }

    // Full-resolution noise and Otsu on a subsample (every 2nd row and column) of N.
    const RowFlattener flatten(belt);
    const int per_row = (grey.cols + 1) / 2;
    // Per-thread scratch (see medianOfNonNegative).
    thread_local std::vector<float> sample, absS, grid;
    sample.resize(static_cast<size_t>(per_row) * static_cast<size_t>((grey.rows + 1) / 2));
    for (int y = 0, k = 0; y < grey.rows; y += 2, ++k)
        flatten(grey.ptr<uchar>(y), y, 0, grey.cols, 2,
                sample.data() + static_cast<size_t>(k) * per_row);
    // The noise from the belt alone: pixels whose downsampled pixel the fit kept as belt (parts
    // may cover half a real photograph; their levels would inflate a MAD over all pixels).
    absS.clear();
    for (int y = 0, k = 0; y < grey.rows; y += 2, ++k) {
        const int sy = std::min(small.rows - 1, y * small.rows / grey.rows);
        const uchar* beltRow = inlier.data() + static_cast<size_t>(sy) * small.cols;
        const float* row = sample.data() + static_cast<size_t>(k) * per_row;
        for (int j = 0; j < per_row; ++j)
            if (beltRow[std::min(small.cols - 1, 2 * j * small.cols / grey.cols)])
                absS.push_back(std::fabs(row[j]));
    }
    // The subsample as an image (rows of per_row), for the other side's regions.
    if (settings_.min_part_area_px > 0) grid = sample;
    if (!roi.empty()) {
        // Only the pixels inside the region count for the noise and the threshold.
        size_t kept = 0;
        for (int y = 0, k = 0; y < grey.rows; y += 2, ++k) {
            const uchar* r = roi.ptr<uchar>(y);
            for (int j = 0; j < per_row; ++j)
                if (r[2 * j])
                    sample[kept++] =
                        sample[static_cast<size_t>(k) * per_row + static_cast<size_t>(j)];
        }
        sample.resize(kept);
        if (sample.empty())
            throw std::invalid_argument("Segmenter::segment: the region of interest is empty");
    }
    if (absS.size() < 64)
        for (float v : sample) absS.push_back(std::fabs(v));
    const double sigma = std::max(1e-4, 1.4826 * medianOfNonNegative(absS));
    belt.noise_sigma = sigma;

    double sampleMax = 0;
    cv::minMaxIdx(cv::Mat(1, static_cast<int>(sample.size()), CV_32F, sample.data()), nullptr,
                  &sampleMax);
    const float maxV = std::max(0.0f, static_cast<float>(sampleMax));
    const double floorT = settings_.noise_sigmas * sigma;

    // Doubt (see the header): the "belt" that was fitted may be the parts.
    if (!reference_.empty()) {
        const double f = settings_.max_reference_gain_change;
        if (!(belt.reference_gain >= 1 / f && belt.reference_gain <= f)) {
            belt.belt_doubtful = true;
            belt.belt_doubt = "the belt fitted at " + std::to_string(belt.reference_gain) +
                              " x the empty-scene reference (allowed 1/" + std::to_string(f) +
                              " .. " + std::to_string(f) + "): the input is probably mostly part";
        }
    }
    if (settings_.expected_polarity != 0 && maxV > floorT &&
        belt.polarity != settings_.expected_polarity) {
        belt.belt_doubtful = true;
        belt.belt_doubt += std::string(belt.belt_doubt.empty() ? "" : "; ") + "the outliers are " +
                           (belt.polarity > 0 ? "brighter" : "darker") +
                           " than the fitted belt, parts are expected " +
                           (settings_.expected_polarity > 0 ? "brighter" : "darker") +
                           ": the input is probably mostly part";
    }

    if (maxV <= floorT) {
        // Nothing stands out of the belt: an empty scene.
        belt.empty_scene = true;
        belt.threshold = floorT;
        belt.part_contrast = 0;
        return belt;
    }
    const SideLevel side = otsuLevel<1>(sample, maxV);
    belt.part_contrast = side.level;
    belt.faintest_contrast = side.level;
    belt.threshold =
        std::max(floorT, std::min(side.otsu, settings_.max_edge_fraction * side.level));
    if (settings_.min_part_area_px > 0) {
        const cv::Mat subsample(static_cast<int>(grid.size()) / per_row, per_row, CV_32F,
                                grid.data());
        findFainterParts(grey, subsample, roi, floorT, settings_, belt);
        findOtherSide(grey, sample, subsample, roi, floorT, settings_, belt);
    }
    return belt;
}

namespace {
// The factor from N to the normalised image (1 = the part level; N itself for an empty scene).
float toPartLevel(const BeltModel& belt) {
    return belt.empty_scene ? 1.0f : static_cast<float>(1.0 / belt.part_contrast);
}

// A two-sided frame's row: the mask of either side and, in place of N, each side's level.
void levelBothSides(const BeltModel& belt, float* N, uchar* mask, int n) {
    const float thr = static_cast<float>(belt.threshold);
    const float other_thr = static_cast<float>(belt.other_threshold);
    const float ours = static_cast<float>(1.0 / belt.part_contrast);
    const float theirs = static_cast<float>(1.0 / belt.other_contrast);
    for (int x = 0; x < n; ++x) {
        mask[x] = N[x] > thr || -N[x] > other_thr ? 255 : 0;
        N[x] = N[x] >= 0 ? N[x] * ours : -N[x] * theirs;
    }
}
}  // namespace

Segmentation Segmenter::segment(const cv::Mat& image) const { return segment(image, cv::Mat()); }

Segmentation Segmenter::segment(const cv::Mat& image, const cv::Mat& roi) const {
    const cv::Mat grey = toGrey8(image, "Segmenter::segment");
    const BeltModel belt = fitBeltOnGrey(grey, roi);
    Segmentation out;
    out.polarity = belt.polarity;
    out.two_sided = belt.two_sided;
    out.noise_sigma = belt.noise_sigma;
    out.background_level = belt.background_level;
    out.part_contrast = belt.part_contrast;
    out.faintest_contrast = belt.faintest_contrast;
    out.belt_doubtful = belt.belt_doubtful;
    out.belt_doubt = belt.belt_doubt;
    if (!belt.reference.empty())
        out.background = belt.reference * belt.reference_gain;
    else
        out.background = belt.background;

    // One pass: N, the mask, then N normalised in place.
    const RowFlattener flatten(belt);
    const float thr = static_cast<float>(belt.threshold);
    const float toLevel = toPartLevel(belt);
    out.normalized.create(grey.size(), CV_32F);
    out.mask.create(grey.size(), CV_8U);
    long long belt_pixels = 0, belt_clipped = 0;
    for (int y = 0; y < grey.rows; ++y) {
        float* N = out.normalized.ptr<float>(y);
        uchar* m = out.mask.ptr<uchar>(y);
        const uchar* g = grey.ptr<uchar>(y);
        const uchar* inside = roi.empty() ? nullptr : roi.ptr<uchar>(y);
        flatten(g, y, 0, grey.cols, 1, N);
        if (belt.two_sided) {
            levelBothSides(belt, N, m, grey.cols);
            for (int x = 0; x < grey.cols; ++x)
                if (!m[x] && (!inside || inside[x])) {
                    ++belt_pixels;
                    belt_clipped += (g[x] == 0 || g[x] >= kClippedGrey) ? 1 : 0;
                }
            continue;
        }
        for (int x = 0; x < grey.cols; ++x) {
            m[x] = !belt.empty_scene && N[x] > thr ? 255 : 0;
            N[x] *= toLevel;
            if (!m[x] && (!inside || inside[x])) {
                ++belt_pixels;
                belt_clipped += (g[x] == 0 || g[x] >= kClippedGrey) ? 1 : 0;
            }
        }
    }
    out.belt_clipped_fraction =
        belt_pixels > 0 ? static_cast<double>(belt_clipped) / static_cast<double>(belt_pixels) : 0;
    out.threshold = belt.empty_scene ? belt.threshold : belt.threshold / belt.part_contrast;
    out.edge_share = maskEdgeShare(belt);
    if (!roi.empty()) out.mask.setTo(0, roi == 0);
    return out;
}

double maskEdgeShare(const BeltModel& belt) {
    if (belt.empty_scene || !(belt.part_contrast > 0)) return 1;
    // Half a grey level at least: the robust sigma reads 0 on a belt so clean that most of its
    // pixels round to one grey level, and the rounding alone moves a pixel that far.
    const double half_grey = belt.background_level > 0 ? 0.5 / belt.background_level : 0;
    const double noise = std::max(belt.noise_sigma, half_grey);
    const double ours = (belt.threshold + 3 * noise) / belt.part_contrast;
    // The worse side's: a pixel called belt may hold that much of a part of either.
    const double theirs =
        belt.two_sided ? (belt.other_threshold + 3 * noise) / belt.other_contrast : 0;
    return std::min(1.0, std::max(ours, theirs));
}

cv::Mat Segmenter::maskInWindow(const cv::Mat& image, const BeltModel& belt, const cv::Rect& window,
                                cv::Mat* levels) const {
    const cv::Mat grey = toGrey8(image, "Segmenter::maskInWindow");
    if (grey.size() != belt.image_size)
        throw std::invalid_argument(
            "Segmenter::maskInWindow: image is " + std::to_string(grey.cols) + "x" +
            std::to_string(grey.rows) + " but the belt model was fitted on " +
            std::to_string(belt.image_size.width) + "x" + std::to_string(belt.image_size.height));
    if (window.empty() || (window & cv::Rect(0, 0, grey.cols, grey.rows)) != window)
        throw std::invalid_argument(
            "Segmenter::maskInWindow: window " + std::to_string(window.width) + "x" +
            std::to_string(window.height) + " at (" + std::to_string(window.x) + ", " +
            std::to_string(window.y) + ") is empty or not inside the image");
    cv::Mat mask(window.size(), CV_8U, cv::Scalar(0));
    if (belt.empty_scene && !levels) return mask;
    const RowFlattener flatten(belt);
    const float thr = static_cast<float>(belt.threshold);
    const float toLevel = toPartLevel(belt);
    if (levels) levels->create(window.size(), CV_32F);
    std::vector<float> N(static_cast<size_t>(window.width));
    for (int r = 0; r < window.height; ++r) {
        const int y = window.y + r;
        flatten(grey.ptr<uchar>(y), y, window.x, window.x + window.width, 1, N.data());
        uchar* m = mask.ptr<uchar>(r);
        if (belt.two_sided) {
            levelBothSides(belt, N.data(), m, window.width);
            if (levels) std::copy(N.begin(), N.end(), levels->ptr<float>(r));
            continue;
        }
        for (int x = 0; x < window.width; ++x)
            m[x] = !belt.empty_scene && N[static_cast<size_t>(x)] > thr ? 255 : 0;
        if (!levels) continue;
        float* L = levels->ptr<float>(r);
        for (int x = 0; x < window.width; ++x) L[x] = N[static_cast<size_t>(x)] * toLevel;
    }
    return mask;
}

}  // namespace visguide
