#include "picking/PickPlanner.h"

#include <chrono>
#include <stdexcept>

#include "grasp/GraspFrames.h"

namespace visguide {
namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// The angles at which a part of this symmetry order looks the same.
std::vector<double> symmetricTurnsDeg(int order) {
    if (order == ShapeModel::kRound) {
        std::vector<double> turns;
        for (int k = 0; k < 12; ++k) turns.push_back(30.0 * k);
        return turns;
    }
    std::vector<double> turns;
    const int n = std::max(order, 1);
    for (int k = 0; k < n; ++k) turns.push_back(360.0 * k / n);
    return turns;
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

InstancePlan PickPlanner::planInstance(const Instance& instance,
                                       const ClearGripImage& clear_image) const {
    InstancePlan out;
    out.instance = instance;
    const Eigen::Vector2d uv(instance.u, instance.v);
    out.p_vis_C = calibration_.pixelToVis(uv);
    out.theta_vis_deg = calibration_.pixelAngleToVisDeg(uv, instance.angle_deg);
    const Location X_base_vis = calibration_.X_base_vis();  // to.cam[cam]
    out.X_base_obj =
        X_base_vis * Location::trans(out.p_vis_C.x(), out.p_vis_C.y(), 0, 0, 0, out.theta_vis_deg);

    const ClassGrips* grips = classGrips(instance.model);
    if (!grips || grips->grips.empty()) {
        out.why_none = "class '" + instance.model + "' has no taught grip";
        return out;
    }
    // Every grip is reported, clear or not (an integrator sees why grip 1 was passed over); for
    // each grip the first symmetric turn that is clear and reachable stands for it, else turn 0.
    const std::vector<double> turns = symmetricTurnsDeg(grips->symmetry_order);
    for (size_t g = 0; g < grips->grips.size(); ++g) {
        const Grip& grip = grips->grips[g];
        GripPlan first;
        for (size_t t = 0; t < turns.size(); ++t) {
            GripPlan plan;
            plan.number = static_cast<int>(g) + 1;
            plan.turn = static_cast<int>(t);
            const double theta = out.theta_vis_deg + turns[t];
            plan.clearance =
                clearGripTest(clear_image, calibration_, grip, out.p_vis_C, theta, instance.scale);
            plan.X_vis_obj = plan.clearance.X_vis_obj;
            plan.X_base_tool = graspToolInBase(X_base_vis, plan.X_vis_obj, grip.gs);
            plan.clear = plan.clearance.clear;
            std::string why;
            plan.reachable = reaches(plan.X_base_tool, &why);
            if (!plan.clear)
                plan.reason = "not clear: " + plan.clearance.reason;
            else if (!plan.reachable)
                plan.reason = "unreachable: " + why;
            if (t == 0) first = plan;
            if (plan.clear && plan.reachable) {
                first = plan;
                break;
            }
        }
        out.grips.push_back(first);
        if (out.chosen < 0 && first.clear && first.reachable)
            out.chosen = static_cast<int>(out.grips.size()) - 1;
    }
    if (out.chosen < 0) {
        std::string why;
        for (const GripPlan& g : out.grips)
            why += (why.empty() ? "" : "; ") + std::string("grip ") + std::to_string(g.number) +
                   " " + g.reason;
        out.why_none = why.empty() ? "no grip is clear and reachable" : why;
    }
    return out;
}

PickPlan PickPlanner::plan(const cv::Mat& image) const { return plan(image, cv::Mat()); }

PickPlan PickPlanner::plan(const cv::Mat& image, const cv::Mat& roi) const {
    const auto t0 = std::chrono::steady_clock::now();
    PickPlan out;
    out.segmentation = segmenter_.segment(image, roi);
    out.find = finder_.find(image, roi);
    const ClearGripImage clear_image(out.segmentation.mask, roi, calibration_.mmPerPixel(),
                                     settings_.tolerance);
    for (const Instance& instance : out.find.instances)
        out.instances.push_back(planInstance(instance, clear_image));
    out.total_ms = msSince(t0);
    return out;
}

}  // namespace visguide
