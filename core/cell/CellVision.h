#pragma once
// CellVision: what the conveyor cell's controller learns from one camera image -- the seam in
// PickingCell::run where "vision reports instances". The cell renders the frame and hands it
// over; vision locates the instances in it and, for the ones the cell asks about, gives the grip
// decision of grasp/GripChoice (the one decision every route that picks makes). Reach is left
// out of that decision: the part moves on, so the cell judges reach at the interception point
// (InterceptionPlanner), the one place that rule lives for a moving part.
//
// Two implementations, which the cell cannot tell apart: LocalCellVision (in this process: the
// run's ObjectFinder and clear-grip windows) and the `visguide serve` client of `run --server`
// (app/cli/ServerCellVision, over TCP; the core knows nothing of the network).
#include <cstddef>
#include <opencv2/core.hpp>
#include <vector>

#include "calib/Calibration.h"
#include "cell/SampleCell.h"
#include "vision/Instance.h"

namespace visguide {

// What vision needs to know of the run before its first image.
struct CellVisionSetup {
    const Calibration* calib = nullptr;       // to.cam as the cell's controller believes it
    std::vector<const TaughtClass*> classes;  // the run's classes, in the run's order
    cv::Mat empty_belt;                       // the empty belt, imaged at the start: the
                                              // segmenter's reference
};

// The grip decision for one instance (GripChoice's CF without a reach rule).
struct CellGripDecision {
    int grip = -1;        // 0-based index of the chosen grip in the order taught; -1: none clear
    double turn_deg = 0;  // at which of the part's symmetric turns
    bool belt_doubtful = false;  // the segmenter doubted this image's belt model (no grip clear)
};

class CellVision {
  public:
    virtual ~CellVision() = default;
    // Called once, before the first image. Throws std::invalid_argument when vision cannot
    // serve this run (e.g. a server with other classes).
    virtual void start(const CellVisionSetup& setup) = 0;
    // Every instance located in `image` (CV_8U grey, the camera's size).
    virtual std::vector<Instance> locate(const cv::Mat& image) = 0;
    // The grip decision for instance `i` of the last image located. The cell asks only about
    // instances it decides on, so an implementation may do the clear-grip work lazily.
    virtual CellGripDecision decide(std::size_t i) = 0;
};

}  // namespace visguide
