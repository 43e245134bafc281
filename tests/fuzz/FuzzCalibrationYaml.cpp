// libFuzzer target: a calibration file as `visguide locate --calib` and the others read it
// (Calibration::load; the CLI refuses every exception it throws with exit 2). A calibration
// that loads must map pixels, give its vision frame, and write and read back; one that
// rectifies must give its rectified view or refuse it (std::invalid_argument, as calibrate and
// CalibratedImages do), and the view's calibration must hold its own rules.
#include <stdexcept>

#include "FuzzSupport.h"
#include "calib/Calibration.h"
#include "calib/RectifiedView.h"

using namespace visguide;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string path = fuzz::writeInput(fuzz::bytesOf(data, size), "calib.yml");
    Calibration calib;
    try {
        calib = Calibration::load(path);
    } catch (const std::exception&) {
        return 0;
    }
    try {
        (void)calib.pixelToBase(calib.imageCentre());
        (void)calib.X_base_vis();
    } catch (const std::logic_error&) {
        // imageCentre() of a homography with no image size and no pairs centre (documented)
    }
    (void)Calibration::fromYaml(calib.toYaml());
    if (calib.rectify) {
        try {
            const RectifiedView view = rectifiedView(calib);
            if (!view.calibration.mapProblem().empty()) __builtin_trap();
            (void)Calibration::fromYaml(view.calibration.toYaml());
        } catch (const std::invalid_argument&) {
        }
    }
    return 0;
}
