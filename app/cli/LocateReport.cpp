#include "cli/LocateReport.h"

#include <algorithm>
#include <cmath>
#include <iostream>

#include "camera/ImageListSource.h"
#include "camera/VideoCaptureSource.h"
#include "cli/CliSupport.h"
#include "cli/CommandLine.h"

namespace visguide::cli {
namespace {

nlohmann::json gripJson(const GripPlan& g) {
    nlohmann::json fingers = nlohmann::json::array();
    for (const FingerClearance& f : g.clearance.fingers) {
        nlohmann::json fj = {{"background", rounded(f.background_fraction, 6)},
                             {"visible", f.visible},
                             {"pixels", f.pixels},
                             {"foreground_pixels", f.foreground_pixels}};
        fj["clearance_mm"] = std::isfinite(f.clearance_mm)
                                 ? nlohmann::json(rounded(f.clearance_mm, 4))
                                 : nlohmann::json(nullptr);
        fingers.push_back(fj);
    }
    return {{"grip", g.number},
            {"turn", g.turn},
            {"clear", g.clear},
            {"reachable", g.reachable},
            {"location", locationJson(g.X_base_tool)},
            {"fingers", fingers},
            {"reason", g.reason}};
}

}  // namespace

PlannerOptions plannerOptions(const CommandLine& args) {
    PlannerOptions o;
    o.db_path = args.value("--db");
    o.robot_model = robotOption(args);
    o.X_flange_tool = toolOption(args);
    return o;
}

std::unique_ptr<PickPlanner> makePlanner(const PlannerOptions& options, const Calibration& calib,
                                         std::vector<std::string>* class_names) {
    const ModelDatabase db = openDatabase(options.db_path, OpenMode::ReadOnly);
    const std::vector<PartClassRecord> classes = db.loadAll();
    if (classes.empty()) throw UsageError("the database " + db.path() + " holds no part class");
    if (class_names) {
        class_names->clear();
        for (const PartClassRecord& c : classes) class_names->push_back(c.name);
    }
    PickSettings settings;
    settings.robot_model = options.robot_model;
    settings.X_flange_tool = options.X_flange_tool;
    try {
        return std::make_unique<PickPlanner>(calib, classes, settings);
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
}

std::unique_ptr<ImageSource> openImageSource(const std::string& kind, const std::string& value,
                                             const std::string& option) {
    try {
        if (kind == "folder")
            return std::make_unique<ImageListSource>(ImageListSource::fromFolder(value));
        if (kind == "video") return VideoCaptureSource::openVideo(value);
        if (kind == "camera") {
            const double index = CommandLine::parseNumber("option " + option, value);
            if (index != std::floor(index) || index < 0 || index > 1000)
                throw UsageError("option " + option + " must be a device index (0, 1, ... 1000)");
            return VideoCaptureSource::openCamera(static_cast<int>(index));
        }
    } catch (const UsageError&) {
        throw;
    } catch (const std::exception& e) {
        throw UsageError(e.what());
    }
    throw UsageError("option " + option + ": unknown image source '" + kind +
                     "' (folder, video or camera)");
}

nlohmann::json instanceJson(const InstancePlan& ip) {
    const LocationTuple t = ip.X_base_obj.decompose();
    nlohmann::json ij = {{"model", ip.instance.model},
                         {"score", rounded(ip.instance.score, 4)},
                         {"u", rounded(ip.instance.u, 4)},
                         {"v", rounded(ip.instance.v, 4)},
                         {"angle", rounded(ip.instance.angle_deg, 4)},
                         {"scale", rounded(ip.instance.scale, 5)},
                         {"symmetry_order", ip.instance.symmetry_order},
                         {"x", rounded(t.x, 4)},
                         {"y", rounded(t.y, 4)},
                         {"rz", rounded(ip.X_base_obj.headingDeg(), 4)}};
    ij["grips"] = nlohmann::json::array();
    for (const GripPlan& g : ip.grips) ij["grips"].push_back(gripJson(g));
    if (ip.chosen >= 0) {
        ij["grip"] = ip.grips[static_cast<size_t>(ip.chosen)].number;
        ij["pick"] = locationJson(ip.grips[static_cast<size_t>(ip.chosen)].X_base_tool);
        ij["why_none"] = nullptr;
    } else {
        ij["grip"] = nullptr;
        ij["pick"] = nullptr;
        ij["why_none"] = ip.why_none;
    }
    return ij;
}

void toSourcePixels(PickPlan& plan, const CalibratedImages& calibrated) {
    for (InstancePlan& ip : plan.instances) {
        Instance& in = ip.instance;
        const Eigen::Vector2d view_px(in.u, in.v);
        const Eigen::Vector2d source_px = calibrated.toSource(view_px);
        if (in.symmetry_order != 0) {  // kept in [0, 360 / order); a round part's stays 0
            const double period = 360.0 / std::max(1, in.symmetry_order);
            const double a = std::fmod(calibrated.angleToSourceDeg(view_px, in.angle_deg), period);
            in.angle_deg = a < 0 ? a + period : a;
        }
        in.u = source_px.x();
        in.v = source_px.y();
    }
}

nlohmann::json planJson(const PickPlan& plan, const std::string& label, const cv::Mat& image) {
    nlohmann::json doc;
    doc["image"] = label;
    doc["width"] = image.cols;
    doc["height"] = image.rows;
    doc["time_ms"] = rounded(plan.total_ms, 2);
    doc["belt_clipped_fraction"] = rounded(plan.segmentation.belt_clipped_fraction, 4);
    // The segmenter doubted its belt model (the image is probably mostly part): no grip is clear.
    doc["belt_doubtful"] = plan.segmentation.belt_doubtful;
    // No region of interest configured, and the view showed a table and its surroundings: the
    // table was searched alone (a finger beyond it is out of view).
    doc["belt_region_found"] = plan.belt_region_found;
    // Parts darker and lighter than the belt: both searched, both part to the clear-grip test.
    doc["both_polarities"] = plan.segmentation.two_sided;
    doc["instances"] = nlohmann::json::array();
    for (const InstancePlan& ip : plan.instances) doc["instances"].push_back(instanceJson(ip));
    return doc;
}

void warnWhenBeltClipped(const PickPlan& plan, const std::string& label) {
    const double clipped = plan.segmentation.belt_clipped_fraction;
    if (clipped <= kMaxBeltClippedFraction) return;
    std::cerr << "visguide: warning: " << label << ": the camera clipped "
              << static_cast<int>(std::lround(100 * clipped))
              << "% of the belt (grey 0 or >= " << kClippedGrey
              << "): a part's highlight there cannot be told from missing material; change the "
                 "exposure\n";
}

}  // namespace visguide::cli
