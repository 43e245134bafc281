#pragma once
// BeltModel: the per-frame half of a segmentation (Segmenter::fitBelt) -- the belt brightness
// model B, the polarity and the threshold, fixed once from the whole frame -- without any
// full-resolution image. Segmenter::maskInWindow thresholds any window of the same frame with
// it, and gets exactly the pixels Segmenter::segment(frame).mask holds there: the clear-grip
// test needs the mask only around the instances it tests, but the belt level must come from the
// whole frame (a window cut by the image border around touching parts can be mostly part).
#include <opencv2/core.hpp>
#include <string>

namespace visguide {

struct BeltModel {
    cv::Size image_size;
    // B = reference_gain * reference when the segmenter has an empty-scene reference (shared,
    // read only), else `background` (full size).
    cv::Mat reference;          // CV_32F grey
    double reference_gain = 1;  // k
    cv::Mat background;         // CV_32F, only without a reference
    int polarity = 1;           // +1: parts brighter than the belt, -1: darker
    double threshold = 0;       // on N = pol * (I / B - 1), in N's own units (not normalised)
    double part_contrast = 0;   // the part level on N (0 for an empty scene)
    // The faintest part's level on |N| (a part of another colour, either side), part_contrast
    // when all stand out as the frame's do.
    double faintest_contrast = 0;
    double noise_sigma = 0;       // robust sigma of N on the belt
    double background_level = 0;  // mean of B, grey levels
    bool empty_scene = false;     // nothing stands out of the belt: every window's mask is empty
    // Parts on both sides of the belt's grey (Segmenter, SegmenterSettings::min_part_area_px):
    // then pixels with -N above other_threshold are foreground too, and their level is -N over
    // other_contrast.
    bool two_sided = false;
    double other_threshold = 0;  // on -N
    double other_contrast = 0;   // the other side's part level on -N
    // The belt model is not to be trusted: the input is probably mostly part, so "belt" may be
    // part and an empty mask no evidence of free space (see Segmentation::belt_doubtful).
    bool belt_doubtful = false;
    std::string belt_doubt;  // why, for a message
};

}  // namespace visguide
