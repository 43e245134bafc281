#pragma once
// CoarseSearch: the exhaustive search of one model at its top pyramid level, over all
// rotations and a few scales, on SpreadResponse maps (see ObjectFinder.h, step 1).
//
// A template's score at a pixel is the sum over its features of the dense response of the
// feature's bin at pixel + offset, as a fraction of 4 x features; the search returns the local
// maxima (3x3, over the best template per pixel) above a threshold. It is computed in two
// passes that give exactly the dense result:
//  1. screen: every template summed on the stride-2 grid over the screen maps (contiguous row
//     segments, which the compiler vectorises), an upper bound of the dense sums at the grid
//     point's 2x2 pixels;
//  2. the dense sum, only at the pixels of grid points whose bound reaches the threshold, and
//     only for the templates that reach it there.
// A pixel whose best template scores >= threshold is found with the same score and template (the
// first of equal ones), and pixels below it cannot change a maximum above it, so the maxima are
// those of the dense search.
#include <vector>

#include <opencv2/core.hpp>

#include "vision/MatchPose.h"
#include "vision/ShapeModel.h"
#include "vision/SpreadResponse.h"

namespace visguide {

class CoarseSearch {
public:
    CoarseSearch() = default;
    // Templates of `model` at pyramid `level`: angles k * angle_step_rad for k < angle_count,
    // each at every scale in `scales`; features are <= 64 of the level's edge points, spread out.
    CoarseSearch(const ShapeModel& model, int level, double angle_step_rad, int angle_count,
                 const std::vector<double>& scales);

    // Local maxima of the best template score (fraction of its maximum) >= threshold, at pixels
    // where `roi` (CV_8U, the level's size) is non-zero; poses in level-0 pixels, score set, in
    // raster order. With max_count > 0, only the maxima down to a score that max_count of them
    // reach (at least all of the max_count best).
    std::vector<MatchPose> search(const SpreadResponse& response, const cv::Mat& roi,
                                  double threshold, int max_count = 0) const;

    int level() const { return level_; }
    size_t templateCount() const { return templates_.size(); }
    // How far (px at the level) a feature may lie from the model origin.
    int reach() const { return reach_; }

private:
    struct Feature {
        int dx, dy;
        int bin;
    };
    struct Template {
        double angle_rad = 0, scale = 1;
        std::vector<Feature> features;
    };
    int level_ = 0;
    int reach_ = 0;
    std::vector<Template> templates_;
};

}  // namespace visguide
