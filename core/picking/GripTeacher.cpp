#include "picking/GripTeacher.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "grasp/ClearGripImage.h"
#include "vision/BlobAnalyzer.h"
#include "vision/ObjectFinder.h"
#include "vision/Segmenter.h"

namespace visguide {

std::optional<Blob> blobUnderTool(const std::vector<Blob>& blobs, const Eigen::Vector2d& uv_G) {
    std::optional<Blob> under;
    double best = std::numeric_limits<double>::infinity();
    for (const Blob& b : blobs) {
        const bool inBox = uv_G.x() >= b.bbox.x && uv_G.x() < b.bbox.x + b.bbox.width &&
                           uv_G.y() >= b.bbox.y && uv_G.y() < b.bbox.y + b.bbox.height;
        const double d = std::hypot(b.uv_C.x - uv_G.x(), b.uv_C.y - uv_G.y());
        if (inBox && d < best) {
            best = d;
            under = b;
        }
    }
    return under;
}

std::optional<Instance> instanceOnBlob(const std::vector<Instance>& instances, const Blob& blob,
                                       double model_radius_px) {
    std::optional<Instance> on;
    double best = std::numeric_limits<double>::infinity();
    for (const Instance& i : instances) {
        const double d = std::hypot(i.u - blob.uv_C.x, i.v - blob.uv_C.y);
        if (d < best && d < 0.25 * model_radius_px) {
            best = d;
            on = i;
        }
    }
    return on;
}

TaughtGrip teachGrip(const cv::Mat& image, const cv::Mat& roi, const Calibration& calib,
                     const ShapeModel& model, const Location& pt_rob, const Grip& gripper) {
    TaughtGrip out;
    // Step 8: VPICTURE, VLOCATE -- the part under the tool is a blob; its C, null orientation.
    const Segmentation seg = Segmenter().segment(image, roi);
    BlobAnalyzer analyzer;
    const Location X_base_vis = calib.X_base_vis();  // to.cam[cam]
    const Eigen::Vector3d p_vis_T = (X_base_vis.inverse() * pt_rob).translation();
    const Eigen::Vector2d uv_G = calib.visToPixel(p_vis_T.head<2>());
    const std::optional<Blob> part = blobUnderTool(analyzer.analyze(seg), uv_G);
    if (!part) {
        std::ostringstream msg;
        msg << "no part lies under the tool point G = (" << uv_G.x() << ", " << uv_G.y() << ") px";
        throw TeachError(msg.str());
    }
    out.part = *part;

    // The trained model locates the same part: its frame's angle and scale now are what Gs_m's
    // offsets are relative to at run time.
    ObjectFinder finder;
    finder.addModel(model);
    const std::optional<Instance> inst =
        instanceOnBlob(finder.find(image, roi).instances, *part, model.radius());
    if (!inst)
        throw TeachError("the model of '" + model.name() +
                         "' does not recognise the part under the tool");
    out.instance = *inst;
    const Eigen::Vector2d uv_inst(inst->u, inst->v);
    const double theta_teach = calib.pixelAngleToVisDeg(uv_inst, inst->angle_deg);
    // The blob's C, moved as the model reports its instances (a near-round part at its
    // outline's centre, ShapeModel::reportedOrigin): the point run time places vis.loc at.
    const cv::Point2d reported =
        model.reportedAt(part->uv_C.x, part->uv_C.y, inst->angle_deg * CV_PI / 180, inst->scale);
    const Eigen::Vector2d p_vis_C = calib.pixelToVis({reported.x, reported.y});
    try {
        out.teaching = teachGraspStyle(calib, pt_rob, p_vis_C, theta_teach, inst->scale);
    } catch (const std::invalid_argument& e) {
        throw TeachError(std::string("cannot learn a grasping style from pt.rob: ") + e.what());
    }
    out.grip = gripper;
    out.grip.gs = out.teaching.gs;
    out.grip.pt_rob = pt_rob;

    // The fingerprint model on the teaching image (the caller decides what a failure means).
    const ClearGripImage clear_image(seg.mask, roi, calib.mmPerPixel(), seg.edge_share,
                                     seg.normalized);
    out.clearance = clearGripTest(clear_image, calib, out.grip, calib.pixelToVis(uv_inst),
                                  theta_teach, inst->scale);
    return out;
}

}  // namespace visguide
