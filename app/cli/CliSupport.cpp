#include "cli/CliSupport.h"

#include <sys/stat.h>

#include <cmath>
#include <filesystem>

#include "camera/ImageFile.h"
#include "cellfile/SampleCellDescription.h"
#include "cli/CommandLine.h"

namespace visguide::cli {

cv::Mat readGreyImage(const std::string& path) {
    try {
        return readGreyImageFile(path);
    } catch (const ImageReadError& e) {
        throw UsageError(e.what());
    }
}

Calibration readCalibration(const std::string& path) {
    try {
        return Calibration::load(path);
    } catch (const std::exception& e) {
        throw UsageError(e.what());
    }
}

CalibratedImages::CalibratedImages(Calibration calib) {
    try {
        images_.emplace(std::move(calib));
    } catch (const CalibratedImageError& e) {
        throw UsageError(e.what());
    }
}

cv::Mat CalibratedImages::operator()(const cv::Mat& image) const {
    try {
        return (*images_)(image);
    } catch (const CalibratedImageError& e) {
        throw UsageError(e.what());
    }
}

Eigen::Vector2d CalibratedImages::toView(const Eigen::Vector2d& source_px) const {
    return images_->toView(source_px);
}

Eigen::Vector2d CalibratedImages::toSource(const Eigen::Vector2d& view_px) const {
    return images_->toSource(view_px);
}

double CalibratedImages::angleToSourceDeg(const Eigen::Vector2d& view_px, double angle_deg) const {
    return images_->angleToSourceDeg(view_px, angle_deg);
}

RegionOfInterest CalibratedImages::toView(const RegionOfInterest& source_roi,
                                          const std::string& what) const {
    if (!images_->rectifies()) return source_roi;  // checked against each image as it comes
    // Its vertices are the camera image's, and the view holds nothing beyond that image.
    const Calibration& source = images_->sourceCalibration();
    try {
        source_roi.requireInside(source.image_width, source.image_height);
    } catch (const std::invalid_argument& e) {
        throw UsageError(what + ": " + e.what());
    }
    try {
        return images_->toView(source_roi);
    } catch (const std::invalid_argument& e) {
        throw UsageError(what + " in the rectified view: " + e.what());
    }
}

LensModel readLens(const std::string& path) {
    try {
        return LensModel::load(path);
    } catch (const std::exception& e) {
        throw UsageError(e.what());
    }
}

RegionOfInterest regionOfInterestOption(const CommandLine& args, const Calibration& calib) {
    if (args.has("--roi") && args.has("--roi-polygon"))
        throw UsageError(
            "options --roi and --roi-polygon both give the region of interest: give one");
    try {
        if (args.has("--roi")) return RegionOfInterest::parseRectangle(args.value("--roi"));
        if (args.has("--roi-polygon"))
            return RegionOfInterest::parsePolygon(args.value("--roi-polygon"));
    } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("option ") + (args.has("--roi") ? "--roi" : "--roi-polygon") +
                         ": " + e.what());
    }
    return calib.roi;
}

cv::Mat regionOfInterestMask(const RegionOfInterest& roi, const cv::Mat& image) {
    if (roi.isWholeImage()) return {};
    try {
        roi.requireInside(image.cols, image.rows);
    } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("the region of interest: ") + e.what());
    }
    return roi.mask(image.cols, image.rows);
}

ModelDatabase openDatabase(const std::string& path, OpenMode mode) {
    try {
        return ModelDatabase::open(path, mode);
    } catch (const StoreError& e) {
        throw UsageError(e.what());
    }
}

void requireDistinctFiles(const std::string& output, const std::string& output_flag,
                          const std::string& input, const std::string& input_flag) {
    namespace fs = std::filesystem;
    std::error_code ec;
    bool same = false;
    struct stat a {
    }, b{};
    if (::stat(output.c_str(), &a) == 0 && ::stat(input.c_str(), &b) == 0) {
        same = a.st_dev == b.st_dev && a.st_ino == b.st_ino;
    } else {
        const fs::path po = fs::weakly_canonical(output, ec);
        const fs::path pi = ec ? fs::path() : fs::weakly_canonical(input, ec);
        same = !ec && po == pi;
    }
    if (same)
        throw UsageError(output_flag + " " + output + " is the same file as " + input_flag + " " +
                         input + ": refusing to overwrite an input");
}

void requireNotDirectory(const std::string& output, const std::string& output_flag) {
    std::error_code ec;
    if (std::filesystem::is_directory(output, ec))
        throw UsageError(output_flag + " " + output + " is a directory, not a file to write");
}

std::string className(const std::string& name) {
    if (name.empty() || name.size() > 64) throw UsageError("--name must be 1 to 64 characters");
    for (unsigned char c : name)
        if (c < 0x20 || c == 0x7f) throw UsageError("--name holds a control character");
    return name;
}

double rounded(double value, int decimals) {
    const double f = std::pow(10.0, decimals);
    const double r = std::round(value * f) / f;
    return r == 0.0 ? 0.0 : r;
}

nlohmann::json locationJson(const Location& X) {
    const LocationTuple t = X.decompose();
    return {{"x", rounded(t.x, 4)},         {"y", rounded(t.y, 4)},
            {"z", rounded(t.z, 4)},         {"yaw", rounded(t.yaw, 4)},
            {"pitch", rounded(t.pitch, 4)}, {"roll", rounded(t.roll, 4)}};
}

std::string robotOption(const CommandLine& args) {
    return args.valueOr("--robot", sampleCellDescription().robot_model);
}

Location toolOption(const CommandLine& args) {
    if (!args.has("--tool")) return sampleCellDescription().X_flange_tool;
    const std::vector<double> t = args.numbers("--tool", 6);
    return Location::trans(t[0], t[1], t[2], t[3], t[4], t[5]);
}

}  // namespace visguide::cli
