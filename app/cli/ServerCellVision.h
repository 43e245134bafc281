#pragma once
// ServerCellVision: the conveyor cell's vision through `visguide serve` (CellVision), as a real
// robot controller would get it: every frame the run renders is sent to the server with the
// request, {"cmd": "locate", "image_bytes": N, "reach": false} and the frame as N bytes of a PGM
// file (no file system shared with the server), and the reply's instances and chosen grips are
// handed to the cell. The grip
// decision is the server's (grasp/GripChoice, the same as the run's own vision); reach is left to
// the cell, which judges it at the interception point.
//
// Before the first frame: the server's classes must be the run's (status), and the run's empty
// belt is given to it as the segmenter's reference ({"cmd": "reference"}). Every instance is
// also checked against the run's calibration: the server's base position for it must be where
// the run's to.cam puts it (else the server was started on another calibration). Every failure
// (unreachable, refused, an error reply, other classes or calibration) is a UsageError naming
// the server.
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
    // all its clients).
    ~ServerCellVision() override;

    void start(const CellVisionSetup& setup) override;
    std::vector<Instance> locate(const cv::Mat& image) override;
    CellGripDecision decide(std::size_t i) override;

  private:
    // The reply to `request`, sent with `image` as its image bytes unless it is empty.
    nlohmann::json call(nlohmann::json request, const cv::Mat& image = cv::Mat());
    std::vector<Instance> locateOrThrow(const cv::Mat& image);
    static std::string encodeImage(const cv::Mat& image);

    std::string host_port_;
    std::string token_;
    server::VisionClient client_;
    const Calibration* calib_ = nullptr;
    std::vector<const TaughtClass*> classes_;
    std::vector<CellGripDecision> decisions_;  // of the last image located
    bool reference_given_ = false;
};

}  // namespace visguide::cli
