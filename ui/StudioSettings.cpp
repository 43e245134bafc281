#include "StudioSettings.h"

#include <QSettings>

namespace visguide::ui {

namespace {
const char* const kJogStep = "teachBox/jogStep";
const char* const kParts = "conveyor/parts";
const char* const kSeed = "conveyor/seed";
const char* const kBelt = "conveyor/beltSpeed";
const char* const kTouching = "conveyor/touchingShare";
const char* const kClearGrip = "conveyor/clearGripTest";
const char* const kServo = "conveyor/servo";
const char* const kCalibError = "conveyor/calibrationError";
const char* const kPace = "conveyor/pace";

// A stored number, or the default when it is missing or not a number.
double number(const QSettings& s, const char* key, double fallback) {
    bool ok = false;
    const double v = s.value(key, fallback).toDouble(&ok);
    return ok ? v : fallback;
}
}  // namespace

double StudioSettings::jogStep(const QSettings& s, const QVector<double>& offered,
                               double fallback) {
    const double v = number(s, kJogStep, fallback);
    for (double o : offered)
        if (qFuzzyCompare(o, v)) return o;
    return fallback;
}

void StudioSettings::setJogStep(QSettings& s, double step) { s.setValue(kJogStep, step); }

ConveyorRunRequest StudioSettings::conveyorRequest(const QSettings& s,
                                                   const QVector<double>& offered_paces) {
    const ConveyorRunRequest d;
    // Each field alone, so that one bad value does not cost the others.
    auto field = [&d](auto set) {
        ConveyorRunRequest r = d;
        set(r);
        return r.problem().isEmpty();
    };
    ConveyorRunRequest r;
    const double parts = number(s, kParts, d.parts);
    if (parts == int(parts) && field([&](ConveyorRunRequest& x) { x.parts = int(parts); }))
        r.parts = int(parts);
    const double seed = number(s, kSeed, d.seed);
    if (seed >= 0 && seed <= 1e9 && seed == double(unsigned(seed))) r.seed = unsigned(seed);
    const double belt = number(s, kBelt, d.belt_speed_mm_s);
    if (field([&](ConveyorRunRequest& x) { x.belt_speed_mm_s = belt; })) r.belt_speed_mm_s = belt;
    const double touching = number(s, kTouching, d.touching_share);
    if (field([&](ConveyorRunRequest& x) { x.touching_share = touching; }))
        r.touching_share = touching;
    r.clear_grip_test = s.value(kClearGrip, d.clear_grip_test).toBool();
    const int servo = s.value(kServo, int(d.servo)).toInt();
    if (servo == int(ServoStructure::EndpointOpenLoop) ||
        servo == int(ServoStructure::EndpointClosedLoop))
        r.servo = ServoStructure(servo);
    const double error = number(s, kCalibError, d.calib_error_mm);
    if (field([&](ConveyorRunRequest& x) { x.calib_error_mm = error; })) r.calib_error_mm = error;
    const double pace = number(s, kPace, d.pace);
    for (double p : offered_paces)
        if (p == pace) r.pace = p;
    return r;
}

void StudioSettings::setConveyorRequest(QSettings& s, const ConveyorRunRequest& r) {
    s.setValue(kParts, r.parts);
    s.setValue(kSeed, r.seed);
    s.setValue(kBelt, r.belt_speed_mm_s);
    s.setValue(kTouching, r.touching_share);
    s.setValue(kClearGrip, r.clear_grip_test);
    s.setValue(kServo, int(r.servo));
    s.setValue(kCalibError, r.calib_error_mm);
    s.setValue(kPace, r.pace);
}

}  // namespace visguide::ui
