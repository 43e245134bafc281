// `visguide run --cell FILE` (issue 11): the built-in sample cell is samples/cell/cell.json, so a
// run on that file gives the run without --cell, figure for figure; a bad cell file is exit 2
// with one line naming the file and the field.
#include "CliRunner.h"

class RunCellFileTest : public QObject {
    Q_OBJECT

  private slots:
    void runOnTheSampleCellFile_isTheDefaultRun() {
        const QStringList base{"run", "--parts", "6", "--seed", "3", "--touching", "0.4", "--json"};
        CliRun a, b;
        VG_OK(a, base);
        const QStringList with_cell = base + QStringList{"--cell", samplesCell() + "/cell.json"};
        VG_OK(b, with_cell);
        const nlohmann::json ja = nlohmann::json::parse(a.out.toStdString());
        const nlohmann::json jb = nlohmann::json::parse(b.out.toStdString());
        for (const char* key : {"parts", "parts_seen", "picked", "skipped_no_clear_grip", "missed",
                                "collisions", "grasp_failed", "not_seen", "false_tracks", "images",
                                "grasp_error_mm", "cycle_time_s", "settings", "models"})
            QVERIFY2(ja.at(key) == jb.at(key), key);
        QCOMPARE(ja.at("settings").at("belt_speed_mm_s").get<double>(), 100.0);  // belt.speed_mm_s
    }

    void runOnABadCellFile_isOneLineExit2() {
        QTemporaryDir dir;
        nlohmann::json doc = readJsonFile(samplesCell() + "/cell.json");
        doc["gripper"].erase("finger_height_mm");
        const QString path = dir.filePath("cell.json");
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QByteArray::fromStdString(doc.dump(2)));
        f.close();
        const QStringList args{"run", "--parts", "3", "--cell", path};
        const CliRun r = vg(args);
        QCOMPARE(r.code, 2);
        QCOMPARE(r.errLines(), 1);
        QVERIFY2(r.errLine().contains(path) && r.errLine().contains("gripper.finger_height_mm"),
                 qPrintable(r.errLine()));
        QVERIFY(r.out.isEmpty());
    }
};

QTEST_GUILESS_MAIN(RunCellFileTest)
#include "RunCellFileTest.moc"
