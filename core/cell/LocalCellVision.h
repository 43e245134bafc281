#pragma once
// LocalCellVision: the conveyor cell's vision in the run's own process (CellVision). The
// instances come from an ObjectFinder with the run's classes; a grip decision is made lazily,
// on a window of the frame around the instance (ClearGripWindow), with the belt model fitted on
// the whole frame once per image against the empty-belt reference, and GripChoice's rule
// without a reach check.
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "cell/CellVision.h"
#include "picking/ClearGripWindow.h"
#include "vision/BeltModel.h"
#include "vision/ObjectFinder.h"
#include "vision/Segmenter.h"

namespace visguide {

class LocalCellVision : public CellVision {
  public:
    void start(const CellVisionSetup& setup) override;
    std::vector<Instance> locate(const cv::Mat& image) override;
    CellGripDecision decide(std::size_t i) override;

  private:
    const Calibration* calib_ = nullptr;
    std::map<std::string, const TaughtClass*> taught_;
    std::map<std::string, double> reach_mm_;  // how far from C a finger of the class can reach
    ObjectFinder finder_;
    Segmenter segmenter_;
    std::unique_ptr<ClearGripWindow> clear_grip_;
    cv::Mat image_;  // the last image located (shared, not copied)
    std::vector<Instance> instances_;
    std::optional<BeltModel> belt_;  // of image_, fitted on the first decision asked for
};

}  // namespace visguide
