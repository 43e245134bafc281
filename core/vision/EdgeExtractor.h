#pragma once
// EdgeExtractor: sub-pixel edge points (position and gradient direction), and the 1-D edge
// search along a normal that both training and run-time refinement use, so that whatever bias
// the edge estimator has is the same on the model and on the image and cancels in the pose.
#include <vector>

#include <opencv2/core.hpp>

namespace visguide {

struct EdgePoint {
    cv::Point2f p;       // sub-pixel position, pixels of the image it came from
    cv::Point2f n;       // unit gradient direction (dark -> bright)
    float magnitude = 0;
};

class EdgeExtractor {
public:
    // Sobel gradient, non-maximum suppression along the gradient, parabolic sub-pixel peak.
    // Only pixels where `roi` (CV_8U, optional) is non-zero are considered.
    static std::vector<EdgePoint> extract(const cv::Mat& grey8, double min_magnitude,
                                          const cv::Mat& roi = cv::Mat());

    // Bilinear sample of a CV_8U image; pixels outside read as the nearest border pixel.
    static float sample(const cv::Mat& grey8, float x, float y);

    // Looks for the strongest edge along the line p + t * n, |t| <= range, whose grey level rises
    // along `n` (times `sign`). Returns false when none exceeds `min_slope` (grey levels / px).
    // On success `t` is the sub-pixel offset and `slope` the directional derivative there.
    //
    // `bright_over_dark` (> 0 when known: the surfaces' grey ratio across the edge, which light
    // gain and gradient do not change) handles a saturated bright side. Where the sensor clips
    // within the transition, the derivative peak loses its bright half and its centroid moves
    // towards the dark side (by up to half the transition: 1.5 px under a 3 px motion blur). The
    // edge is then placed where the profile crosses the level halfway between the dark side's
    // grey (measured beyond the transition) and the bright side's as that ratio predicts it:
    // the 50 % point of a symmetric blur, which is also where the centroid finds an unclipped
    // edge.
    static bool searchAlong(const cv::Mat& grey8, cv::Point2f p, cv::Point2f n, float range,
                            float sign, float min_slope, float& t, float& slope,
                            float bright_over_dark = 0);
};

}  // namespace visguide
