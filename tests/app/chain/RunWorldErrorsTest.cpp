// `visguide run --camera-error / --focal-error / --robot-error` (issue 11): the world moved away
// from what the controller believes reaches the report (the settings echo the errors, EOL's grasp
// error follows a moved camera), and a bad value is one line, exit 2.
#include "CliRunner.h"

class RunWorldErrorsTest : public QObject {
    Q_OBJECT

  private slots:
    void movedCamera_reachesEolsGrasp_andTheSettings() {
        const QStringList base{"run", "--parts", "6", "--seed", "3", "--json"};
        CliRun exact, moved;
        VG_OK(exact, base);
        const QStringList with_errors =
            base + QStringList{"--camera-error", "2,0,0,0,0,0", "--focal-error", "0.5",
                               "--robot-error",  "0,0.5,0,0"};
        VG_OK(moved, with_errors);
        const nlohmann::json a = nlohmann::json::parse(exact.out.toStdString());
        const nlohmann::json b = nlohmann::json::parse(moved.out.toStdString());
        QCOMPARE(a.at("settings").at("camera_error"), nlohmann::json({0, 0, 0, 0, 0, 0}));
        QCOMPARE(b.at("settings").at("camera_error"), nlohmann::json({2, 0, 0, 0, 0, 0}));
        QCOMPARE(b.at("settings").at("focal_error_percent").get<double>(), 0.5);
        QCOMPARE(b.at("settings").at("robot_error"), nlohmann::json({0, 0.5, 0, 0}));
        const double ea = a.at("grasp_error_mm").at("mean").get<double>();
        const double eb = b.at("grasp_error_mm").at("mean").get<double>();
        QVERIFY2(ea < 0.1, qPrintable(QString::number(ea)));
        // 2 mm of camera, 0.5 mm of link, a 0.5% zoom: about 2 mm, never the exact cell's 0.03.
        QVERIFY2(eb > 1.5 && eb < 3.0, qPrintable(QString::number(eb)));
    }

    void badWorldErrors_areOneLineExit2() {
        const QList<QStringList> rows{{"--camera-error", "1,2"},
                                      {"--camera-error", "0,0,0,20,0,0"},
                                      {"--camera-error", "60,0,0,0,0,0"},
                                      {"--camera-error", "nan,0,0,0,0,0"},
                                      {"--focal-error", "30"},
                                      {"--robot-error", "a,b,c,d"},
                                      {"--robot-error", "0,0,9,0"}};
        for (const QStringList& row : rows) {
            const CliRun r = vg(QStringList{"run", "--parts", "2"} + row);
            QCOMPARE(r.code, 2);
            QCOMPARE(r.errLines(), 1);
            QVERIFY2(r.errLine().contains(row[0]), qPrintable(r.errLine()));
            QVERIFY(r.out.isEmpty());
        }
    }
};

QTEST_GUILESS_MAIN(RunWorldErrorsTest)
#include "RunWorldErrorsTest.moc"
