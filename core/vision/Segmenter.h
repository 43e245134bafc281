#pragma once
// Segmenter: foreground (part) / background separation that survives workspace lighting.
//
// The belt's brightness is modelled as a smooth surface B(u, v) (a robust low-order polynomial
// fit to the background, or k * an empty-scene reference image). The image is flattened to
// N = pol * (I / B - 1), which is 0 on the belt and about +contrast on parts whatever the global
// gain or gradient; polarity `pol` (dark parts on a bright belt or the reverse) is chosen from the
// sign of the outliers. The threshold is Otsu's on N, capped at 30% of the part level (half-covered
// pixels sit at 50%, noise included) so that a pixel half covered by a part is always foreground:
// the clear-grip test reads this mask, and it must never see belt where there is part.
//
// The work splits in two: fitBelt fixes B, the polarity and the threshold from the whole frame
// (on the downsampled image and a 2x2 subsample of N: a few ms), maskInWindow thresholds any
// window of that frame with them. segment() is the two over the whole frame, so a window's mask
// is exactly the frame mask's pixels there.
//
// Doubt: the fit assumes belt covers most of its input. On an input that is mostly part the
// "belt" locks onto the parts and the mask comes out empty (or shows the belt): such a result is
// flagged (belt_doubtful), never returned as a plain empty mask, when the segmenter can tell --
// with an empty-scene reference (the fitted gain k then departs from 1 by about the part
// contrast) or with an expected polarity (the outliers then have the other sign). Without
// either, a wholly-part input is indistinguishable from an empty belt.
#include <opencv2/core.hpp>
#include <string>

#include "vision/BeltModel.h"

namespace visguide {

struct SegmenterSettings {
    int polynomial_order = 2;        // of the background surface (gradient + vignetting)
    int model_downsample = 8;        // the surface is fitted on an image this much smaller
    double max_edge_fraction = 0.3;  // threshold cap, as a fraction of the part level
    double noise_sigmas = 4.0;       // threshold floor, in robust noise sigmas
    // +1 / -1 when the parts are known to be brighter / darker than the belt: a frame whose
    // outliers have the other sign is flagged doubtful (the polarity is still the one found).
    // 0: either polarity, no such check.
    int expected_polarity = 0;
    // With a reference: a fitted gain k = B / reference outside [1 / this, this] is flagged
    // doubtful (the "belt" was not the belt; exposure drift between frames stays well inside).
    double max_reference_gain_change = 1.5;
    // Parts of both polarities (a black and a white part on a grey belt): when the pixels of the
    // sign opposite the polarity form a region of at least this many pixels (of the segmented
    // image) that is bordered mostly by belt -- a part lying on it, not a highlight or a print
    // inside a part, which the part borders -- both signs are foreground. The finder and the
    // clear-grip test set it to half their smallest class's area (ObjectFinder::
    // segmenterSettings); 0: one polarity only.
    double min_part_area_px = 0;
    // +1 / -1: the parts are the pixels brighter / darker than the belt, whatever most outliers
    // are (training on a part the operator pointed at, of the frame's other polarity); 0: the
    // sign most outliers share.
    int polarity = 0;
};

struct Segmentation {
    cv::Mat mask;        // CV_8U, 255 = foreground (part), 0 = background
    cv::Mat normalized;  // CV_32F, 0 = background, ~1 = part level (polarity corrected)
    cv::Mat background;  // CV_32F, the belt brightness model B in grey levels
    int polarity = 1;    // +1: parts brighter than the belt, -1: darker
    // Parts of both polarities were found (SegmenterSettings::min_part_area_px): the mask holds
    // both, and `normalized` is each side's |I / B - 1| over that side's part level (>= 0).
    bool two_sided = false;
    double threshold = 0;      // on `normalized`
    double part_contrast = 0;  // |I / B - 1| typical on parts (the part level)
    // The faintest part's |I / B - 1| (a part of another colour, on either side of the belt's
    // grey): part_contrast when every part stands out as the frame's do.
    double faintest_contrast = 0;
    double noise_sigma = 0;       // robust sigma of the flattened background
    double background_level = 0;  // mean of B, grey levels
    // The input was probably mostly part (see the header comment): do not take an empty mask,
    // or any mask, as evidence of free belt.
    bool belt_doubtful = false;
    std::string belt_doubt;  // why
    // Of the belt pixels (inside the region of interest), the share the camera clipped (grey 0
    // or >= kClippedGrey): there a part's highlight or shadow cannot be told from belt, so the
    // exposure should be changed when this is more than a few percent.
    double belt_clipped_fraction = 0;
    // maskEdgeShare of this frame's belt model: a pixel the mask calls belt holds less of a part.
    double edge_share = 1;
};
// Grey levels at or above this are taken as clipped by the camera.
constexpr int kClippedGrey = 250;

class Segmenter {
  public:
    explicit Segmenter(SegmenterSettings settings = {});

