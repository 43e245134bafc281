#pragma once
// ClearGripImage: one image's background mask prepared once for the clear-grip tests of all
// its instances and grips (paper, section 5), so that each finger costs a scan of its window's
// rows and of its outline, not a pass over the image.
//
// Prepared per image:
//   - per-row prefix sums of the foreground and of the "solid" foreground (foreground pixels
//     that have a foreground 8-neighbour), so a window row counts in O(1);
//   - the Euclidean distance transform from every pixel to the nearest solid foreground pixel
//     (for the clearance of a free finger) and, inside the solid foreground, to the nearest other
//     pixel (for the penetration depth of a finger over a part).
// Noise tolerance: an isolated foreground pixel (no foreground among its 8 neighbours) is image
// noise, never a part: any real part, however thin or far in the window's corner, is a
// connected blob of at least 2 pixels and so solid. A finger may cover at most
// `max_noise_pixels` isolated pixels and no solid one. Noise pixels are also ignored by the
// clearance, so a speck beside a finger does not eat the safety margin.
#include <opencv2/core.hpp>
#include <vector>

#include "grasp/FingerClearance.h"
#include "grasp/FingerQuad.h"

namespace visguide {

struct ClearGripTolerance {
    int max_noise_pixels = 2;  // isolated foreground pixels a finger may cover and stay clear
};

class ClearGripImage {
  public:
    // mask: CV_8U, one channel, nonzero (255) = foreground part, 0 = background, as vision
    // segments it, thresholded at 30% of the part level (the segmenter's cap, noise aside).
    // mm_per_px: the calibration's scale (Calibration::mmPerPixel()). Throws
    // std::invalid_argument naming what is wrong with either.
    ClearGripImage(const cv::Mat& mask, double mm_per_px, ClearGripTolerance tolerance = {});
    // The same for a mask whose belt pixels may hold up to `edge_share` of the area of a part at
    // the frame's part level (vision's maskEdgeShare of the frame, in (0, 1]), inside a region of
    // interest: `roi` CV_8U of the mask's size, non-zero inside (empty = the whole image).
    // Outside it nothing is seen: a finger window reaching outside is not visible (as one cut by
    // the image border: the grip's viewing rule decides) and only its pixels inside are counted.
    // As beyond the image border, a part outside is not seen.
    // `levels`: the frame's normalised image (Segmentation::normalized: 0 = belt, 1 = the frame's
    // part level), CV_32F of the mask's size, or empty when every part is at the frame's level.
    // A part dimmer than that level (another colour) has a larger share of its edge pixels called
    // belt (the share grows as the level falls), so its blobs reach further beyond the mask: each
    // blob's share is edge_share over its own level (the median of its interior), at most 1.
    ClearGripImage(const cv::Mat& mask, const cv::Mat& roi, double mm_per_px, double edge_share,
                   const cv::Mat& levels = cv::Mat(), ClearGripTolerance tolerance = {});
    // The mask of a window of the image whose top-left pixel is `origin` in the image: finger
    // windows are still given in the image's pixels. Outside the window nothing is seen (as
    // beyond the image border), so the window must hold every finger position tested.
    // `window_levels`: the normalised image over the same window, or empty (as above).
    // `window_roi`: the region of interest over the same window, or empty for all of it.
    static ClearGripImage ofWindow(const cv::Mat& window_mask, cv::Point origin, double mm_per_px,
                                   double edge_share, const cv::Mat& window_levels = cv::Mat(),
                                   ClearGripTolerance tolerance = {},
                                   const cv::Mat& window_roi = cv::Mat());

    int width() const { return width_; }  // of the mask (the window's, for a window)
    int height() const { return height_; }
    cv::Point origin() const { return origin_; }  // the mask's top-left pixel in the image
    double mmPerPixel() const { return mm_per_px_; }
    const ClearGripTolerance& tolerance() const { return tolerance_; }

    // Counts, visibility and clearance of one finger window. `clear` is left false: the
    // decision needs the grip's safety margin and viewing rule (clearGripTest).
    FingerClearance measureFinger(const FingerQuad& quad) const;

  private:
    int countRow(const std::vector<int>& prefix, int v, int u0, int u1) const {
        const int* row = prefix.data() + static_cast<std::size_t>(v) * (width_ + 1);
        return row[u1 + 1] - row[u0];
    }
    void prepareDimBlobs(const cv::Mat& levels, double edge_share);
    double nearestOnOutline(const cv::Mat& field, const FingerQuad& quad, bool visible, int row_lo,
                            int row_hi) const;

    int width_ = 0, height_ = 0;
    cv::Point origin_{0, 0};
    double mm_per_px_ = 0;
    ClearGripTolerance tolerance_;
    double part_reach_px_ = 0;  // beyond a solid pixel's centre, from the mask's edge share
    // Blobs dimmer than the frame's part level reach further: up to dim_extra_reach_px_ beyond
    // part_reach_px_, measured on their own distance field (empty when there is no such blob).
    cv::Mat dist_to_dim_solid_;  // CV_32F, px
    double dim_extra_reach_px_ = 0;
    cv::Mat solid_;               // CV_8U, 1 at solid foreground pixels
    std::vector<int> fg_prefix_;  // per row: (width + 1) running counts
    std::vector<int> solid_prefix_;
    std::vector<int> outside_prefix_;  // per row, pixels outside the region of interest
    bool has_roi_ = false;
    cv::Mat dist_to_solid_;   // CV_32F, px
    cv::Mat depth_in_solid_;  // CV_32F, px, > 0 only at solid pixels
    bool any_solid_ = false;
};

}  // namespace visguide
