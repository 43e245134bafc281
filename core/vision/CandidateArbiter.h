#pragma once
// CandidateArbiter: decides which candidates are parts. verify() checks a candidate against the
// segmentation (the model's interior must not lie on belt, its holes must not be mostly filled:
// this rejects a plate of another size, a strip one hole shorter, a washer); suppress() keeps,
// among candidates of all classes claiming the same material, the best scoring one.
#include <vector>

#include <opencv2/core.hpp>

#include "vision/Candidate.h"

namespace visguide {

class CandidateArbiter {
public:
    // `mask_level1`: the foreground mask at half resolution (CV_8U, non-zero = part).
    CandidateArbiter(cv::Mat mask_level1, double max_belt_fraction, double max_filled_holes);

    bool verify(const Candidate& candidate) const;
    std::vector<Candidate> suppress(std::vector<Candidate> candidates) const;

private:
    cv::Mat mask_;
    double max_belt_fraction_, max_filled_holes_;
};

}  // namespace visguide
