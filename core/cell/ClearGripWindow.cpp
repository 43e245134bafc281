#include "cell/ClearGripWindow.h"

#include <algorithm>
#include <cmath>

#include "grasp/ClearGripImage.h"
#include "grasp/ClearGripTest.h"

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
    const double half_px = reach_mm / calib_.mmPerPixel() + 4;
    const cv::Rect want(static_cast<int>(std::floor(inst.u - half_px)),
                        static_cast<int>(std::floor(inst.v - half_px)),
                        static_cast<int>(std::ceil(2 * half_px)) + 1,
                        static_cast<int>(std::ceil(2 * half_px)) + 1);
    return want & cv::Rect(0, 0, image_size.width, image_size.height);
}

int ClearGripWindow::firstClear(const cv::Mat& image, const BeltModel& belt,
                                const MultipleFingerprintModel& grips, double reach_mm,
                                const Instance& inst) const {
    if (belt.belt_doubtful) return -1;  // no trustworthy mask: no grip is clear
    const cv::Rect roi = window(inst, reach_mm, image.size());
    if (roi.empty()) return -1;
    const ClearGripImage cgi(segmenter_.maskInWindow(image, belt, roi), calib_.mmPerPixel());
    // The same calibration seen from the window's pixel origin.
    Calibration calib_roi = calib_;
    Eigen::Matrix3d T = Eigen::Matrix3d::Identity();
    T(0, 2) = roi.x;
    T(1, 2) = roi.y;
    calib_roi.H_base_px = calib_.H_base_px * T;
    calib_roi.image_width = roi.width;
    calib_roi.image_height = roi.height;
    const Eigen::Vector2d uv(inst.u - roi.x, inst.v - roi.y);
    const auto results =
        clearGripTests(cgi, calib_roi, grips, calib_roi.pixelToVis(uv),
                       calib_roi.pixelAngleToVisDeg(uv, inst.angle_deg), inst.scale);
    return firstClearGrip(results);
}

}  // namespace visguide
