#include <QtTest>
#include <nlohmann/json.hpp>

#include "StoreTestData.h"
#include "store/ClassExchange.h"
#include "store/ModelDatabase.h"

using namespace visguide;
using nlohmann::json;
using storetest::makeClass;
using storetest::sameGrips;

class ClassExchangeTest : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;
    std::string file(const QString& name) const { return dir_.filePath(name).toStdString(); }

    static json goodDocument() { return ClassExchange::toJson(makeClass("COIN", 2)); }

  private slots:
    void export_writesReadableJsonWithEmbeddedModel() {
        ModelDatabase db = ModelDatabase::open(file("src1.db"), OpenMode::CreateIfMissing);
        db.saveClass(makeClass("COIN", 3));
        ClassExchange::exportClass(db, "COIN", file("coin.json"));
        const QByteArray text = storetest::readAll(QString::fromStdString(file("coin.json")));
        QVERIFY(text.contains("\n  \"format\": \"visguide-class\""));  // pretty, indented
        const json doc = json::parse(text.toStdString());
        QCOMPARE(doc["version"].get<int>(), 1);
        QCOMPARE(doc["name"].get<std::string>(), std::string("COIN"));
        QVERIFY(doc["model"].is_object());
        QCOMPARE(doc["model"]["symmetry_deg"].get<int>(), 180);
        QCOMPARE(doc["grips"].size(), std::size_t(3));
        const json& g = doc["grips"][1];
        QCOMPARE(g["x_off"].get<double>(), 2.25);
        QCOMPARE(g["fingers"][0]["width_mm"].get<double>(), 4.1);
        QCOMPARE(g["viewing"].get<std::string>(), std::string("outside-is-clear"));
        QCOMPARE(g["pt_rob"]["pitch"].get<double>(), 180.0);
        QVERIFY(std::abs(g["pt_rob"]["roll"].get<double>() - -59.5) < 1e-9);
        // Only the file itself is left in the folder: the temporary one was renamed.
        QCOMPARE(QDir(dir_.path()).entryList({"coin.json*"}, QDir::Files),
                 QStringList{"coin.json"});
    }

    void exportImport_roundTripsIntoAnotherDatabase() {
        ModelDatabase src = ModelDatabase::open(file("src2.db"), OpenMode::CreateIfMissing);
        PartClassRecord te = makeClass("TE", 4, 3);
        src.saveClass(te);
        ClassExchange::exportClass(src, "TE", file("te.json"));
        ModelDatabase dst = ModelDatabase::open(file("dst2.db"), OpenMode::CreateIfMissing);
        QCOMPARE(ClassExchange::importClass(dst, file("te.json"), ImportPolicy::FailIfExists),
                 std::string("TE"));
        const auto back = dst.loadClass("TE");
        QVERIFY(back);
        QCOMPARE(json::parse(back->model_json), json::parse(te.model_json));
        QCOMPARE(back->notes, te.notes);
        QVERIFY(sameGrips(back->grips, te.grips));
    }

    void import_existingName_failsOrReplacesOrTakesNewName() {
        ModelDatabase db = ModelDatabase::open(file("dst3.db"), OpenMode::CreateIfMissing);
        db.saveClass(makeClass("COIN", 5, 20));
        {
            ModelDatabase src = ModelDatabase::open(file("src3.db"), OpenMode::CreateIfMissing);
            src.saveClass(makeClass("COIN", 2));
            ClassExchange::exportClass(src, "COIN", file("coin3.json"));
        }
        VERIFY_STORE_ERROR(
            ClassExchange::importClass(db, file("coin3.json"), ImportPolicy::FailIfExists),
            "already has a class 'COIN'");
        QVERIFY(sameGrips(db.loadClass("COIN")->grips, makeClass("COIN", 5, 20).grips));

        QCOMPARE(ClassExchange::importClass(db, file("coin3.json"), ImportPolicy::FailIfExists,
                                            std::string("COIN-cell2")),
                 std::string("COIN-cell2"));
        QVERIFY(sameGrips(db.loadClass("COIN-cell2")->grips, makeClass("COIN", 2).grips));
        QVERIFY(sameGrips(db.loadClass("COIN")->grips, makeClass("COIN", 5, 20).grips));

        ClassExchange::importClass(db, file("coin3.json"), ImportPolicy::Replace);
        QVERIFY(sameGrips(db.loadClass("COIN")->grips, makeClass("COIN", 2).grips));
        VERIFY_STORE_ERROR(ClassExchange::importClass(db, file("coin3.json"), ImportPolicy::Replace,
                                                      std::string("a\tb")),
                           "new class name has a non-printable character");
    }

    void import_modelThatIsNotJson_travelsAsString() {
        ModelDatabase src = ModelDatabase::open(file("src4.db"), OpenMode::CreateIfMissing);
        PartClassRecord r = makeClass("LA", 1);
        r.model_json = "opaque model v0 {not json";
        src.saveClass(r);
        ClassExchange::exportClass(src, "LA", file("la.json"));
        QVERIFY(
            json::parse(
                storetest::readAll(QString::fromStdString(file("la.json"))).toStdString())["model"]
                .is_string());
        ModelDatabase dst = ModelDatabase::open(file("dst4.db"), OpenMode::CreateIfMissing);
        ClassExchange::importClass(dst, file("la.json"), ImportPolicy::FailIfExists);
        QCOMPARE(dst.loadClass("LA")->model_json, r.model_json);
    }

    void export_unknownClassOrBadFolder_failsClearly() {
        ModelDatabase db = ModelDatabase::open(file("src5.db"), OpenMode::CreateIfMissing);
        db.saveClass(makeClass("COIN", 1));
        VERIFY_STORE_ERROR(ClassExchange::exportClass(db, "NOPE", file("nope.json")),
                           "has no class 'NOPE'");
        QVERIFY(!QFile::exists(QString::fromStdString(file("nope.json"))));
        VERIFY_STORE_ERROR(ClassExchange::exportClass(db, "COIN", file("no/such/dir/c.json")),
                           "cannot create a temporary file");
        // Overwriting an export replaces it whole.
        storetest::writeAll(QString::fromStdString(file("over.json")), "old contents");
        ClassExchange::exportClass(db, "COIN", file("over.json"));
        QCOMPARE(json::parse(storetest::readAll(QString::fromStdString(file("over.json")))
                                 .toStdString())["name"],
                 json("COIN"));
    }

    void import_badFile_isRefusedAndWritesNothing_data() {
        QTest::addColumn<QByteArray>("contents");
        QTest::addColumn<QString>("fragment");
        auto with = [](const std::function<void(json&)>& edit) {
            json doc = goodDocument();
            edit(doc);
            return QByteArray::fromStdString(doc.dump(2));
        };
        QTest::newRow("empty file") << QByteArray() << "is not valid JSON";
        QTest::newRow("not JSON") << QByteArray("format: visguide-class\n") << "is not valid JSON";
        QTest::newRow("truncated JSON") << goodDocumentText().left(100) << "is not valid JSON";
        QTest::newRow("array") << QByteArray("[1, 2]") << "expected a JSON object, found array";
        QTest::newRow("no format")
            << with([](json& d) { d.erase("format"); }) << "\"format\" is missing";
        QTest::newRow("wrong format") << with([](json& d) { d["format"] = "visguide-cell"; })
                                      << "format is 'visguide-cell', expected 'visguide-class'";
        QTest::newRow("newer version")
            << with([](json& d) { d["version"] = 2; }) << "version 2 is not supported";
        QTest::newRow("version as text") << with([](json& d) { d["version"] = "1"; })
                                         << "\"version\" is not an integer (found string)";
        QTest::newRow("no name") << with([](json& d) { d.erase("name"); }) << "\"name\" is missing";
        QTest::newRow("bad name") << with([](json& d) { d["name"] = "CO\nIN"; })
                                  << "non-printable character 0x0A";
        QTest::newRow("no model") << with([](json& d) { d.erase("model"); })
                                  << "\"model\" is missing";
        QTest::newRow("model a number")
            << with([](json& d) { d["model"] = 3; })
            << "\"model\" is neither a JSON object nor a string (found number)";
        QTest::newRow("no grips") << with([](json& d) { d.erase("grips"); })
                                  << "\"grips\" is missing";
        QTest::newRow("grips an object") << with([](json& d) { d["grips"] = json::object(); })
                                         << "\"grips\" is not an array (found object)";
        QTest::newRow("grip a number") << with([](json& d) { d["grips"][1] = 5; })
                                       << "grips[1] is not a JSON object (found number)";
        QTest::newRow("missing x_off")
            << with([](json& d) { d["grips"][1].erase("x_off"); }) << "grips[1].x_off is missing";
        QTest::newRow("x_off text") << with([](json& d) { d["grips"][0]["x_off"] = "1.5"; })
                                    << "grips[0].x_off is not a number (found string)";
        QTest::newRow("z_off null") << with([](json& d) { d["grips"][0]["z_off"] = nullptr; })
                                    << "grips[0].z_off is not a number (found null)";
        QTest::newRow("infinite rz_off")
            << goodDocumentText().replace("\"rz_off\": -77.84", "\"rz_off\": 1e999")
            << "number overflow parsing '1e999'";
        QTest::newRow("no fingers key") << with([](json& d) { d["grips"][0].erase("fingers"); })
                                        << "grips[0].fingers is missing";
        QTest::newRow("no fingers")
            << with([](json& d) { d["grips"][0]["fingers"] = json::array(); }) << "no fingers";
        QTest::newRow("one finger (issue 12)")
            << with([](json& d) { d["grips"][0]["fingers"].erase(1); }) << "has 1 fingers";
        QTest::newRow("three fingers (issue 12)") << with([](json& d) {
            d["grips"][1]["fingers"].push_back(d["grips"][1]["fingers"][0]);
        }) << "has 3 fingers";
        QTest::newRow("nested 100000 deep (issue 12)")
            << QByteArray(100000, '[') + QByteArray(100000, ']') << "nests 100000 levels deep";
        QTest::newRow("finger width text")
            << with([](json& d) { d["grips"][1]["fingers"][1]["width_mm"] = "4"; })
            << "grips[1].fingers[1].width_mm is not a number (found string)";
        QTest::newRow("finger of zero height")
            << with([](json& d) { d["grips"][1]["fingers"][0]["height_mm"] = 0; })
            << "finger 1: width_mm";
        QTest::newRow("negative opening")
            << with([](json& d) { d["grips"][0]["opening_mm"] = -3; }) << "opening_mm is -3";
        QTest::newRow("unknown viewing")
            << with([](json& d) { d["grips"][0]["viewing"] = "maybe"; })
            << "viewing is 'maybe', expected";
        QTest::newRow("pt_rob without yaw")
            << with([](json& d) { d["grips"][1]["pt_rob"].erase("yaw"); })
            << "grips[1].pt_rob.yaw is missing";
        QTest::newRow("pt_rob as text")
            << with([](json& d) { d["grips"][1]["pt_rob"] = "1,2,3,0,180,0"; })
            << "grips[1].pt_rob is not a JSON object";
        QTest::newRow("note a number") << with([](json& d) { d["grips"][0]["note"] = 7; })
                                       << "grips[0].note is not a string (found number)";
    }

    void import_badFile_isRefusedAndWritesNothing() {
        QFETCH(QByteArray, contents);
        QFETCH(QString, fragment);
        const std::string dbPath = file("bad.db");
        {
            ModelDatabase db = ModelDatabase::open(dbPath, OpenMode::CreateIfMissing);
            if (db.classNames().empty()) db.saveClass(makeClass("COIN", 3, 40));
        }
        const QByteArray dbBefore = storetest::readAll(QString::fromStdString(dbPath));
        const std::string path = file("bad.json");
        storetest::writeAll(QString::fromStdString(path), contents);
        {
            ModelDatabase db = ModelDatabase::open(dbPath, OpenMode::MustExist);
            VERIFY_STORE_ERROR(ClassExchange::importClass(db, path, ImportPolicy::Replace),
                               fragment.toStdString());
            VERIFY_STORE_ERROR(ClassExchange::importClass(db, path, ImportPolicy::FailIfExists,
                                                          std::string("NEW")),
                               fragment.toStdString());
            QCOMPARE(db.classNames(), std::vector<std::string>{"COIN"});
            QVERIFY(sameGrips(db.loadClass("COIN")->grips, makeClass("COIN", 3, 40).grips));
        }
        QCOMPARE(storetest::readAll(QString::fromStdString(dbPath)), dbBefore);
    }

    void readClassFile_modelTheCheckRefuses_isRefusedNamingTheModel_issue12() {
        const std::string path = file("checked.json");
        storetest::writeAll(QString::fromStdString(path), goodDocumentText());
        const auto refuse = [](const std::string&) { throw std::runtime_error("radius too big"); };
        VERIFY_STORE_ERROR(ClassExchange::readClassFile(path, refuse),
                           "\"model\" is not a usable recognition model: radius too big");
        ModelDatabase db = ModelDatabase::open(file("checked.db"), OpenMode::CreateIfMissing);
        VERIFY_STORE_ERROR(
            ClassExchange::importClass(db, path, ImportPolicy::Replace, std::nullopt, refuse),
            "radius too big");
        QVERIFY(db.classNames().empty());
        QCOMPARE(ClassExchange::readClassFile(path, [](const std::string&) {}).name,
                 std::string("COIN"));
    }

    void import_underNewName_renamesTheModel_issue12() {
        json doc = goodDocument();
        doc["model"] = {{"format", "visguide.shape_model"}, {"name", "COIN"}};
        const std::string path = file("named.json");
        storetest::writeAll(QString::fromStdString(path), QByteArray::fromStdString(doc.dump()));
        ModelDatabase db = ModelDatabase::open(file("named.db"), OpenMode::CreateIfMissing);
        ClassExchange::importClass(db, path, ImportPolicy::FailIfExists, std::string("COIN_B"));
        QCOMPARE(json::parse(db.loadClass("COIN_B")->model_json)["name"].get<std::string>(),
                 std::string("COIN_B"));
    }

    void import_missingFile_saysSo() {
        ModelDatabase db = ModelDatabase::open(file("miss.db"), OpenMode::CreateIfMissing);
        VERIFY_STORE_ERROR(
            ClassExchange::importClass(db, file("absent.json"), ImportPolicy::Replace),
            "No such file or directory");
        QVERIFY(db.classNames().empty());
    }

  private:
    static QByteArray goodDocumentText() {
        return QByteArray::fromStdString(goodDocument().dump(2));
    }
};

QTEST_GUILESS_MAIN(ClassExchangeTest)
#include "ClassExchangeTest.moc"
