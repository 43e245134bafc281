#pragma once
// Loading what the subcommands take from the user, each failure a UsageError (exit 2) with
// one line that names the file and the problem.
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "calib/CalibratedImages.h"
#include "calib/Calibration.h"
#include "geometry/Location.h"
#include "store/ModelDatabase.h"

namespace visguide::cli {

class CommandLine;

// An 8-bit grey image by the one reading rule (camera/ImageFile.h); UsageError when the file is
// missing, does not decode, is empty or over the size limit.
cv::Mat readGreyImage(const std::string& path);
Calibration readCalibration(const std::string& path);
// The image as the calibration sees it (calib/CalibratedImages.h, the one place images meet
// calibrations, shared with the Studio), each of its refusals a UsageError. For a stream of
// images keep one CalibratedImages: the remap tables are made once. calibration() is the
// calibrated image's (the rectified view's when the calibration rectifies); pixel coordinates
// the user gives or reads are the source image's, and toView / toSource convert them.
class CalibratedImages {
  public:
    explicit CalibratedImages(Calibration calib);
    cv::Mat operator()(const cv::Mat& image) const;

    const Calibration& calibration() const { return images_->calibration(); }
    bool rectifies() const { return images_->rectifies(); }
    Eigen::Vector2d toView(const Eigen::Vector2d& source_px) const;
    Eigen::Vector2d toSource(const Eigen::Vector2d& view_px) const;
    double angleToSourceDeg(const Eigen::Vector2d& view_px, double angle_deg) const;
    // `what` names the region in the error (a vertex beyond the view's horizon, say).
    RegionOfInterest toView(const RegionOfInterest& source_roi, const std::string& what) const;

  private:
    std::optional<visguide::CalibratedImages> images_;
};
LensModel readLens(const std::string& path);
// The region of interest a command looks in: --roi X,Y,W,H or --roi-polygon U1,V1,... when
// given (UsageError for both, or a bad one), else the calibration's.
RegionOfInterest regionOfInterestOption(const CommandLine& args, const Calibration& calib);
// Its mask for `image` (empty for the whole image); UsageError when a vertex lies outside it.
cv::Mat regionOfInterestMask(const RegionOfInterest& roi, const cv::Mat& image);
// MustExist for commands that read, CreateIfMissing for those that train.
ModelDatabase openDatabase(const std::string& path, OpenMode mode);
// UsageError when writing `output` would overwrite `input`: the same file (same device and
// inode: hard links and symbolic links included) or, for an output not yet there, the same
// canonical path. `output_flag` and `input_flag` name them in the message.
void requireDistinctFiles(const std::string& output, const std::string& output_flag,
                          const std::string& input, const std::string& input_flag);
// UsageError when `output` is an existing directory (an image or JSON is written there).
void requireNotDirectory(const std::string& output, const std::string& output_flag);
// A class name as the database accepts it.
std::string className(const std::string& name);

nlohmann::json locationJson(const Location& X);

// V+ TOOL (X_flange_tool) from --tool X,Y,Z,YAW,PITCH,ROLL. The default is the sample cell's
// (samples/cell/cell.json's robot.tool: its tool point 150 mm below the flange, since the Cobra
// s800's flange stroke ends 132 mm above the table and with no tool no location on the table
// would be reachable).
Location toolOption(const CommandLine& args);
// The robot model from --robot, by default the sample cell's (robot.model).
std::string robotOption(const CommandLine& args);
// JSON numbers with a fixed number of decimals, so outputs diff cleanly.
double rounded(double value, int decimals);

}  // namespace visguide::cli
