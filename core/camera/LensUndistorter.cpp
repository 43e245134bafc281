#include "camera/LensUndistorter.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace visguide {

LensUndistorter::LensUndistorter(LensModel lens) : lens_(std::move(lens)) {
    lens_.validate();
    const cv::Mat K(lens_.camera_matrix);
    const cv::Mat D(lens_.distortion, true);
    cv::Mat map_x, map_y;
    cv::initUndistortRectifyMap(K, D, cv::noArray(), K, lens_.imageSize(), CV_32FC1, map_x, map_y);
    // Seen where the source position lies on the sensor, within the outer pixel centres.
    const float w = static_cast<float>(lens_.image_width - 1);
    const float h = static_cast<float>(lens_.image_height - 1);
    valid_ = (map_x >= 0.0f) & (map_x <= w) & (map_y >= 0.0f) & (map_y <= h);
    cv::convertMaps(map_x, map_y, map1_, map2_, CV_16SC2);
}

cv::Mat LensUndistorter::apply(const cv::Mat& image) const {
    if (image.cols != lens_.image_width || image.rows != lens_.image_height)
        throw std::invalid_argument(
            "the image is " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
            " but the lens was calibrated at " + std::to_string(lens_.image_width) + "x" +
            std::to_string(lens_.image_height));
    cv::Mat out;
    cv::remap(image, out, map1_, map2_, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    return out;
}

}  // namespace visguide
