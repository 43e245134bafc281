#include "cell/LocalCellVision.h"

#include <stdexcept>

#include "grasp/GripChoice.h"

namespace visguide {

void LocalCellVision::start(const CellVisionSetup& setup) {
    if (!setup.calib) throw std::invalid_argument("cell vision needs the run's calibration");
    calib_ = setup.calib;
    for (const TaughtClass* tc : setup.classes) {
        taught_[tc->name] = tc;
        finder_.addModel(tc->model);
        reach_mm_[tc->name] = ClearGripWindow::reachMm(tc->grips);
    }
    segmenter_ = Segmenter(finder_.segmenterSettings());  // parts of either polarity
    segmenter_.setReference(setup.empty_belt);
    // The belt model comes from the whole frame, once per image; only the windows around the
    // instances are thresholded (see ClearGripWindow for why a window is never segmented alone).
    clear_grip_ = std::make_unique<ClearGripWindow>(segmenter_, *calib_);
}

std::vector<Instance> LocalCellVision::locate(const cv::Mat& image) {
    image_ = image;
    belt_.reset();
    instances_ = finder_.find(image).instances;
    return instances_;
}

CellGripDecision LocalCellVision::decide(std::size_t i) {
    const Instance& inst = instances_.at(i);
    const TaughtClass& tc = *taught_.at(inst.model);
    if (!belt_) belt_ = segmenter_.fitBelt(image_);
    const Eigen::Vector2d uv(inst.u, inst.v);
    const Eigen::Vector2d p_vis_C = calib_->pixelToVis(uv);
    const double theta = calib_->pixelAngleToVisDeg(uv, inst.angle_deg);
    // Reach is judged later, at the interception point: the part moves on.
    const std::optional<ClearGripImage> window =
        clear_grip_->prepare(image_, *belt_, reach_mm_.at(tc.name), inst);
    const GripChoice choice =
        window ? chooseGrip(*window, *calib_, tc.grips, tc.model.symmetryOrder(), p_vis_C, theta,
                            inst.scale, belt_->belt_doubtful, belt_->belt_doubt)
               : GripChoice{};
    CellGripDecision d;
    d.belt_doubtful = belt_->belt_doubtful;
    if (choice.chosen >= 0) {
        d.grip = choice.grips[static_cast<size_t>(choice.chosen)].grip;
        d.turn_deg = choice.grips[static_cast<size_t>(choice.chosen)].turn_deg;
    }
    return d;
}

}  // namespace visguide
