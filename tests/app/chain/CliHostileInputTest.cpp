// Hostile input through the real command line (issue 12): crafted recognition models and grips
// in import files and in databases, nesting bombs, /dev/zero and oversized inputs, absurd sizes,
// outputs aimed at inputs, stray arguments and a held lock. Every case must exit 2 with ONE
// line on stderr, within the time limit (no crash, no hang), leave every file of the working
// folder byte-identical (sha256) and create none. The inputs are generated here from a class
// the sample database exports, so they are what a hostile user could make in a minute.
#include <sqlite3.h>
#include <unistd.h>

#include <QCryptographicHash>
#include <QDirIterator>
#include <QFile>
#include <QMap>
#include <functional>

#include "CliRunner.h"

using nlohmann::json;

namespace {

QMap<QString, QByteArray> snapshot(const QString& dir) {
    QMap<QString, QByteArray> files;
    QDirIterator it(dir, QDir::Files | QDir::Hidden | QDir::System, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString path = it.next();
        QFile f(path);
        if (!f.open(QIODevice::ReadOnly)) continue;
        files[path] = QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256);
    }
    return files;
}

void writeFile(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate))
        qFatal("cannot write %s", qPrintable(path));
    f.write(bytes);
}

void rawSql(const QString& path, const QString& sql) {
    sqlite3* db = nullptr;
    if (sqlite3_open_v2(qPrintable(path), &db, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK)
        qFatal("cannot open %s", qPrintable(path));
    char* err = nullptr;
    if (sqlite3_exec(db, sql.toUtf8().constData(), nullptr, nullptr, &err) != SQLITE_OK)
        qFatal("%s: %s", qPrintable(sql), err);
    sqlite3_close(db);
}

QString sqlQuote(const std::string& text) {
    return "'" + QString::fromStdString(text).replace("'", "''") + "'";
}

}  // namespace

class CliHostileInputTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    json lig_;  // the LIG class as `models export` writes it

    QString p(const QString& name) const { return dir_.filePath(name); }

    // An import file: the exported LIG with one edit.
    void importFile(const QString& name, const std::function<void(json&)>& edit) {
        json doc = lig_;
        edit(doc);
        writeFile(p(name), QByteArray::fromStdString(doc.dump()));
    }

    // A copy of the sample database with LIG's model or a grip row changed behind its back.
    void database(const QString& name, const QString& sql) {
        QFile::copy(samplesCell() + "/models.db", p(name));
        QFile::setPermissions(p(name), QFileDevice::ReadOwner | QFileDevice::WriteOwner);
        rawSql(p(name), sql);
    }
    void databaseWithModel(const QString& name, const std::function<void(json&)>& edit) {
        json model = lig_["model"];
        edit(model);
        database(name, "UPDATE classes SET model_json = " + sqlQuote(model.dump()) +
                           " WHERE name = 'LIG'");
    }

  private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        CliRun r;
        QStringList a{"calibrate", "--pairs", samplesCell() + "/calib_pairs.csv", "--out",
                      p("cal.yml")};
        VG_OK(r, a);
        a = QStringList{"render", "--scene", samplesCell() + "/train_LIG.json", "--out",
                        p("lig.png")};
        VG_OK(r, a);
        QVERIFY(QFile::copy(samplesCell() + "/models.db", p("db.db")));
        QFile::setPermissions(p("db.db"), QFileDevice::ReadOwner | QFileDevice::WriteOwner);
        a = QStringList{"models", "export", "LIG", p("lig.json"), "--db", p("db.db")};
        VG_OK(r, a);
        lig_ = readJsonFile(p("lig.json"));
        QVERIFY(lig_.is_object());
        const double radius = lig_["model"]["radius_px"].get<double>();

        // Crafted recognition models (the crashes and hangs of the issue).
        auto model = [&](const QString& name, const std::function<void(json&)>& edit) {
            importFile(name, [&](json& d) { edit(d["model"]); });
        };
        auto push2 = [](const char* key, double x, double y) {
            return [=](json& m) {
                m[key].push_back(x);
                m[key].push_back(y);
            };
        };
        model("m-interior-outside.json", push2("interior", 0, 1.5 * radius));
        model("m-interior-far.json", push2("interior", 5000, 5000));
        model("m-interior-fltmax.json",
              push2("interior", 3.4028234663852886e38, 3.4028234663852886e38));
        model("m-interior-beyond-float.json", push2("interior", 1e39, 0));
        model("m-holes-outside.json", push2("holes", -4000, 0));
        model("m-radius-1.json", [](json& m) { m["radius_px"] = 1; });
        model("m-radius-half.json", [](json& m) { m["radius_px"] = 0.5; });
        model("m-radius-negative.json", [](json& m) { m["radius_px"] = -5; });
        model("m-radius-1e5.json", [](json& m) { m["radius_px"] = 1e5; });
        model("m-radius-1e30.json", [](json& m) { m["radius_px"] = 1e30; });
        model("m-levels-40.json", [](json& m) {
            const json l = m["levels"][0];
            m["levels"] = json::array();
            for (int i = 0; i < 40; ++i) m["levels"].push_back(l);
        });
        model("m-levels-abc.json", [](json& m) { m["levels"] = "abc"; });
        model("m-empty.json", [](json& m) { m = json::object(); });
        model("m-symmetry-text.json", [](json& m) { m["symmetry_order"] = "2"; });
        // Grips.
        auto grip = [&](const QString& name, const std::function<void(json&)>& edit) {
            importFile(name, [&](json& d) { edit(d["grips"][0]); });
        };
        grip("g-no-fingers.json", [](json& g) { g["fingers"] = json::array(); });
        grip("g-one-finger.json", [](json& g) { g["fingers"].erase(1); });
        grip("g-three-fingers.json", [](json& g) { g["fingers"].push_back(g["fingers"][0]); });
        grip("g-negative-opening.json", [](json& g) { g["opening_mm"] = -3; });
        grip("g-null-x-off.json", [](json& g) { g["x_off"] = nullptr; });
        grip("g-x-off-text.json", [](json& g) { g["x_off"] = "1.5"; });
        writeFile(p("nested.json"), QByteArray(100000, '[') + QByteArray(100000, ']'));

        // Databases changed behind VisGuide's back.
        databaseWithModel("db-model-outside.db", push2("interior", 0, 1.5 * radius));
        databaseWithModel("db-model-radius-1e30.db", [](json& m) { m["radius_px"] = 1e30; });
        databaseWithModel("db-model-levels-40.db", [](json& m) {
            const json l = m["levels"][0];
            for (int i = 0; i < 36; ++i) m["levels"].push_back(l);
        });
        database("db-grip-text.db", "UPDATE grips SET x_off = 'abc' WHERE position = 1");
        database("db-grip-no-fingers.db", "UPDATE grips SET fingers = '[]' WHERE position = 1");
        database(
            "db-grip-one-finger.db",
            "UPDATE grips SET fingers = '[{\"width_mm\":4,\"height_mm\":8}]' WHERE position = 2");

        // Scenes, calibrations, pairs.
        writeFile(p("nested-scene.json"),
                  "{\"parts\": " + QByteArray(100000, '[') + QByteArray(100000, ']') + "}");
        writeFile(p("huge-camera.json"),
                  "{\"camera\": {\"width\": 20000, \"height\": 20000}, \"parts\": []}");
        QFile::copy(samplesCell() + "/train_LIG.json", p("scene.json"));
        QFile cal(p("cal.yml"));
        QVERIFY(cal.open(QIODevice::ReadOnly));
        QString yml = QString::fromUtf8(cal.readAll());
        writeFile(p("cal-20k.yml"),
                  yml.replace(QRegularExpression("image_width: \\d+"), "image_width: 20000")
                      .replace(QRegularExpression("image_height: \\d+"), "image_height: 20000")
                      .toUtf8());
        writeFile(p("nested-flow.yml"),
                  "%YAML:1.0\n---\na: " + QByteArray(200000, '[') + QByteArray(200000, ']') + "\n");
        writeFile(p("nested-dash.yml"),
                  "%YAML:1.0\n---\na:\n  " + QByteArray("- ").repeated(20000) + "1\n");
        QByteArray block = "%YAML:1.0\n---\n";
        for (int i = 0; i < 3000; ++i) block += QByteArray(i, ' ') + "k:\n";
        writeFile(p("nested-block.yml"), block);
        QByteArray pairs = "u,v,x,y\n";
        for (int i = 0; i < 100001; ++i)
            pairs += QByteArray::number(i % 1280) + "," + QByteArray::number(i / 1280) + "," +
                     QByteArray::number(300 + 0.25 * (i % 1280)) + "," +
                     QByteArray::number(0.25 * (i / 1280)) + "\n";
        writeFile(p("pairs-100001.csv"), pairs);
        a = QStringList{"calibrate", "--pairs",        samplesCell() + "/calib_pairs.csv",
                        "--out",     p("cal-2x2.yml"), "--image-size",
                        "2,2"};
        VG_OK(r, a);
        writeFile(p("2x2.pgm"), QByteArray("P5\n2 2\n255\n") + QByteArray(4, char(100)));
        QDir(dir_.path()).mkdir("folder");
        QFile::link(p("db.db"), p("db-link.db"));
        QVERIFY(::link(qPrintable(p("db.db")), qPrintable(p("db-hard.db"))) == 0);
    }

    void hostileInput_exits2OneLineChangesNothing_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("expected");  // a piece of the error line
        const auto cmd = [](const QString& s) { return s.split(' ', Qt::SkipEmptyParts); };
        const QString db = p("db.db"), cal = p("cal.yml"), img = p("lig.png");
        const auto import = [&](const QString& file) {
            return cmd(QString("models import %1 --db %2").arg(p(file), p("new.db")));
        };
        const auto replace = [&](const QString& file) {
            return cmd(QString("models import %1 --db %2 --replace --as LIG").arg(p(file), db));
        };
        // 1. Crafted models and grips on import: refused whole, no database created.
        QTest::newRow("import: interior sample outside the radius")
            << import("m-interior-outside.json") << "lies outside the model radius";
        QTest::newRow("import: interior sample far out")
            << import("m-interior-far.json") << "\"interior\"";
        QTest::newRow("import: interior sample at FLT_MAX")
            << import("m-interior-fltmax.json") << "not a finite number";
        QTest::newRow("import: interior sample beyond float")
            << import("m-interior-beyond-float.json") << "not a finite number";
        QTest::newRow("import: hole sample outside")
            << import("m-holes-outside.json") << "\"holes\"";
        QTest::newRow("import: radius 1 px")
            << import("m-radius-1.json") << "\"radius_px\" = 1 is out of range";
        QTest::newRow("import: radius 0.5 px") << import("m-radius-half.json") << "\"radius_px\"";
        QTest::newRow("import: negative radius")
            << import("m-radius-negative.json") << "\"radius_px\" = -5";
        QTest::newRow("import: radius 1e5")
            << import("m-radius-1e5.json") << "\"radius_px\" = 100000";
        QTest::newRow("import: radius 1e30")
            << import("m-radius-1e30.json") << "\"radius_px\" = 1e+30";
        QTest::newRow("import: 40 pyramid levels")
            << import("m-levels-40.json") << "40 pyramid levels";
        QTest::newRow("import: levels abc")
            << import("m-levels-abc.json") << "\"levels\" is not an array";
        QTest::newRow("import: model {}") << import("m-empty.json") << "missing field \"format\"";
        QTest::newRow("import: symmetry as text")
            << import("m-symmetry-text.json") << "\"symmetry_order\"";
        QTest::newRow("import: grip without fingers")
            << import("g-no-fingers.json") << "has no fingers";
        QTest::newRow("import: grip with 1 finger")
            << import("g-one-finger.json") << "has 1 fingers";
        QTest::newRow("import: grip with 3 fingers")
            << import("g-three-fingers.json") << "has 3 fingers";
        QTest::newRow("import: negative opening")
            << import("g-negative-opening.json") << "opening_mm is -3";
        QTest::newRow("import: null x_off")
            << import("g-null-x-off.json") << "x_off is not a number (found null)";
        QTest::newRow("import: x_off as text")
            << import("g-x-off-text.json") << "x_off is not a number (found string)";
        QTest::newRow("import: nesting bomb")
            << import("nested.json") << "nests 100000 levels deep";
        QTest::newRow("import: /dev/zero")
            << cmd("models import /dev/zero --db " + p("new.db")) << "larger than the limit";
        QTest::newRow("import --replace: bad model into a database")
            << replace("m-radius-1e30.json") << "\"radius_px\"";
        QTest::newRow("import --replace: bad grip into a database")
            << replace("g-three-fingers.json") << "has 3 fingers";
        QTest::newRow("import: the database is the import file")
            << cmd(QString("models import %1 --db %1").arg(p("lig.json"))) << "same file";
        // 2. Databases holding what no import lets in: refused by every reader, not used.
        const auto locate = [&](const QString& d, const QString& c) {
            return cmd(QString("locate --db %1 --calib %2 --image %3").arg(p(d), c, img));
        };
        QTest::newRow("locate: stored model outside its radius")
            << locate("db-model-outside.db", cal) << "class 'LIG'";
        QTest::newRow("locate: stored radius 1e30")
            << locate("db-model-radius-1e30.db", cal) << "\"radius_px\"";
        QTest::newRow("locate: stored 40 levels")
            << locate("db-model-levels-40.db", cal) << "pyramid levels";
        QTest::newRow("locate: grip value stored as text")
            << locate("db-grip-text.db", cal) << "x_off is stored as text";
        QTest::newRow("locate: grip without fingers")
            << locate("db-grip-no-fingers.db", cal) << "has no fingers";
        QTest::newRow("run: stored model outside its radius")
            << cmd("run --parts 2 --db " + p("db-model-outside.db"))
            << "lies outside the model radius";
        QTest::newRow("run: grip without fingers")
            << cmd("run --parts 2 --db " + p("db-grip-no-fingers.db")) << "has no fingers";
        QTest::newRow("run: grip with one finger")
            << cmd("run --parts 2 --db " + p("db-grip-one-finger.db")) << "has 1 fingers";
        QTest::newRow("teach-grasp: stored model outside its radius")
            << cmd(QString("teach-grasp --db %1 --name LIG --image %2 --calib %3 --here "
                           "438.6,-6.4,2.3,0,180,-77 "
                           "--opening 32 --finger-width 4 --finger-height 8")
                       .arg(p("db-model-outside.db"), img, cal))
            << "no usable recognition model";
        QTest::newRow("models show: grip stored as text")
            << cmd("models show LIG --db " + p("db-grip-text.db")) << "x_off is stored as text";
        // 3. Sizes and nesting.
        QTest::newRow("locate: calibration 20000x20000")
            << locate("db.db", p("cal-20k.yml")) << "over the limit of 100 megapixels";
        QTest::newRow("locate: calibration nested in flow")
            << locate("db.db", p("nested-flow.yml")) << "a flow sequence holds a nested '['";
        QTest::newRow("locate: calibration nested by dashes")
            << locate("db.db", p("nested-dash.yml"))
            << "is not a number, a plain word or a double-quoted string";
        QTest::newRow("locate: calibration nested by indentation")
            << locate("db.db", p("nested-block.yml")) << "levels deep";
        QTest::newRow("train: calibration 20000x20000")
            << cmd(QString("train --db %1 --name X --image %2 --calib %3")
                       .arg(p("new.db"), img, p("cal-20k.yml")))
            << "over the limit of 100 megapixels";
        QTest::newRow("render: nested scene")
            << cmd(QString("render --scene %1 --out %2").arg(p("nested-scene.json"), p("out.png")))
            << "levels deep";
        QTest::newRow("render: 20000x20000 camera")
            << cmd(QString("render --scene %1 --out %2").arg(p("huge-camera.json"), p("out.png")))
            << "over the limit";
        QTest::newRow("calibrate: pairs from /dev/zero")
            << cmd("calibrate --pairs /dev/zero --out " + p("out.yml"))
            << "larger than the limit of 64 MiB";
        QTest::newRow("calibrate: 100001 pairs")
            << cmd(QString("calibrate --pairs %1 --out %2")
                       .arg(p("pairs-100001.csv"), p("out.yml")))
            << "more than 100000 pairs";
        QTest::newRow("calibrate: image 20000x20000")
            << cmd(QString("calibrate --pairs %1 --out %2 --image-size 20000,20000")
                       .arg(samplesCell() + "/calib_pairs.csv", p("out.yml")))
            << "over the limit of 100 megapixels";
        QTest::newRow("locate: a 2x2 image and its calibration")
            << cmd(QString("locate --db %1 --calib %2 --image %3")
                       .arg(db, p("cal-2x2.yml"), p("2x2.pgm")))
            << "too small";
        // 4. Outputs aimed at inputs.
        QTest::newRow("export: onto its own database")
            << cmd(QString("models export TE %1 --db %1").arg(db)) << "is the same file as --db";
        QTest::newRow("export: onto a symbolic link to the database")
            << cmd(QString("models export TE %1 --db %2").arg(p("db-link.db"), db))
            << "is the same file as --db";
        QTest::newRow("export: onto a hard link to the database")
            << cmd(QString("models export TE %1 --db %2").arg(p("db-hard.db"), db))
            << "is the same file as --db";
        QTest::newRow("export: into a folder")
            << cmd(QString("models export TE %1 --db %2").arg(p("folder"), db)) << "is a directory";
        QTest::newRow("render: --truth is --out")
            << cmd(QString("render --scene %1 --out %2 --truth %2")
                       .arg(p("scene.json"), p("x.png")))
            << "same file";
        QTest::newRow("render: --truth is the scene")
            << cmd(QString("render --scene %1 --out %2 --truth %1")
                       .arg(p("scene.json"), p("x.png")))
            << "same file";
        QTest::newRow("render: --truth a folder")
            << cmd(QString("render --scene %1 --out %2 --truth %3")
                       .arg(p("scene.json"), p("x.png"), p("folder")))
            << "is a directory";
        // 5. Stray arguments.
        QTest::newRow("locate: stray argument")
            << locate("db.db", cal) + QStringList{"extra"} << "unexpected argument 'extra'";
        QTest::newRow("render: stray argument")
            << cmd(QString("render --scene %1 --out %2 stray").arg(p("scene.json"), p("x.png")))
            << "unexpected argument 'stray'";
        QTest::newRow("calibrate: stray argument")
            << cmd(QString("calibrate --pairs %1 --out %2 more")
                       .arg(samplesCell() + "/calib_pairs.csv", p("out.yml")))
            << "unexpected argument 'more'";
        QTest::newRow("train: stray argument")
            << cmd(QString("train --db %1 --name X --image %2 --calib %3 x")
                       .arg(p("new.db"), img, cal))
            << "unexpected argument 'x'";
        QTest::newRow("run: stray argument")
            << cmd("run --parts 2 fast") << "unexpected argument 'fast'";
        QTest::newRow("models list: stray argument")
            << cmd("models list extra --db " + db) << "usage";
    }

    void hostileInput_exits2OneLineChangesNothing() {
        QFETCH(QStringList, args);
        QFETCH(QString, expected);
        const auto before = snapshot(dir_.path());
        const CliRun r = runProgram(QStringLiteral(VISGUIDE_CLI), args, 60000);
        QVERIFY2(r.code == 2, qPrintable(describe(r, args)));
        QVERIFY2(r.errLines() == 1, qPrintable(describe(r, args)));
        QVERIFY2(r.errLine().contains(expected), qPrintable(describe(r, args)));
        const auto after = snapshot(dir_.path());
        QVERIFY2(after.keys() == before.keys(),
                 qPrintable("files changed: " + QStringList(after.keys()).join(' ')));
        for (auto it = before.begin(); it != before.end(); ++it)
            QVERIFY2(after.value(it.key()) == it.value(), qPrintable(it.key() + " was modified"));
    }

    void lockHeld_isReportedLockedNotDamaged_issue12() {
        // The snapshot is taken before the lock: closing any descriptor of the file in this
        // process would drop the lock (POSIX record locks are per process).
        const auto before = snapshot(dir_.path());
        sqlite3* holder = nullptr;
        QCOMPARE(sqlite3_open_v2(qPrintable(p("db.db")), &holder, SQLITE_OPEN_READWRITE, nullptr),
                 SQLITE_OK);
        QCOMPARE(sqlite3_exec(holder, "BEGIN EXCLUSIVE", nullptr, nullptr, nullptr), SQLITE_OK);
        const QStringList args{"models", "list", "--db", p("db.db")};
        const CliRun r = runProgram(QStringLiteral(VISGUIDE_CLI), args, 60000);
        sqlite3_exec(holder, "ROLLBACK", nullptr, nullptr, nullptr);
        sqlite3_close(holder);
        QVERIFY2(r.code == 2 && r.errLines() == 1, qPrintable(describe(r, args)));
        QVERIFY2(r.errLine().contains("is locked (busy)"), qPrintable(describe(r, args)));
        QVERIFY2(!r.errLine().contains("damaged"), qPrintable(describe(r, args)));
        QCOMPARE(snapshot(dir_.path()), before);
    }

    void importAs_renamesTheModelSoItsGripsAreFound_issue12() {
        // LIG imported as LIG_B into a database without LIG: the instance must be reported as
        // LIG_B and pick with LIG_B's grips (the model used to keep "LIG", and find no grips).
        CliRun r;
        QStringList a{"models", "import", p("lig.json"), "--db", p("renamed.db"), "--as", "LIG_B"};
        VG_OK(r, a);
        a = QStringList{"locate",  "--json",     "--db",    p("renamed.db"),
                        "--calib", p("cal.yml"), "--image", p("lig.png")};
        VG_OK(r, a);
        const json doc = json::parse(r.out.toStdString());
        QCOMPARE(doc["instances"].size(), std::size_t(1));
        QCOMPARE(doc["instances"][0]["model"].get<std::string>(), std::string("LIG_B"));
        QVERIFY2(doc["instances"][0]["grip"].is_number(), r.out.constData());
        QFile::remove(p("renamed.db"));
    }
};

QTEST_GUILESS_MAIN(CliHostileInputTest)
#include "CliHostileInputTest.moc"
