// The cell's ground-truth geometry: finger collisions from the scene, the arrival stream, and
// the tracker's prediction and association.
#include <QtTest>
#include <cmath>
#include <random>

#include "cell/Conveyor.h"
#include "cell/FingerCollisionCheck.h"
#include "cell/PartArrivalGenerator.h"
#include "cell/PartTracker.h"
#include "cell/PolygonGeometry.h"
#include "scene/PartLibrary.h"

using namespace visguide;

namespace {
std::shared_ptr<const PartShape> square(double side) {
    auto s = std::make_shared<PartShape>();
    s->name = "SQ";
    const double h = side / 2;
    s->outline = {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
    s->thickness_mm = 3.5;
    return s;
}

SceneFinger finger(double x, double y, double angle_deg, double bottom_z) {
    SceneFinger f;
    f.centre_base = {x, y};
    f.angle_deg = angle_deg;
    f.width_mm = 4;    // along the closing direction
    f.height_mm = 10;  // across it
    f.bottom_z = bottom_z;
    return f;
}
}  // namespace

class CellGeometryTest : public QObject {
    Q_OBJECT
  private slots:
    void polygonDistance_data() {
        QTest::addColumn<double>("dx");
        QTest::addColumn<double>("expected");
        QTest::newRow("apart 5 mm") << 15.0 << 5.0;
        QTest::newRow("apart 0.1 mm") << 10.1 << 0.1;
        QTest::newRow("touching") << 10.0 << 0.0;
        QTest::newRow("overlapping") << 9.0 << 0.0;
        QTest::newRow("inside") << 0.0 << 0.0;
    }
    void polygonDistance() {
        QFETCH(double, dx);
        QFETCH(double, expected);
        const Polygon2d a = polygon::rectangle({0, 0}, 0, 10, 10);
        const Polygon2d b = polygon::rectangle({dx, 0}, 0, dx == 0 ? 4 : 10, 10);
        QVERIFY(std::abs(polygon::distance(a, b) - expected) < 1e-9);
        QCOMPARE(polygon::intersects(a, b), expected == 0.0);
    }

    // closerThan (which compares only the edges near the other polygon's bounds) agrees with the
    // exact distance for placed sample outlines at random poses, near contact included.
    void closerThan_agreesWithTheDistance() {
        std::mt19937 rng(17);
        std::uniform_real_distribution<double> unit(0, 1);
        const char* names[] = {"LIG", "TE", "COIN", "LA"};
        int closer = 0, checked = 0;
        for (int trial = 0; trial < 400; ++trial) {
            const auto sa = samplePart(names[trial % 4]), sb = samplePart(names[(trial / 4) % 4]);
            const Polygon2d a = polygon::placed(sa->outline, {0, 0, 360 * unit(rng)});
            const double r = 45 * unit(rng), phi = 2 * M_PI * unit(rng);
            const Polygon2d b = polygon::placed(
                sb->outline, {r * std::cos(phi), r * std::sin(phi), 360 * unit(rng)});
            const double d = polygon::distance(a, b);
            for (double gap : {0.005, 0.5, 3.0}) {
                if (std::abs(d - gap) < 1e-9) continue;  // on the edge of the test: either answer
                QCOMPARE(polygon::closerThan(a, b, gap), d < gap);
                closer += d < gap;
                ++checked;
            }
        }
        QVERIFY2(closer > checked / 10 && closer < checked * 9 / 10,
                 qPrintable(QString("%1 of %2 closer").arg(closer).arg(checked)));
    }

    void collision_fingerOverNeighbour_isCollision_data() {
        QTest::addColumn<double>("finger_x");
        QTest::addColumn<double>("bottom_z");
        QTest::addColumn<bool>("collides");
        // Neighbour square of 20 mm centred at x = 30: its left edge at x = 20.
        QTest::newRow("finger 0.1 mm into the neighbour") << 18.1 << 2.0 << true;
        QTest::newRow("finger edge on the neighbour's edge") << 18.0 << 2.0 << true;
        QTest::newRow("finger 0.1 mm short of it") << 17.9 << 2.0 << false;
        QTest::newRow("over it but above its top face") << 25.0 << 3.6 << false;
        QTest::newRow("over it, tip just below the top") << 25.0 << 3.4 << true;
    }
    void collision_fingerOverNeighbour_isCollision() {
        QFETCH(double, finger_x);
        QFETCH(double, bottom_z);
        QFETCH(bool, collides);
        Scene scene;
        const int grasped = scene.addPart(square(20), {0, 0, 0});
        const int neighbour = scene.addPart(square(20), {30, 0, 0});
        // Finger rectangle: 10 mm along base y (its heading 90 deg), 4 mm along x.
        const std::vector<SceneFinger> fingers{finger(-12, 0, 90, bottom_z),
                                               finger(finger_x, 0, 90, bottom_z)};
        const CollisionReport r = FingerCollisionCheck::check(scene, grasped, fingers);
        QCOMPARE(r.collided(), collides);
        if (collides) {
            QCOMPARE(r.contacts.size(), size_t(1));
            QCOMPARE(r.contacts[0].finger, 1);
            QCOMPARE(r.contacts[0].part_id, neighbour);
        } else if (bottom_z < 3.5) {
            QVERIFY(std::abs(r.min_clearance_mm - (20 - (finger_x + 2))) < 1e-9);
        }
    }

