#pragma once
// ClearGripWindow: the clear-grip test (paper, section 5) of one located instance on the
// foreground mask of a window around it, rather than of the whole image: only the pixels a finger
// of one of its grips can reach are thresholded and prepared (ClearGripImage).
//
// The window's mask is thresholded with the belt model of the WHOLE frame (Segmenter::fitBelt),
// so it is exactly the whole frame's mask there. A window is never segmented on its own: the
// segmenter fits the belt level assuming belt covers most of its input, and a window cut by the
// image border around touching parts can be mostly part; its belt level then locks onto the
// parts, the mask comes out empty and every grip is called clear (`visguide run --parts 5000
// --seed 7 --touching 0.25`: one collision, part 4505, from such a mask). A belt model the
// segmenter doubts gives no clear grip at all.
#include <opencv2/core.hpp>

#include "calib/Calibration.h"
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
    // `reach_mm`, clipped by the image (a finger outside it is outside the image too).
    cv::Rect window(const Instance& inst, double reach_mm, const cv::Size& image_size) const;

    // The index of the first clear grip of `grips` for the instance, or -1 (none clear, a
    // doubtful belt model, or a window outside the image). `belt` must be fitted on `image`.
    int firstClear(const cv::Mat& image, const BeltModel& belt,
                   const MultipleFingerprintModel& grips, double reach_mm,
                   const Instance& inst) const;

private:
    const Segmenter& segmenter_;
    const Calibration& calib_;
};

}  // namespace visguide
