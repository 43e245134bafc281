#include <sqlite3.h>
#include <unistd.h>

#include <QtTest>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "StoreTestData.h"
#include "store/ModelDatabase.h"

using namespace visguide;
using storetest::makeClass;
using storetest::makeGrip;
using storetest::sameGrips;

namespace {

// Raw SQL on a database file, behind ModelDatabase's back, to build the awkward cases.
void rawExec(const QString& path, const char* sql) {
    sqlite3* db = nullptr;
    if (sqlite3_open_v2(qPrintable(path), &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE,
                        nullptr) != SQLITE_OK)
        qFatal("cannot open %s", qPrintable(path));
    char* err = nullptr;
    if (sqlite3_exec(db, sql, nullptr, nullptr, &err) != SQLITE_OK) qFatal("%s: %s", sql, err);
    sqlite3_close(db);
}

}  // namespace

class ModelDatabaseTest : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;
    QString file(const char* name) const { return dir_.filePath(name); }

  private slots:
    void open_missingFileWithCreate_makesEmptyDatabaseAtCurrentSchema() {
        const QString path = file("new.db");
        {
            ModelDatabase db = ModelDatabase::open(path.toStdString(), OpenMode::CreateIfMissing);
            QCOMPARE(db.schemaVersion(), ModelDatabase::kSchemaVersion);
            QVERIFY(db.classNames().empty());
            QVERIFY(!db.isReadOnly());
        }
        QVERIFY(QFile::exists(path));
        QVERIFY(!QFile::exists(path + "-journal"));
        // The version is stored both as PRAGMA user_version and in the meta table.
        sqlite3* raw = nullptr;
        QCOMPARE(sqlite3_open_v2(qPrintable(path), &raw, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
        sqlite3_stmt* s = nullptr;
        sqlite3_prepare_v2(raw,
                           "SELECT (SELECT value FROM meta WHERE key='schema_version'),"
                           " (SELECT user_version FROM pragma_user_version),"
                           " (SELECT application_id FROM pragma_application_id)",
                           -1, &s, nullptr);
        QCOMPARE(sqlite3_step(s), SQLITE_ROW);
        QCOMPARE(QString(reinterpret_cast<const char*>(sqlite3_column_text(s, 0))),
                 QString::number(ModelDatabase::kSchemaVersion));
        QCOMPARE(sqlite3_column_int(s, 1), ModelDatabase::kSchemaVersion);
        QCOMPARE(sqlite3_column_int(s, 2), ModelDatabase::kApplicationId);
        sqlite3_finalize(s);
        sqlite3_close(raw);
        // and it reopens with what was saved.
        {
            ModelDatabase db = ModelDatabase::open(path.toStdString(), OpenMode::CreateIfMissing);
            db.saveClass(makeClass("COIN", 2));
        }
        ModelDatabase db = ModelDatabase::open(path.toStdString(), OpenMode::MustExist);
        QCOMPARE(db.classNames(), std::vector<std::string>{"COIN"});
    }

    void open_missingFileMustExist_isRefusedAndNotCreated() {
        const QString path = file("absent.db");
        VERIFY_STORE_ERROR(ModelDatabase::open(path.toStdString(), OpenMode::MustExist),
                           "does not exist");
        VERIFY_STORE_ERROR(ModelDatabase::open(path.toStdString(), OpenMode::ReadOnly),
                           "does not exist");
        QVERIFY(!QFile::exists(path));
    }

    void open_emptyFile_isCreatedOnlyWithCreateIfMissing() {
        const QString path = file("empty.db");
        storetest::writeAll(path, {});
        VERIFY_STORE_ERROR(ModelDatabase::open(path.toStdString(), OpenMode::MustExist),
                           "empty file");
        QCOMPARE(QFileInfo(path).size(), 0);
        ModelDatabase db = ModelDatabase::open(path.toStdString(), OpenMode::CreateIfMissing);
        QCOMPARE(db.schemaVersion(), ModelDatabase::kSchemaVersion);
    }

    void open_textFile_isRefusedAndLeftIdentical() {
        const QString path = file("notes.db");
        const QByteArray text = QByteArray("these are my notes, not a database\n").repeated(20);
        storetest::writeAll(path, text);
        VERIFY_STORE_ERROR(ModelDatabase::open(path.toStdString(), OpenMode::CreateIfMissing),
                           "not a SQLite database");
        QCOMPARE(storetest::readAll(path), text);
        storetest::writeAll(path, "tiny");
        VERIFY_STORE_ERROR(ModelDatabase::open(path.toStdString(), OpenMode::MustExist),
                           "shorter than a SQLite header");
        QCOMPARE(storetest::readAll(path), QByteArray("tiny"));
    }

    void open_foreignSqliteDatabase_isRefusedAndLeftIdentical_data() {
        QTest::addColumn<QByteArray>("sql");
        QTest::newRow("another application's tables") << QByteArray(
            "CREATE TABLE invoices (id INTEGER, amount REAL); INSERT INTO invoices VALUES (1, "
            "9.5);");
        QTest::newRow("no tables at all") << QByteArray("PRAGMA user_version = 1;");
        QTest::newRow("a meta table but not ours") << QByteArray(
            "CREATE TABLE meta (key TEXT, value TEXT); INSERT INTO meta VALUES ('format', "
            "'other');");
        QTest::newRow("our application id, no meta table")
            << QByteArray("PRAGMA application_id = 1447513412; CREATE TABLE classes (id);");
    }

    void open_foreignSqliteDatabase_isRefusedAndLeftIdentical() {
        QFETCH(QByteArray, sql);
        const QString path = file(QTest::currentDataTag()) + ".db";
        rawExec(path, sql.constData());
        const QByteArray before = storetest::readAll(path);
        QVERIFY(before.size() >= 512);
        for (OpenMode mode : {OpenMode::CreateIfMissing, OpenMode::MustExist, OpenMode::ReadOnly})
            VERIFY_STORE_ERROR(ModelDatabase::open(path.toStdString(), mode),
                               "is a SQLite database but not a VisGuide model database");
        QCOMPARE(storetest::readAll(path), before);
        QVERIFY(!QFile::exists(path + "-journal"));
    }

    void open_newerSchema_isRefusedAndLeftIdentical() {
        const QString path = file("newer.db");
        {
            ModelDatabase::open(path.toStdString(), OpenMode::CreateIfMissing)
                .saveClass(makeClass("TE", 1));
        }
        rawExec(
            path,
            "PRAGMA user_version = 7; UPDATE meta SET value = '7' WHERE key = 'schema_version';");
        const QByteArray before = storetest::readAll(path);
        VERIFY_STORE_ERROR(ModelDatabase::open(path.toStdString(), OpenMode::MustExist),
                           "schema version 7, newer than this build");
        QCOMPARE(storetest::readAll(path), before);
    }

    void open_olderSchema_isMigratedToCurrent() {
        // A database stopped at schema 0 (meta table only) goes through every migration step.
        const QString path = file("older.db");
        { ModelDatabase::open(path.toStdString(), OpenMode::CreateIfMissing); }
        rawExec(path,
                "DROP TABLE grips; DROP TABLE classes; DROP TABLE calibrations; PRAGMA "
                "user_version = 0;"
                " UPDATE meta SET value = '0' WHERE key = 'schema_version';");
        VERIFY_STORE_ERROR(ModelDatabase::open(path.toStdString(), OpenMode::ReadOnly),
                           "needs an upgrade");
        ModelDatabase db = ModelDatabase::open(path.toStdString(), OpenMode::MustExist);
        QCOMPARE(db.schemaVersion(), ModelDatabase::kSchemaVersion);
        db.saveClass(makeClass("LIG", 2));
        QCOMPARE(db.loadClass("LIG")->grips.size(), std::size_t(2));
    }

    void classes_roundTripEveryFieldAndGripOrder() {
        const QString path = file("round.db");
        const PartClassRecord coin = makeClass("COIN", 5, 0);
        const PartClassRecord te = makeClass("TE", 3, 10);
        {
            ModelDatabase db = ModelDatabase::open(path.toStdString(), OpenMode::CreateIfMissing);
            db.saveClass(te);
            db.saveClass(coin);
            db.saveClass(makeClass("LA", 0));
        }
        ModelDatabase db = ModelDatabase::open(path.toStdString(), OpenMode::MustExist);
        QCOMPARE(db.classNames(), (std::vector<std::string>{"COIN", "LA", "TE"}));
        const auto back = db.loadClass("COIN");
        QVERIFY(back);
        QCOMPARE(back->name, coin.name);
        QCOMPARE(back->model_json, coin.model_json);
        QCOMPARE(back->notes, coin.notes);
        QVERIFY(sameGrips(back->grips, coin.grips));
        QVERIFY(!back->created_at.empty());
        QVERIFY(back->created_at <= back->updated_at);
        QVERIFY(!db.loadClass("NOPE"));
        const std::vector<PartClassRecord> all = db.loadAll();
        QCOMPARE(all.size(), std::size_t(3));
        QCOMPARE(all[0].name, std::string("COIN"));
        QVERIFY(sameGrips(all[2].grips, te.grips));
        QVERIFY(all[1].grips.empty());
    }

    void saveClass_withoutGrips_keepsGripsAndReplacesModel() {
        ModelDatabase db =
            ModelDatabase::open(file("keep.db").toStdString(), OpenMode::CreateIfMissing);
        db.saveClass(makeClass("COIN", 3));
        PartClassRecord retrained = makeClass("COIN", 0, 99);
        db.saveClass(retrained);
        const auto back = db.loadClass("COIN");
        QCOMPARE(back->model_json, retrained.model_json);
        QVERIFY(sameGrips(back->grips, makeClass("COIN", 3).grips));
        db.saveClass(makeClass("COIN", 1, 7));  // grips given: replaced
        QVERIFY(sameGrips(db.loadClass("COIN")->grips, makeClass("COIN", 1, 7).grips));
        VERIFY_STORE_ERROR(db.writeClass(makeClass("COIN", 0), IfExists::Fail),
                           "already has a class 'COIN'");
        db.writeClass(makeClass("COIN", 0), IfExists::Replace);
        QVERIFY(db.loadClass("COIN")->grips.empty());
    }

    void grips_appendNumbersFromOneAndRemoveRenumbers() {
        ModelDatabase db =
            ModelDatabase::open(file("grips.db").toStdString(), OpenMode::CreateIfMissing);
        db.saveClass(makeClass("TE", 0));
        QCOMPARE(db.appendGrip("TE", makeGrip(0)), 1);
        QCOMPARE(db.appendGrip("TE", makeGrip(1)), 2);
        QCOMPARE(db.appendGrip("TE", makeGrip(2)), 3);
        db.removeGrip("TE", 2);
        QVERIFY(sameGrips(db.loadClass("TE")->grips, {makeGrip(0), makeGrip(2)}));
        QCOMPARE(db.appendGrip("TE", makeGrip(3)), 3);
        VERIFY_STORE_ERROR(db.removeGrip("TE", 4), "has no grip 4 (it has 3)");
        VERIFY_STORE_ERROR(db.removeGrip("TE", 0), "has no grip 0");
        VERIFY_STORE_ERROR(db.appendGrip("XX", makeGrip(0)), "has no class 'XX'");
        db.replaceGrips("TE", {makeGrip(5)});
        QVERIFY(sameGrips(db.loadClass("TE")->grips, {makeGrip(5)}));
        db.replaceGrips("TE", {});
        QVERIFY(db.loadClass("TE")->grips.empty());
    }

    void grips_invalidValuesAreRefusedWithTheField() {
        ModelDatabase db =
            ModelDatabase::open(file("badgrip.db").toStdString(), OpenMode::CreateIfMissing);
        db.saveClass(makeClass("TE", 1));
        Grip g = makeGrip(1);
        g.gs.z_off = std::nan("");
        VERIFY_STORE_ERROR(db.appendGrip("TE", g), "grip 2: z_off is not a finite number");
        g = makeGrip(1);
        g.opening_mm = -1;
        VERIFY_STORE_ERROR(db.replaceGrips("TE", {makeGrip(0), g}), "grip 2: opening_mm is -1");
        g = makeGrip(1);
        g.fingers.clear();
        VERIFY_STORE_ERROR(db.appendGrip("TE", g), "no fingers");
        g = makeGrip(1);
        g.fingers[1].height_mm = 0;
        VERIFY_STORE_ERROR(db.appendGrip("TE", g), "finger 2");
        QVERIFY(sameGrips(db.loadClass("TE")->grips, makeClass("TE", 1).grips));
    }

    void rename_movesGripsAndRefusesUnknownOrTaken() {
        ModelDatabase db =
            ModelDatabase::open(file("rename.db").toStdString(), OpenMode::CreateIfMissing);
        db.saveClass(makeClass("COIN", 2));
        db.saveClass(makeClass("TE", 1));
        db.renameClass("COIN", "COIN2");
        QCOMPARE(db.classNames(), (std::vector<std::string>{"COIN2", "TE"}));
        QVERIFY(sameGrips(db.loadClass("COIN2")->grips, makeClass("COIN", 2).grips));
        VERIFY_STORE_ERROR(db.renameClass("COIN", "X"), "has no class 'COIN'");
        VERIFY_STORE_ERROR(db.renameClass("COIN2", "TE"), "already has a class 'TE'");
        VERIFY_STORE_ERROR(db.renameClass("COIN2", ""), "new class name is empty");
        QCOMPARE(db.classNames(), (std::vector<std::string>{"COIN2", "TE"}));
    }

    void rename_writesTheNewNameIntoTheModel_issue12() {
        // The finder reports instances under the model's own name and the planner finds the
        // grips by it: a renamed class whose model kept the old name lost its grips.
        const QString path = file("rename-model.db");
        ModelDatabase db = ModelDatabase::open(path.toStdString(), OpenMode::CreateIfMissing);
        PartClassRecord lig = makeClass("LIG", 1);
        lig.model_json = "{\"format\":\"visguide.shape_model\",\"name\":\"LIG\",\"radius_px\":5}";
        db.saveClass(lig);
        db.renameClass("LIG", "LIG_B");
        const auto back = nlohmann::json::parse(db.loadClass("LIG_B")->model_json);
        QCOMPARE(back["name"].get<std::string>(), std::string("LIG_B"));
        QCOMPARE(back["radius_px"].get<int>(), 5);
        // Saved under a name its model does not carry (an import --as): the same.
        lig.name = "LIG_C";
        db.saveClass(lig);
        QCOMPARE(
            nlohmann::json::parse(db.loadClass("LIG_C")->model_json)["name"].get<std::string>(),
            std::string("LIG_C"));
    }

    void load_gripValueStoredAsTextOrOneFinger_isRefusedNotReadAsZero_issue12() {
        const QString path = file("text-values.db");
        {
            ModelDatabase db = ModelDatabase::open(path.toStdString(), OpenMode::CreateIfMissing);
            db.saveClass(makeClass("TE", 2));
            db.saveClass(makeClass("LA", 1));
        }
        rawExec(path,
                "UPDATE grips SET x_off = 'abc' WHERE position = 2 AND class_id = "
                "(SELECT id FROM classes WHERE name = 'TE')");
        rawExec(path,
                "UPDATE grips SET fingers = '[{\"width_mm\":4,\"height_mm\":8}]' WHERE "
                "class_id = (SELECT id FROM classes WHERE name = 'LA')");
        const ModelDatabase db = ModelDatabase::open(path.toStdString(), OpenMode::ReadOnly);
        VERIFY_STORE_ERROR(db.loadClass("TE"), "class 'TE' grip 2: x_off is stored as text");
        VERIFY_STORE_ERROR(db.loadClass("LA"), "class 'LA' grip 1: has 1 fingers");
        VERIFY_STORE_ERROR(db.loadAll(), "class 'LA' grip 1");  // the first class, by name
    }

    void remove_cascadesToGrips() {
        const QString path = file("remove.db");
        {
            ModelDatabase db = ModelDatabase::open(path.toStdString(), OpenMode::CreateIfMissing);
            db.saveClass(makeClass("COIN", 4));
            db.saveClass(makeClass("TE", 2));
            QVERIFY(db.removeClass("COIN"));
            QVERIFY(!db.removeClass("COIN"));
        }
        sqlite3* raw = nullptr;
        sqlite3_open_v2(qPrintable(path), &raw, SQLITE_OPEN_READONLY, nullptr);
        sqlite3_stmt* s = nullptr;
        sqlite3_prepare_v2(raw, "SELECT count(*) FROM grips", -1, &s, nullptr);
        QCOMPARE(sqlite3_step(s), SQLITE_ROW);
        QCOMPARE(sqlite3_column_int(s, 0), 2);  // only TE's
        sqlite3_finalize(s);
        sqlite3_close(raw);
    }

    void calibrations_roundTripAndReplace() {
        const QString path = file("calib.db");
        const std::string yaml =
            "%YAML:1.0\n---\nX_base_vis: [1, 0, 0, 400.5]\nnote: \"two\nlines\"\n";
        {
            ModelDatabase db = ModelDatabase::open(path.toStdString(), OpenMode::CreateIfMissing);
            db.saveCalibration("cam1", "old");
            db.saveCalibration("cam1", yaml);
            db.saveCalibration("cam0", "zero");
        }
        ModelDatabase db = ModelDatabase::open(path.toStdString(), OpenMode::MustExist);
        QCOMPARE(*db.calibrationYaml("cam1"), yaml);
        QCOMPARE(db.calibrationNames(), (std::vector<std::string>{"cam0", "cam1"}));
        QVERIFY(!db.calibrationYaml("cam9"));
        QVERIFY(db.removeCalibration("cam0"));
        QVERIFY(!db.removeCalibration("cam0"));
        VERIFY_STORE_ERROR(db.saveCalibration("cam2", ""), "YAML text is empty");
    }

    void names_areValidated_data() {
        QTest::addColumn<QByteArray>("name");
        QTest::addColumn<QString>("fragment");
        QTest::newRow("empty") << QByteArray() << "is empty";
        QTest::newRow("65 characters") << QByteArray(65, 'a') << "65 characters long, at most 64";
        QTest::newRow("tab") << QByteArray("CO\tIN") << "0x09 at position 3";
        QTest::newRow("newline") << QByteArray("COIN\n") << "0x0A at position 5";
        QTest::newRow("non-ASCII") << QByteArray("M\xC3\xBC") << "0xC3 at position 2";
        QTest::newRow("leading blank") << QByteArray(" COIN") << "begins or ends with a blank";
    }

    void names_areValidated() {
        QFETCH(QByteArray, name);
        QFETCH(QString, fragment);
        ModelDatabase db = ModelDatabase::open(
            dir_.filePath(QString("names-%1.db").arg(QTest::currentDataTag())).toStdString(),
            OpenMode::CreateIfMissing);
        const std::string n = name.toStdString();
        VERIFY_STORE_ERROR(db.saveClass(makeClass(n, 1)), fragment.toStdString());
        VERIFY_STORE_ERROR(db.saveCalibration(n, "x"), fragment.toStdString());
        QVERIFY(db.classNames().empty());
        db.saveClass(makeClass(std::string(64, 'b'), 0));  // the longest allowed
        db.saveClass(makeClass("LA part #2 (v1.0)", 0));
    }

    void readOnly_readsAndRefusesWrites() {
        const QString path = file("ro.db");
        {
            ModelDatabase::open(path.toStdString(), OpenMode::CreateIfMissing)
                .saveClass(makeClass("COIN", 2));
        }
        const QByteArray before = storetest::readAll(path);
        {
            ModelDatabase db = ModelDatabase::open(path.toStdString(), OpenMode::ReadOnly);
            QVERIFY(db.isReadOnly());
            QVERIFY(sameGrips(db.loadAll().at(0).grips, makeClass("COIN", 2).grips));
            VERIFY_STORE_ERROR(db.saveClass(makeClass("TE", 0)),
                               "is open read-only: cannot save a class");
            VERIFY_STORE_ERROR(db.appendGrip("COIN", makeGrip(3)), "read-only");
            VERIFY_STORE_ERROR(db.removeClass("COIN"), "read-only");
            VERIFY_STORE_ERROR(db.saveCalibration("c", "y"), "read-only");
        }
        // A file without write permission opens read-only by itself (root ignores permissions).
        QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::ReadGroup);
        {
            ModelDatabase db = ModelDatabase::open(path.toStdString(), OpenMode::MustExist);
            if (::geteuid() != 0) {
                QVERIFY(db.isReadOnly());
                VERIFY_STORE_ERROR(db.renameClass("COIN", "X"), "read-only");
            }
            QCOMPARE(db.classNames(), std::vector<std::string>{"COIN"});
        }
        QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
        QCOMPARE(storetest::readAll(path), before);
    }
};

QTEST_GUILESS_MAIN(ModelDatabaseTest)
#include "ModelDatabaseTest.moc"
