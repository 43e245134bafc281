#pragma once
// PoseRefiner: the full-resolution stage of ObjectFinder. Least squares (Gauss-Newton with Tukey
// weights) of (u, v, angle, scale) and an outline offset, fitting each model edge point to the
// image edge found along its normal by EdgeExtractor::searchAlong (the same estimator the model was
// trained with, so its bias cancels; where the image saturates, searchAlong places the edge at the
// mid level the model's surface contrast predicts instead, see ShapeModel::brightOverDark).
#include <opencv2/core.hpp>

#include "vision/MatchPose.h"
#include "vision/ShapeModel.h"

namespace visguide {

struct RefineSettings {
    double scale_min = 0.92, scale_max = 1.08;  // the fitted scale is kept within +-0.02 of these
    float min_slope = 2;                        // grey levels / px for an image edge to count
    float sign = 1;                             // model polarity times image polarity
    // The whole outline may sit this far (px) outside or inside where the model puts it: a
    // brighter backlight or a longer exposure makes a dark part look thinner, a bright part
    // fatter (blooming, the sensor's response), by up to a pixel or two over a table. A similarity
    // cannot absorb that on an elongated part (its scale moves the ends, not the sides), so the
    // edges along the sides fell beyond the 1 px of the score. Nuisance only: the pose reported
    // is the similarity's. Not fitted on a round part, where it is a change of scale. 0: off.
    double max_outline_offset_px = 1.5;
    // The outline may also be stretched in the image by up to this (E = [[a, b], [b, -a]] about
    // the model origin, |a|, |b| <= max_stretch): perspective makes a part look longer one way
    // than the other, which no similarity absorbs. Nuisance only, as the offset. 0: off.
    double max_stretch = 0;
    // How far (px) along its normal an edge point looks for the image edge at the first
    // iteration; the range then shrinks to 1.5 px. Wider reaches the ends of a long part that a
    // tracked similarity leaves several pixels off (perspective), at the risk of a neighbour's.
    double initial_range_px = 3;
};

struct RefineResult {
    MatchPose pose;                // score = matched_fraction
    double outline_offset_px = 0;  // fitted, along the edge normals (from dark to bright)
    double matched_fraction = 0;   // model points with an image edge within 1 px, of all points
    double coverage = 0;           // model points inside the image, of all points
};

class PoseRefiner {
  public:
    static RefineResult refine(const cv::Mat& grey8, const ShapeModel& model,
                               const MatchPose& start, const RefineSettings& settings);
};

}  // namespace visguide
