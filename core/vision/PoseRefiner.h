#pragma once
// PoseRefiner: the full-resolution stage of ObjectFinder. Least squares (Gauss-Newton with Tukey
// weights) of (u, v, angle, scale), fitting each model edge point to the image edge found along
// its normal by EdgeExtractor::searchAlong (the same estimator the model was trained with, so its
// bias cancels; where the image saturates, searchAlong places the edge at the mid level the
// model's surface contrast predicts instead, see ShapeModel::brightOverDark).
#include <opencv2/core.hpp>

#include "vision/MatchPose.h"
#include "vision/ShapeModel.h"

namespace visguide {

struct RefineSettings {
    double scale_min = 0.92, scale_max = 1.08;  // the fitted scale is kept within +-0.02 of these
    float min_slope = 2;                        // grey levels / px for an image edge to count
    float sign = 1;                             // model polarity times image polarity
};

struct RefineResult {
    MatchPose pose;          // score = matched_fraction
    double matched_fraction = 0;  // model points with an image edge within 1 px, of all points
    double coverage = 0;          // model points inside the image, of all points
};

class PoseRefiner {
public:
    static RefineResult refine(const cv::Mat& grey8, const ShapeModel& model, const MatchPose& start,
                               const RefineSettings& settings);
};

}  // namespace visguide
