#include "store/StoreValidation.h"

#include <cmath>
#include <cstdio>

#include "store/StoreError.h"

namespace visguide {

namespace {

void requireFinite(double v, const std::string& where, const char* field) {
    if (!std::isfinite(v)) throw StoreError(where + ": " + field + " is not a finite number");
}

void requireAtLeast(double v, double min, const std::string& where, const char* field) {
    requireFinite(v, where, field);
    if (v < min)
        throw StoreError(where + ": " + field + " is " + std::to_string(v) +
                         ", must be >= " + std::to_string(min));
}

}  // namespace

void validateName(const std::string& name, const std::string& what) {
    if (name.empty()) throw StoreError(what + " is empty");
    if (name.size() > kMaxNameLength)
        throw StoreError(what + " '" + name.substr(0, kMaxNameLength) + "...' is " +
                         std::to_string(name.size()) + " characters long, at most " +
                         std::to_string(kMaxNameLength) + " allowed");
    for (std::size_t i = 0; i < name.size(); ++i) {
        const auto c = static_cast<unsigned char>(name[i]);
        if (c < 0x20 || c > 0x7E) {
            char code[8];
            std::snprintf(code, sizeof code, "0x%02X", c);
            throw StoreError(what + " has a non-printable character " + code + " at position " +
                             std::to_string(i + 1) + " (printable ASCII only)");
        }
    }
    if (name.front() == ' ' || name.back() == ' ')
        throw StoreError(what + " '" + name + "' begins or ends with a blank");
}

void validateGrip(const Grip& grip, const std::string& where) {
    requireFinite(grip.gs.x_off, where, "x_off");
    requireFinite(grip.gs.y_off, where, "y_off");
    requireFinite(grip.gs.rz_off, where, "rz_off");
    requireFinite(grip.gs.z_off, where, "z_off");
    requireFinite(grip.gs.teach_model_angle_deg, where, "teach_model_angle_deg");
    requireAtLeast(grip.opening_mm, 0, where, "opening_mm");
    requireAtLeast(grip.safety_margin_mm, 0, where, "safety_margin_mm");
    // Only 2-finger parallel grippers: the fingerprint, the servo and the run read two fingers.
    if (grip.fingers.empty())
        throw StoreError(where + ": has no fingers (a parallel gripper has 2)");
    if (grip.fingers.size() != 2)
        throw StoreError(where + ": has " + std::to_string(grip.fingers.size()) +
                         " fingers (a parallel gripper has 2)");
    for (std::size_t i = 0; i < grip.fingers.size(); ++i) {
        const std::string f = where + " finger " + std::to_string(i + 1);
        const FingerShape& s = grip.fingers[i];
        requireFinite(s.width_mm, f, "width_mm");
        requireFinite(s.height_mm, f, "height_mm");
        if (s.width_mm <= 0 || s.height_mm <= 0)
            throw StoreError(f + ": width_mm " + std::to_string(s.width_mm) + " and height_mm " +
                             std::to_string(s.height_mm) + " must both be > 0");
    }
    if (!grip.pt_rob.isometry().matrix().allFinite())
        throw StoreError(where + ": pt_rob is not finite");
}

}  // namespace visguide
