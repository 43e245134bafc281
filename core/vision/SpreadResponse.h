#pragma once
// SpreadResponse: LINE-MOD-style response maps of one pyramid level, for the coarse search.
// Gradient orientations are quantised into 8 bins over 180 degrees (polarity-invariant); each
// pixel holds the OR of the orientations found around it (the "spread"); a response map per bin
// gives, for a template feature of that bin, the best similarity 0..4 (4 = same bin, 3 = next
// bin, 1 = two bins off) found in the spread neighbourhood.
//
// Two sets of maps:
//  - dense: 3x3 spread, at every pixel, padded by `pad` zero pixels on each side;
//  - screen: spread over [-1, +2] in x and y, sampled on the stride-2 grid and stored per phase
//    (the parity of the sample's x and y), so that a template's sum at all grid points is a sum
//    of contiguous row segments (LINE-MOD's linearised memories). A grid point g's sum is an
//    upper bound of the dense sum at g, g+(1,0), g+(0,1) and g+(1,1): the 4x4 neighbourhood of
//    g + feature contains each of their 3x3 neighbourhoods, and a response only grows with the
//    set of orientations it looks at.
#include <vector>

#include <opencv2/core.hpp>

namespace visguide {

class SpreadResponse {
public:
    static constexpr int kBins = 8;
    static constexpr int kMaxSimilarity = 4;

    // Orientation bin of a gradient direction (sign ignored).
    static int binOf(double nx, double ny);

    SpreadResponse() = default;
    // gradient: unit gradient (CV_32FC2: nx, ny), zero where too weak to have an orientation.
    // pad: how far (px) template features may reach beyond the image.
    SpreadResponse(const cv::Mat& gradient, int pad) { compute(gradient, pad); }
    // The same, in place (reusing the maps' buffers when the size is the same).
    void compute(const cv::Mat& gradient, int pad);

    bool empty() const { return dense_.empty(); }
    int pad() const { return pad_; }
    int width() const { return width_; }
    int height() const { return height_; }

    // Dense response of `bin` on image row y (may lie in the padding), indexed by image x.
    const uchar* denseRow(int bin, int y) const
    {
        return dense_[static_cast<size_t>(bin)].ptr<uchar>(y + pad_) + pad_;
    }
    // Screen response of `bin` at image pixel (2 i + phase_x, 2 j + phase_y): row j of the
    // phase map, indexed by i (j and i may lie in the padding of screenPad() grid steps; the
    // rows run on for 16 more zero bytes past the padding on the right).
    const uchar* screenRow(int bin, int phase_x, int phase_y, int j) const
    {
        return screen_[static_cast<size_t>((bin * 2 + phase_y) * 2 + phase_x)]
                   .ptr<uchar>(j + screen_pad_) + screen_pad_;
    }
    // Row step of the dense maps (all the same size).
    size_t denseStep() const { return dense_.front().step; }
    // Row step of the screen maps (all the same size).
    size_t screenStep() const { return screen_.front().step; }
    int screenPad() const { return screen_pad_; }
    // The stride-2 grid's size: grid point (i, j) is image pixel (2 i, 2 j).
    int gridWidth() const { return (width_ + 1) / 2; }
    int gridHeight() const { return (height_ + 1) / 2; }

private:
    int pad_ = 0, screen_pad_ = 0, width_ = 0, height_ = 0;
    std::vector<cv::Mat> dense_;   // kBins maps, CV_8U
    std::vector<cv::Mat> screen_;  // kBins x 2 phase rows x 2 phase columns, CV_8U
};

}  // namespace visguide
