#include "picking/ClearGripWindow.h"

#include <algorithm>
#include <cmath>

namespace visguide {

double ClearGripWindow::reachMm(const MultipleFingerprintModel& grips) {
    double r = 0;
    for (const Grip& g : grips)
        for (const FingerShape& f : g.fingers)
            r = std::max(r, std::hypot(g.gs.x_off, g.gs.y_off) +
                                std::hypot(g.opening_mm / 2 + f.width_mm, f.height_mm / 2) +
                                g.safety_margin_mm + 5);
    return r;
}

ClearGripWindow::ClearGripWindow(const Segmenter& segmenter, const Calibration& calib)
    : segmenter_(segmenter), calib_(calib) {}

cv::Rect ClearGripWindow::window(const Instance& inst, double reach_mm,
                                 const cv::Size& image_size) const {
    // A grip's offset from C scales with the instance; its fingers do not, so scaling all of
    // the reach is a little more than needed.
    const double half_px = reach_mm * std::max(1.0, inst.scale) / calib_.mmPerPixel() + 4;
    const cv::Rect want(static_cast<int>(std::floor(inst.u - half_px)),
                        static_cast<int>(std::floor(inst.v - half_px)),
                        static_cast<int>(std::ceil(2 * half_px)) + 1,
                        static_cast<int>(std::ceil(2 * half_px)) + 1);
    return want & cv::Rect(0, 0, image_size.width, image_size.height);
}

std::optional<ClearGripImage> ClearGripWindow::prepare(const cv::Mat& image, const BeltModel& belt,
                                                       double reach_mm,
                                                       const Instance& inst) const {
    const cv::Rect roi = window(inst, reach_mm, image.size());
    if (roi.empty()) return std::nullopt;
    cv::Mat levels;
    const cv::Mat mask = segmenter_.maskInWindow(image, belt, roi, &levels);
    return ClearGripImage::ofWindow(mask, roi.tl(), calib_.mmPerPixel(), maskEdgeShare(belt),
                                    levels);
}

std::optional<ClearGripImage> ClearGripWindow::cut(const Segmentation& frame, const cv::Mat& roi,
                                                   double reach_mm, const Instance& inst,
                                                   ClearGripTolerance tolerance) const {
    const cv::Rect win = window(inst, reach_mm, frame.mask.size());
    if (win.empty()) return std::nullopt;
    return ClearGripImage::ofWindow(
        frame.mask(win).clone(), win.tl(), calib_.mmPerPixel(), frame.edge_share,
        frame.normalized.empty() ? cv::Mat() : frame.normalized(win).clone(), tolerance,
        roi.empty() ? cv::Mat() : roi(win).clone());
}

}  // namespace visguide