    void collision_graspedPartItself_isNotCollision() {
        Scene scene;
        const int grasped = scene.addPart(square(20), {0, 0, 0});
        const std::vector<SceneFinger> fingers{finger(-9, 0, 90, 1), finger(9, 0, 90, 1)};
        QVERIFY(!FingerCollisionCheck::check(scene, grasped, fingers).collided());
        QVERIFY(FingerCollisionCheck::check(scene, -1, fingers).collided());
    }

    void collision_fingerInsideHole_isNotCollision() {
        Scene scene;
        auto plate = std::make_shared<PartShape>(*square(40));
        plate->holes = {{{-8, -8}, {-8, 8}, {8, 8}, {8, -8}}};  // clockwise
        scene.addPart(plate, {0, 0, 0});
        const std::vector<SceneFinger> inside{finger(0, 0, 90, 1)};
        QVERIFY(!FingerCollisionCheck::check(scene, 0, inside).collided());
        const std::vector<SceneFinger> across{finger(7, 0, 90, 1)};  // x from 5 to 9
        QVERIFY(FingerCollisionCheck::check(scene, 0, across).collided());
    }

    void arrivals_areSeededAndNeverOverlap() {
        Conveyor conveyor({100, {0, 1}, 20});
        ArrivalConfig cfg;
        cfg.class_mix = {{"COIN", 1}, {"TE", 1}, {"LIG", 1}};
        cfg.touching_share = 0.3;
        cfg.seed = 7;
        std::map<std::string, std::shared_ptr<const PartShape>> shapes;
        for (const auto& n : {"COIN", "TE", "LIG"}) shapes[n] = samplePart(n);
        PartArrivalGenerator gen(cfg, conveyor, shapes);
        const auto a = gen.generate(200);
        const auto b = gen.generate(200);
        QCOMPARE(a.size(), size_t(200));
        int touching = 0;
        for (size_t i = 0; i < a.size(); ++i) {
            QCOMPARE(a[i].class_name, b[i].class_name);
            QCOMPARE(a[i].pose_at_zero.x, b[i].pose_at_zero.x);
            if (a[i].touching_neighbour) {
                ++touching;
                QVERIFY2(a[i].neighbour_gap_mm <= cfg.touching_gap_max_mm + 1e-6,
                         qPrintable(QString::number(a[i].neighbour_gap_mm)));
            }
        }
        // Share 0.3 of 199 candidates; placement may fail at the belt edge now and then.
        QVERIFY2(touching > 40 && touching < 80, qPrintable(QString::number(touching)));
        for (size_t i = 0; i < a.size(); ++i) {
            const auto oi = polygon::placed(shapes[a[i].class_name]->outline, a[i].pose_at_zero);
            for (size_t j = i + 1; j < std::min(a.size(), i + 15); ++j) {
                const auto oj =
                    polygon::placed(shapes[a[j].class_name]->outline, a[j].pose_at_zero);
                QVERIFY2(polygon::distance(oi, oj) > 1e-3,
                         qPrintable(QString("parts %1 and %2 overlap").arg(i + 1).arg(j + 1)));
            }
        }
        ArrivalConfig bad = cfg;
        bad.touching_share = 1.5;
        QVERIFY_EXCEPTION_THROWN(PartArrivalGenerator(bad, conveyor, shapes),
                                 std::invalid_argument);
    }

    void tracker_predictsWithTheBelt_andAssociatesSightings() {
        const Eigen::Vector2d dir_vis(0, -1);  // a belt along base +y seen in a mirrored vis
        PartTracker tracker(dir_vis, 5.0);
        Sighting s1{"TE", Location::trans(100, 200, 0, 30), 1000.0, 1, true};
        const int id = tracker.update(s1);
        // 128 mm of travel later the part sits 128 mm further along the belt, turned the same.
        const Location predicted = tracker.predict(id, 1128.0);
        QVERIFY(predicted.isApprox(Location::trans(100, 72, 0, 30), 1e-9, 1e-9));
        // The next image sees it there, with 0.8 mm of location noise: the same part.
        Sighting s2{"TE", Location::trans(100.6, 72.8, 0, 31), 1128.0, 2, true};
        QCOMPARE(tracker.update(s2), id);
        QCOMPARE(tracker.find(id)->sightings, 2);
        QVERIFY(std::abs(tracker.find(id)->max_residual_mm - 1.0) < 1e-9);
        // Another class at the same place, or the same class 6 mm off, are other parts.
        Sighting other_class{"LIG", Location::trans(100, -56, 0, 30), 1256.0, 3, true};
        QVERIFY(tracker.update(other_class) != id);
        Sighting far{"TE", Location::trans(106.5, -55.4, 0, 30), 1256.0, 3, true};
        QVERIFY(tracker.update(far) != id);
        QCOMPARE(tracker.tracks().size(), size_t(3));
        // A fix cut by the image border does not replace one wholly in view.
        Sighting cut{"TE", Location::trans(101, -55.4, 0, 30), 1256.0, 4, false};
        QCOMPARE(tracker.update(cut), id);
        QCOMPARE(tracker.find(id)->travel_mm, 1128.0);
    }
};

QTEST_GUILESS_MAIN(CellGeometryTest)
#include "CellGeometryTest.moc"
