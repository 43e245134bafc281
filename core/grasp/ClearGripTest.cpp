#include "grasp/ClearGripTest.h"

#include <sstream>
#include <stdexcept>

#include "calib/Calibration.h"
#include "grasp/GraspFrames.h"

namespace visguide {

GripClearance clearGripTest(const ClearGripImage& image, const Grip& grip,
                            const std::vector<FingerQuad>& quads) {
    if (quads.empty()) throw std::invalid_argument("clearGripTest: the grip has no finger windows");
    if (!(grip.safety_margin_mm >= 0)) {
        std::ostringstream msg;
        msg << "clearGripTest: the safety margin must be >= 0, got " << grip.safety_margin_mm
            << " mm";
        throw std::invalid_argument(msg.str());
    }
    GripClearance g;
    g.quads = quads;
    g.clear = true;
    g.fingers.reserve(quads.size());
    for (std::size_t i = 0; i < quads.size(); ++i) {
        FingerClearance f = image.measureFinger(quads[i]);
        const int solid = f.foreground_pixels - f.noise_pixels;
        const int max_noise = image.tolerance().max_noise_pixels;
        const bool outside = !f.visible && grip.viewing == FingerViewing::OutsideIsNotClear;
        f.clear = !outside && solid == 0 && f.noise_pixels <= max_noise &&
                  f.clearance_mm >= grip.safety_margin_mm;
        // The message is built only for the first failing finger: a stream costs more than the
        // whole window test.
        if (!f.clear && g.clear) {
            std::ostringstream why;
            if (outside)
                why << "finger " << i << " is outside the field of view";
            else if (solid > 0)
                why << "finger " << i << " covers " << solid << " foreground pixel(s) of a part";
            else if (f.noise_pixels > max_noise)
                why << "finger " << i << " covers " << f.noise_pixels
                    << " isolated foreground pixels, more than the " << max_noise
                    << " tolerated as noise";
            else
                why << "finger " << i << " clearance " << f.clearance_mm
                    << " mm is below the safety margin " << grip.safety_margin_mm << " mm";
            g.clear = false;
            g.reason = why.str();
        }
        g.fingers.push_back(f);
    }
    return g;
}

GripClearance clearGripTest(const ClearGripImage& image, const Calibration& calib, const Grip& grip,
                            const Eigen::Vector2d& p_vis_C_inst, double theta_inst_deg,
                            double scale_inst) {
    const Location X_vis_obj =
        instanceObjectFrame(grip.gs, p_vis_C_inst, theta_inst_deg, scale_inst);
    GripClearance g =
        clearGripTest(image, grip, projectFingers(fingerprintsInVis(grip, X_vis_obj), calib));
    g.X_vis_obj = X_vis_obj;
    return g;
}

std::vector<GripClearance> clearGripTests(const ClearGripImage& image, const Calibration& calib,
                                          const MultipleFingerprintModel& mfgp,
                                          const Eigen::Vector2d& p_vis_C_inst,
                                          double theta_inst_deg, double scale_inst) {
    std::vector<GripClearance> out;
    out.reserve(mfgp.size());
    for (const Grip& grip : mfgp)
        out.push_back(clearGripTest(image, calib, grip, p_vis_C_inst, theta_inst_deg, scale_inst));
    return out;
}

int firstClearGrip(const std::vector<GripClearance>& results) {
    for (std::size_t i = 0; i < results.size(); ++i)
        if (results[i].clear) return static_cast<int>(i);
    return -1;
}

}  // namespace visguide
