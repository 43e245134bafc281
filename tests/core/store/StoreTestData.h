#pragma once
// Sample grips and classes for the store tests: every field set to a distinct, non-round value
// so that a swapped or dropped column shows.
#include <QByteArray>
#include <QFile>
#include <QString>
#include <cmath>
#include <string>
#include <vector>

#include "grasp/Grip.h"
#include "store/PartClassRecord.h"

namespace storetest {

inline visguide::Grip makeGrip(int i) {
    visguide::Grip g;
    g.gs.x_off = 1.25 + i;
    g.gs.y_off = -2.5 - 0.1 * i;
    g.gs.rz_off = -77.84 + i;
    g.gs.z_off = 12.0 + 0.001 * i;
    g.gs.teach_model_angle_deg = 33.3 - i;
    g.opening_mm = 20.5 + i;
    g.fingers = {{4.0 + 0.1 * i, 9.0}, {4.5, 9.5 + 0.01 * i}};
    g.safety_margin_mm = i % 2 ? 2.5 : 0.0;
    g.viewing = i % 2 ? visguide::FingerViewing::OutsideIsClear
                      : visguide::FingerViewing::OutsideIsNotClear;
    g.pt_rob = visguide::Location::trans(400.5 + i, -120.25, 35.0 + i, 0, 180, -60.5 + i);
    g.note = "grip " + std::to_string(i) + " \"quoted\" \xC3\xA9";
    return g;
}

inline visguide::PartClassRecord makeClass(const std::string& name, int grips, int seed = 0) {
    visguide::PartClassRecord r;
    r.name = name;
    r.model_json = "{\"kind\":\"shape\",\"points\":[[1.5,2.25],[3," + std::to_string(seed) +
                   "]],\"symmetry_deg\":180}";
    r.notes = "class " + name;
    for (int i = 0; i < grips; ++i) r.grips.push_back(makeGrip(i + seed));
    return r;
}

inline bool sameGrip(const visguide::Grip& a, const visguide::Grip& b) {
    if (a.fingers.size() != b.fingers.size()) return false;
    for (std::size_t i = 0; i < a.fingers.size(); ++i)
        if (a.fingers[i].width_mm != b.fingers[i].width_mm ||
            a.fingers[i].height_mm != b.fingers[i].height_mm)
            return false;
    return a.gs.x_off == b.gs.x_off && a.gs.y_off == b.gs.y_off && a.gs.rz_off == b.gs.rz_off &&
           a.gs.z_off == b.gs.z_off && a.gs.teach_model_angle_deg == b.gs.teach_model_angle_deg &&
           a.opening_mm == b.opening_mm && a.safety_margin_mm == b.safety_margin_mm &&
           a.viewing == b.viewing && a.note == b.note && a.pt_rob.isApprox(b.pt_rob, 1e-9, 1e-9);
}

inline bool sameGrips(const std::vector<visguide::Grip>& a, const std::vector<visguide::Grip>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (!sameGrip(a[i], b[i])) return false;
    return true;
}

inline QByteArray readAll(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return {};
    return f.readAll();
}

inline void writeAll(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate))
        qFatal("cannot write %s", qPrintable(path));
    f.write(bytes);
}

}  // namespace storetest

// Checks that `expr` throws StoreError whose message contains `fragment`.
#define VERIFY_STORE_ERROR(expr, fragment)                                                 \
    do {                                                                                   \
        try {                                                                              \
            expr;                                                                          \
            QFAIL("no StoreError from: " #expr);                                           \
        } catch (const visguide::StoreError& e) {                                          \
            QVERIFY2(std::string(e.what()).find(fragment) != std::string::npos, e.what()); \
        }                                                                                  \
    } while (0)
