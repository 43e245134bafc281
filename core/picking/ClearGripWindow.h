#pragma once
// ClearGripWindow: the clear-grip test's image (paper, section 5) of one located instance as
// the foreground mask of a window around it, rather than of the whole image: only the pixels a
// finger of one of its grips can reach are thresholded and prepared (ClearGripImage). The grip
// decision on it is grasp/GripChoice's, the same as for a whole image.
//
// The window's mask is thresholded with the belt model of the WHOLE frame (Segmenter::fitBelt),
// so it is exactly the whole frame's mask there. A window is never segmented on its own: the
// segmenter fits the belt level assuming belt covers most of its input, and a window cut by the
// image border around touching parts can be mostly part; its belt level then locks onto the
// parts, the mask comes out empty and every grip is called clear (`visguide run --parts 5000
// --seed 7 --touching 0.25`: one collision, part 4505, from such a mask). A belt model the
// segmenter doubts gives no clear grip at all (GripChoice).
#include <opencv2/core.hpp>
#include <optional>

#include "calib/Calibration.h"
#include "grasp/ClearGripImage.h"
#include "grasp/Grip.h"
#include "vision/BeltModel.h"
#include "vision/Instance.h"
#include "vision/Segmenter.h"

namespace visguide {

class ClearGripWindow {
  public:
    // How far from C (mm) a finger of any of `grips` can reach, safety margins included, plus
    // 5 mm: the window's half size.
    static double reachMm(const MultipleFingerprintModel& grips);

    // `segmenter` and `calib` are kept by reference.
    ClearGripWindow(const Segmenter& segmenter, const Calibration& calib);

    // The square window around the instance that holds every finger position within
    // `reach_mm` of its grips' offsets scaled with the instance (grasp/GraspFrames), at any
    // turn, clipped by the image (a finger outside it is outside the image too).
    cv::Rect window(const Instance& inst, double reach_mm, const cv::Size& image_size) const;

    // The window's mask, thresholded with `belt` (fitted on the whole of `image`), prepared for
    // the clear-grip test in the image's pixels; nothing when the window lies outside the image.
    std::optional<ClearGripImage> prepare(const cv::Mat& image, const BeltModel& belt,
                                          double reach_mm, const Instance& inst) const;
    // The same window cut from a segmentation of the whole frame (its mask and levels) and the
    // frame's region of interest (`roi`, empty for all of it), for a caller that segmented the
    // frame anyway (PickPlanner): only the window's pixels are prepared.
    std::optional<ClearGripImage> cut(const Segmentation& frame, const cv::Mat& roi,
                                      double reach_mm, const Instance& inst,
                                      ClearGripTolerance tolerance = {}) const;

  private:
    const Segmenter& segmenter_;
    const Calibration& calib_;
};

}  // namespace visguide
