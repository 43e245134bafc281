#include "picking/PickPlanner.h"

#include <chrono>
#include <stdexcept>

#include "grasp/GripChoice.h"
#include "picking/ClearGripWindow.h"
#include "vision/BeltRegion.h"

namespace visguide {
namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

PickPlanner::PickPlanner(Calibration calibration, const std::vector<PartClassRecord>& classes,
                         PickSettings settings)
    : calibration_(std::move(calibration)),
      settings_(std::move(settings)),
      robot_(&scaraModel(settings_.robot_model)),
      segmenter_(settings_.finder.segmentation),
      finder_(settings_.finder) {
    for (const PartClassRecord& record : classes) {
        ShapeModel model;
        try {
            model = ShapeModel::fromJson(record.model_json);
        } catch (const std::exception& e) {
            // The database's content is at fault, not the program.
            throw std::invalid_argument("class '" + record.name +
                                        "': its recognition model does not load: " + e.what());
        }
        // Instances are reported under the model's name and find their grips by it: the class's
        // name rules (a database renamed before models carried the new name still works).
        model.rename(record.name);
        finder_.addModel(model);
        classes_.push_back({model.name(), model.symmetryOrder(), record.grips});
    }
    // The clear-grip test sees parts of either polarity, as the finder does.
    segmenter_ = Segmenter(finder_.segmenterSettings());
}

const PickPlanner::ClassGrips* PickPlanner::classGrips(const std::string& name) const {
    for (const ClassGrips& c : classes_)
        if (c.name == name) return &c;
    return nullptr;
}

bool PickPlanner::reaches(const Location& X_base_tool, std::string* why) const {
    for (ArmConfig config : {ArmConfig::Righty, ArmConfig::Lefty}) {
        try {
            inverseKinematics(*robot_, X_base_tool, config, settings_.X_flange_tool);
            return true;
        } catch (const ReachError& e) {
            if (why && why->empty()) *why = e.what();
        }
    }
    return false;
}

InstancePlan PickPlanner::planInstance(const Instance& instance, const ClearGripImage& clear_image,
                                       bool belt_doubtful, const std::string& belt_doubt,
                                       ReachCheck reach) const {
    InstancePlan out;
    out.instance = instance;
    const Eigen::Vector2d uv(instance.u, instance.v);
    out.p_vis_C = calibration_.pixelToVis(uv);
    out.theta_vis_deg = calibration_.pixelAngleToVisDeg(uv, instance.angle_deg);
    out.X_base_obj = calibration_.X_base_vis() *  // to.cam[cam] : the model frame
                     Location::trans(out.p_vis_C.x(), out.p_vis_C.y(), 0, 0, 0, out.theta_vis_deg);

    const ClassGrips* grips = classGrips(instance.model);
    if (!grips || grips->grips.empty()) {
        out.why_none = "class '" + instance.model + "' has no taught grip";
        return out;
    }
    ReachRule rule;  // empty: every location counts as reachable (GripChoice)
    if (reach == ReachCheck::AtImage)
        rule = [this](const Location& X_base_tool, std::string* why) {
            return reaches(X_base_tool, why);
        };
    const GripChoice choice =
        chooseGrip(clear_image, calibration_, grips->grips, grips->symmetry_order, out.p_vis_C,
                   out.theta_vis_deg, instance.scale, belt_doubtful, belt_doubt, rule);
    for (const GripOption& o : choice.grips) {
        GripPlan plan;
        plan.number = o.grip + 1;
        plan.turn = o.turn;
        plan.clear = o.clear;
        plan.reachable = o.reachable;
        plan.reason = o.reason;
        plan.X_vis_obj = o.X_vis_obj;
        plan.X_base_tool = o.X_base_tool;
        plan.clearance = o.clearance;
        out.grips.push_back(std::move(plan));
    }
    out.chosen = choice.chosen;
    out.why_none = choice.why_none;
    return out;
}

PickPlan PickPlanner::plan(const cv::Mat& image) const { return plan(image, cv::Mat()); }

void PickPlanner::setBeltReference(const cv::Mat& empty_belt) {
    if (empty_belt.empty())
        segmenter_.clearReference();
    else
        segmenter_.setReference(empty_belt);
}

PickPlan PickPlanner::plan(const cv::Mat& image, const cv::Mat& configured_roi,
                           ReachCheck reach) const {
    const auto t0 = std::chrono::steady_clock::now();
    PickPlan out;
    // One region for the segmentation, the finder and the clear-grip test: a finger beyond a
    // table found without a configured region is out of view, as beyond a configured one.
    const cv::Mat grey = toGrey8(image, "PickPlanner::plan");  // converted once for all three
    const cv::Mat roi = beltRegionOr(configured_roi, grey);
    out.belt_region_found = configured_roi.empty() && !roi.empty();
    out.segmentation = segmenter_.segment(grey, roi);
    out.find = finder_.find(grey, roi, ObjectFinder::EmptyRegion::WholeImage);  // looked above
    // Each instance's clear-grip test on a window around it cut from the frame's mask: only the
    // pixels its grips' fingers can reach are prepared (picking/ClearGripWindow, as the
    // conveyor's run does), not the whole frame.
    const ClearGripWindow windows(segmenter_, calibration_);
    for (const Instance& instance : out.find.instances) {
        const ClassGrips* grips = classGrips(instance.model);
        std::optional<ClearGripImage> window;
        if (grips && !grips->grips.empty())
            window = windows.cut(out.segmentation, roi, ClearGripWindow::reachMm(grips->grips),
                                 instance, settings_.tolerance);
        if (!window)  // no grip to test (planInstance says so), or nothing of it in view
            window = ClearGripImage::ofWindow(
                cv::Mat::zeros(1, 1, CV_8U), {-1, -1}, calibration_.mmPerPixel(),
                out.segmentation.edge_share, cv::Mat(), settings_.tolerance);
        out.instances.push_back(planInstance(instance, *window, out.segmentation.belt_doubtful,
                                             out.segmentation.belt_doubt, reach));
    }
    out.total_ms = msSince(t0);
    return out;
}

}  // namespace visguide