    // An empty-scene image of the belt; when set, B = k * reference with k fitted per image.
    void setReference(const cv::Mat& empty_scene);
    void clearReference();
    bool hasReference() const { return !reference_.empty(); }

    // Throws std::invalid_argument on an empty image or an unsupported type.
    Segmentation segment(const cv::Mat& image) const;
    // The same inside a region of interest `roi` (CV_8U of the image's size, non-zero inside;
    // empty = the whole image): the belt model, polarity and threshold come from the pixels
    // inside only, and the mask is 0 outside (ignored, not belt: a caller that needs evidence of
    // free space must treat the outside as unseen). Throws std::invalid_argument when the roi
    // has another size or type, or holds too few pixels to fit a belt.
    Segmentation segment(const cv::Mat& image, const cv::Mat& roi) const;

    // The per-frame half of segment(): belt model, polarity, threshold (same exceptions).
    BeltModel fitBelt(const cv::Mat& image) const;
    BeltModel fitBelt(const cv::Mat& image, const cv::Mat& roi) const;
    // The mask of `window` (CV_8U, window-sized), thresholded with `belt` fitted on this same
    // image: equal to segment(image).mask(window), pixel for pixel. Throws
    // std::invalid_argument when the image is not the size `belt` was fitted on or the window
    // is empty or not inside the image. With `levels` given, also the window of
    // segment(image).normalized, equal to it pixel for pixel (the clear-grip test reads each
    // blob's level from it).
    cv::Mat maskInWindow(const cv::Mat& image, const BeltModel& belt, const cv::Rect& window,
                         cv::Mat* levels = nullptr) const;

    const SegmenterSettings& settings() const { return settings_; }
    // This segmenter (reference included) taking `polarity` (SegmenterSettings::polarity).
    Segmenter withPolarity(int polarity) const;

  private:
    BeltModel fitBeltOnGrey(const cv::Mat& grey, const cv::Mat& roi) const;
    cv::Size modelSize(const cv::Size& image) const;  // of the image the surface is fitted on

    SegmenterSettings settings_;
    cv::Mat reference_;        // CV_32F grey
    cv::Mat reference_small_;  // the reference at modelSize, made once
    double reference_mean_ = 0;
};

// The share of a part's area a pixel may hold and still be called belt by a mask thresholded with
// `belt` (noise included, to 3 sigma): the threshold plus three noise sigmas (half a grey level
// at least), over the part level. The clear-grip test (grasp/ClearGripImage) takes how far a part
// may reach beyond the mask from it. At most a little over the 30% cap on a clean frame; more
// where the noise floor sets the threshold (a low-contrast, noisy frame). 1 (unknown, the worst)
// when no part stands out of the belt.
double maskEdgeShare(const BeltModel& belt);

// toGreyImage8 (vision/GreyImage.h, the one conversion rule) with `who` leading the message of
// the std::invalid_argument it throws.
cv::Mat toGrey8(const cv::Mat& image, const char* who);

}  // namespace visguide
