#pragma once
// PickPlanner: the run-time decision for one image (paper, section 5, steps 3-4): locate every
// instance of every installed class, attach each grip's object frame (vis.loc) to it, run the
// clear-grip test of its fingerprints on the image's background mask, compute the tool location
// x_n^0 = to.cam : vis.loc : grip.trans, check that the robot reaches it, and choose the first
// grip that is both clear and reachable (CF).
//
// The grip decision itself (symmetric turns, the belt doubt, the order of preference) is
// grasp/GripChoice's, shared with the conveyor's run; this adds the reach check from here.
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "calib/Calibration.h"
#include "geometry/Location.h"
#include "grasp/ClearGripImage.h"
#include "grasp/ClearGripTest.h"
#include "grasp/Grip.h"
#include "robot/ScaraKinematics.h"
#include "robot/ScaraModel.h"
#include "store/PartClassRecord.h"
#include "vision/FindResult.h"
#include "vision/ObjectFinder.h"
#include "vision/Segmenter.h"

namespace visguide {

struct PickSettings {
    std::string robot_model = "cobra-s800";
    Location X_flange_tool;  // V+ TOOL
    ClearGripTolerance tolerance;
    FinderSettings finder;
};

struct GripPlan {
    int number = 0;           // 1-based, in the order taught
    int turn = 0;             // which of the symmetric equivalents (0 = as located)
    bool clear = false;       // the clear-grip test passed
    bool reachable = false;   // the robot reaches location in some arm configuration
    std::string reason;       // why it cannot be used; empty when clear and reachable
    Location X_vis_obj;       // vis.loc for this grip
    Location X_base_tool;     // x_n^0: where the tool goes, whether clear or not
    GripClearance clearance;  // per finger
};

struct InstancePlan {
    Instance instance;  // pixels: the model frame (C, MIA)
    Eigen::Vector2d p_vis_C = Eigen::Vector2d::Zero();
    double theta_vis_deg = 0;  // model frame heading in vis
    Location X_base_obj;       // the model frame in the robot base
    // One entry per taught grip, in the order taught: the first of its symmetric turns that is
    // clear and reachable, else its turn 0 (so every grip's location is reported).
    std::vector<GripPlan> grips;
    int chosen = -1;       // index into grips of CF (the first usable grip), or -1
    std::string why_none;  // when chosen == -1
};

struct PickPlan {
    std::vector<InstancePlan> instances;
    FindResult find;
    Segmentation segmentation;
    // No region of interest was configured, and the view showed a table and what lies beyond
    // it: everything above was worked out inside the table (vision/BeltRegion).
    bool belt_region_found = false;
    double total_ms = 0;
};

// Who judges reach: the planner at the image's moment (a part lying still: `locate`, the
// Studio), or the caller later (a part on a moving belt: the conveyor judges it at the
// interception point, and every location then counts as reachable here).
enum class ReachCheck { AtImage, ByCaller };

class PickPlanner {
  public:
    // Installs the classes (ShapeModel JSON and grips) for the run, each model under its class's
    // name; throws std::invalid_argument naming the class whose model does not parse.
    PickPlanner(Calibration calibration, const std::vector<PartClassRecord>& classes,
                PickSettings settings = {});

    PickPlan plan(const cv::Mat& image) const;
    // The same inside a region of interest (CV_8U of the image's size, non-zero inside; empty =
    // the whole image): segmentation, search and the clear-grip test see only the inside, and a
    // finger over the outside is out of view. Throws std::invalid_argument for a roi of another
    // size or type, or one too small to fit the belt in.
    PickPlan plan(const cv::Mat& image, const cv::Mat& roi,
                  ReachCheck reach = ReachCheck::AtImage) const;

    // An image of the empty belt as the segmenter's reference (Segmenter::setReference: the belt
    // brightness B = k * reference, and a frame that is mostly part is then flagged doubtful);
    // an empty image clears it. As the conveyor's run segments its frames.
    void setBeltReference(const cv::Mat& empty_belt);

    // The plan for one instance found in an image already prepared for the clear-grip test
    // (grasp/GripChoice: the one grip decision). `belt_doubtful`: the segmenter doubts the mask
    // (no grip is then clear; `belt_doubt` says why).
    InstancePlan planInstance(const Instance& instance, const ClearGripImage& clear_image,
                              bool belt_doubtful = false, const std::string& belt_doubt = {},
                              ReachCheck reach = ReachCheck::AtImage) const;

    const Calibration& calibration() const { return calibration_; }
    const ScaraModel& robot() const { return *robot_; }
    const ObjectFinder& finder() const { return finder_; }
    const Segmenter& segmenter() const { return segmenter_; }

  private:
    struct ClassGrips {
        std::string name;
        int symmetry_order = 1;
        MultipleFingerprintModel grips;
    };
    const ClassGrips* classGrips(const std::string& name) const;
    bool reaches(const Location& X_base_tool, std::string* why) const;

    Calibration calibration_;
    PickSettings settings_;
    const ScaraModel* robot_ = nullptr;
    Segmenter segmenter_;
    ObjectFinder finder_;
    std::vector<ClassGrips> classes_;
};

}  // namespace visguide
