#pragma once
// ServerCellVision: the conveyor cell's vision through `visguide serve` (CellVision), as a real
// robot controller would get it: every frame the run renders is written to a file in a folder
// the run owns (removed with this object), located by the server with {"cmd": "locate", "image":
// FILE, "reach": false}, and its reply's instances and chosen grips handed to the cell. The grip
// decision is the server's (grasp/GripChoice, the same as the run's own vision); reach is left to
// the cell, which judges it at the interception point.
//
// Before the first frame: the server's classes must be the run's (status), and the run's empty
// belt is given to it as the segmenter's reference ({"cmd": "reference"}). Every instance is
// also checked against the run's calibration: the server's base position for it must be where
// the run's to.cam puts it (else the server was started on another calibration). Every failure
// (unreachable, refused, an error reply, other classes or calibration) is a UsageError naming
// the server.
#include <QTemporaryDir>
#include <memory>
#include <string>
#include <vector>

#include "cell/CellVision.h"
#include "server/VisionClient.h"

namespace visguide::cli {

class ServerCellVision : public CellVision {
  public:
    // `host_port` as serve prints it ("listening on HOST:PORT"); `token` empty when the server
    // asks for none. Connects at once (UsageError when it cannot).
    ServerCellVision(std::string host_port, std::string token);
    // Drops the belt reference it gave the server (best effort: the server's state is shared by
    // all its clients) and removes the frames' folder.
    ~ServerCellVision() override;

    void start(const CellVisionSetup& setup) override;
    std::vector<Instance> locate(const cv::Mat& image) override;
    CellGripDecision decide(std::size_t i) override;

  private:
    nlohmann::json call(nlohmann::json request);
    std::vector<Instance> locateOrThrow(const cv::Mat& image);
    std::string writeImage(const cv::Mat& image, const std::string& name) const;

    std::string host_port_;
    std::string token_;
    server::VisionClient client_;
    QTemporaryDir dir_;  // the frames, removed with this object
    const Calibration* calib_ = nullptr;
    std::vector<const TaughtClass*> classes_;
    std::vector<CellGripDecision> decisions_;  // of the last image located
    bool reference_given_ = false;
};

}  // namespace visguide::cli
