#pragma once
// What `locate` and `serve` share: installing the model database's classes once (paper,
// section 5, step 2) and the JSON report of one located image. `locate --json` prints it and
// every `serve` reply about an image carries it, so the two stay field for field the same
// (a public contract: fields are added, never renamed or dropped; see LocateCommand.cpp).
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "calib/Calibration.h"
#include "camera/ImageSource.h"
#include "cli/CliSupport.h"
#include "geometry/Location.h"
#include "picking/PickPlanner.h"

namespace visguide::cli {

class CommandLine;

// Where the classes come from and how the robot holds the tool: --db, --robot, --tool.
struct PlannerOptions {
    std::string db_path;
    std::string robot_model = "cobra-s800";
    Location X_flange_tool;
};
PlannerOptions plannerOptions(const CommandLine& args);

// Every class of the database installed for `calib` (their names in `class_names` when given);
// UsageError when the database cannot be read, holds no class, or a class's model does not
// parse.
std::unique_ptr<PickPlanner> makePlanner(const PlannerOptions& options, const Calibration& calib,
                                         std::vector<std::string>* class_names = nullptr);

// An image source by kind and value, as `locate --folder DIR | --video FILE | --camera N` and
// `serve --source folder:DIR | video:FILE | camera:N` name it. UsageError for another kind, a
// camera index that is not a whole number in 0..1000, or a source that does not open; `option`
// names the flag in the message.
std::unique_ptr<ImageSource> openImageSource(const std::string& kind, const std::string& value,
                                             const std::string& option);

// The instances' pixel poses (u, v, angle) from the calibrated image into the source image's
// pixels, where the user reads them (a change only when the calibration rectifies).
void toSourcePixels(PickPlan& plan, const CalibratedImages& calibrated);
// The report of one image: {"image", "width", "height", "time_ms", "belt_clipped_fraction",
// "belt_doubtful", "instances": [...]}.
nlohmann::json planJson(const PickPlan& plan, const std::string& label, const cv::Mat& image);
// More of the belt clipped than this, and the exposure is wrong for the glare rule
// (core/vision/CandidateArbiter): a command warns.
constexpr double kMaxBeltClippedFraction = 0.05;
// One line on stderr when the camera clipped more than kMaxBeltClippedFraction of the belt.
void warnWhenBeltClipped(const PickPlan& plan, const std::string& label);
// One instance of it (an element of "instances").
nlohmann::json instanceJson(const InstancePlan& instance);

}  // namespace visguide::cli
