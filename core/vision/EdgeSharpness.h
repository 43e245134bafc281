#pragma once
// How steep the parts' outlines are in this image, measured where the segmentation mask changes.
// A defocused or motion-blurred image spreads a part's edge over many pixels, so its slope falls
// in proportion; the edge thresholds of ObjectFinder follow it down from their usual share of the
// part contrast instead of erasing the blurred edges.
#include <opencv2/core.hpp>

namespace visguide {

// The 25th percentile, over the mask's boundary crossings along every second row, and along
// every second column, of the steepest gradient magnitude (grey levels per pixel of `grey`, whose
// 3x3 Sobel in CV_16S `gx`, `gy` are) within 2 px of the crossing (none where `grey` is clipped
// on both sides): the slope of the weaker quarter of the parts' edges, in the weaker of the two
// directions (with at least half of kMinEdgeCrossings crossings). 0 when the mask has fewer than
// kMinEdgeCrossings such crossings in all.
double weakEdgeSlope(const cv::Mat& grey, const cv::Mat& gx, const cv::Mat& gy,
                     const cv::Mat& mask);

constexpr int kMinEdgeCrossings = 40;

// The slope (grey levels per pixel) an image edge needs to count: in the gradient directions of
// a pyramid level, and in the full-resolution fit (PoseRefiner). A share of the part contrast
// keeps the belt's texture and noise out; where the parts' edges are blurred (defocus, motion),
// the shares would erase them, and the thresholds follow the weaker edges down instead.
struct EdgeThresholds {
    float level1 = 0;        // tracking, and the verification's level
    float other_levels = 0;  // the coarse search's top levels, and level 0 for small parts
    float refine = 0;        // level 0, PoseRefiner
};

// `contrast`: the parts' contrast against the belt (grey levels); `weak_level1_slope`: what
// weakEdgeSlope measured at level 1 (half resolution), 0 if nothing.
// `faintest`: the faintest part's contrast (Segmentation::faintest_contrast in grey levels), which
// the coarse search's levels must see; 0: `contrast`.
EdgeThresholds edgeThresholds(double contrast, double weak_level1_slope, double faintest = 0);

}  // namespace visguide
