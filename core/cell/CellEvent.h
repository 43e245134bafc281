#pragma once
// CellEvent: what a conveyor run reports while it runs, so a view (the Studio's run page) can
// play it live: every image the camera takes with what vision found in it, and every grasp with
// its outcome, each with the running tallies.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "geometry/Location.h"
#include "vision/Instance.h"

namespace visguide {

struct CellTally {  // running counts at the moment of the event
    int images = 0;
    int grasps = 0;
    int picked = 0;
    int collisions = 0;
    int grasp_failed = 0;
};

struct CellEvent {
    enum class Kind { Image, Grasp };
    Kind kind = Kind::Image;
    double t_s = 0;  // belt time
    CellTally tally;

    // Kind::Image: the frame (shared with the run: copy it to keep it), the instances found,
    // and per instance the grip chosen by the clear-grip test on this image (-1: none clear,
    // -2: not decided on this image).
    cv::Mat image;
    std::vector<Instance> instances;
    std::vector<int> grips;

    // Kind::Grasp: the part and class grasped, the grip, the true tool pose at the grasp and the
    // outcome: "picked", "collision", "grasp_failed", "false_track" (a vision ghost) or "repeat"
    // (a part another track had already dealt with).
    int part_id = 0;
    std::string class_name;
    int grip = -1;
    Location X_base_tool;
    std::string outcome;
    double grasp_error_mm = 0;
};

}  // namespace visguide
