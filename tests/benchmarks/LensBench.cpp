// LensBench: undistorting a 1280x1024 frame with the lens's remap tables made once
// (LensUndistorter) against cv::undistort, which makes them again for every frame: the median
// CPU time on one thread of each, in the same process (target: a few ms per frame). Then the
// same lens with rectification onto the table plane (CalibratedImages, one remap) against
// undistorting and then warping the plane in two steps.
#include <Eigen/Core>
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "calib/CalibratedImages.h"
#include "camera/CameraModel.h"
#include "camera/LensUndistorter.h"

using namespace visguide;

namespace {
template <class F>
double medianCpuMs(F f, int runs = 31) {
    std::vector<double> ms;
    for (int i = 0; i < runs; ++i) {
        const std::clock_t c0 = std::clock();
        f();
        ms.push_back(1000.0 * double(std::clock() - c0) / CLOCKS_PER_SEC);
    }
    std::nth_element(ms.begin(), ms.begin() + runs / 2, ms.end());
    return ms[static_cast<size_t>(runs / 2)];
}
}  // namespace

int main() {
    cv::setNumThreads(1);
    LensModel lens;  // the opencv-doc series' lens, scaled to 1280x1024
    lens.camera_matrix = cv::Matx33d(1066, 0, 685, 0, 1137, 499, 0, 0, 1);
    lens.distortion = {-0.2838, 0.0517, 0.0011, -0.0001, 0.1059};
    lens.image_width = 1280;
    lens.image_height = 1024;
    cv::Mat frame(1024, 1280, CV_8UC1);
    cv::randu(frame, 0, 255);
    const LensUndistorter undistorter(lens);
    cv::Mat out;
    const double tables = medianCpuMs([&] { out = undistorter.apply(frame); });
    const double baseline = medianCpuMs(
        [&] { cv::undistort(frame, out, cv::Mat(lens.camera_matrix), lens.distortion); });
    std::printf(
        "undistort 1280x1024, median CPU on one thread: LensUndistorter %.2f ms, "
        "cv::undistort (tables per frame) %.2f ms\n",
        tables, baseline);

    // A camera 600 mm up turned 15 degrees, its plane map as the calibration (with the lens).
    CameraModel cam = CameraModel::downLooking(450, 0, 0, 600, 0.25);
    cam.X_base_cam = cam.X_base_cam * Location::rx(15);
    Calibration calib;
    calib.model = CalibrationModel::Homography;
    calib.H_base_px = cam.planeToImage(0).inverse();
    calib.H_base_px /= calib.H_base_px(2, 2);
    calib.image_width = 1280;
    calib.image_height = 1024;
    calib.lens = lens;
    calib.rectify = true;
    const CalibratedImages images(calib);
    const double one_remap = medianCpuMs([&] { out = images(frame); });
    const RectifiedView view = rectifiedView(calib);
    cv::Mat H;
    cv::eigen2cv(view.H_view_px, H);
    const cv::Size view_size(view.calibration.image_width, view.calibration.image_height);
    const double two_steps = medianCpuMs([&] {
        cv::warpPerspective(undistorter.apply(frame), out, H, view_size, cv::INTER_LINEAR,
                            cv::BORDER_REPLICATE);
    });
    std::printf(
        "undistort and rectify 1280x1024 -> %dx%d, median CPU on one thread: CalibratedImages "
        "(one remap) %.2f ms, LensUndistorter then cv::warpPerspective %.2f ms\n",
        view_size.width, view_size.height, one_remap, two_steps);
    return 0;
}
