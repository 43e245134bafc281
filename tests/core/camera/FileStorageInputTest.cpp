// camera/FileStorageInput: opening a user's calibration or lens YAML. Every YAML file OpenCV's
// calibration samples ship (opencv-doc) and every seed of the fuzz corpora opens or is refused
// with one line; none reaches OpenCV's reader outside limits/YamlSubset's subset (issue 12).
#include <QtTest>

#include "camera/FileStorageInput.h"
#include "limits/TextInput.h"

using namespace visguide;

namespace {

const QString kOpencvExamples = "/usr/share/doc/opencv-doc/examples/";

std::string refusal(const std::string& yaml) {
    try {
        openFileStorageYaml(yaml, "lens file 'l.yml'", "lens YAML");
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return {};
}

}  // namespace

class FileStorageInputTest : public QObject {
    Q_OBJECT

  private slots:
    void opencvSampleFiles_open_data() {
        QTest::addColumn<QString>("path");
        if (!QDir(kOpencvExamples + "data").exists())
            QSKIP("opencv-doc is not installed (resources/bootstrap.sh installs it)");
        for (const QString& folder : {QString("data"), QString("aruco")})
            for (const QFileInfo& file :
                 QDir(kOpencvExamples + folder).entryInfoList({"*.yml"}, QDir::Files))
                QTest::newRow(qPrintable(folder + "/" + file.fileName()))
                    << file.absoluteFilePath();
    }
    void opencvSampleFiles_open() {
        QFETCH(QString, path);
        const std::string yaml = readTextFileBounded(path.toStdString(), "yaml");
        QCOMPARE(QString::fromStdString(refusal(yaml)), QString());
        QVERIFY(!openFileStorageYaml(yaml, "f", "YAML").root().empty());
    }

    void corpusSeeds_openOrAreRefusedOnOneLine_data() {
        QTest::addColumn<QString>("path");
        for (const QString& target : {QString("fuzz_calibration_yaml"), QString("fuzz_lens_yaml")})
            for (const QFileInfo& file :
                 QDir(QString(VISGUIDE_SOURCE_DIR) + "/tests/fuzz/corpus/" + target)
                     .entryInfoList(QDir::Files))
                QTest::newRow(qPrintable(target + "/" + file.fileName()))
                    << file.absoluteFilePath();
    }
    void corpusSeeds_openOrAreRefusedOnOneLine() {
        QFETCH(QString, path);
        const std::string message = refusal(readTextFileBounded(path.toStdString(), "yaml"));
        if (QFileInfo(path).fileName().contains("hang"))
            QVERIFY2(message.rfind("lens file 'l.yml': ", 0) == 0, message.c_str());
        else if (!QFileInfo(path).fileName().startsWith("regression_"))
            QCOMPARE(QString::fromStdString(message), QString());
        QVERIFY(message.find('\n') == std::string::npos);
    }

    void emptyText_andNoTopLevelMap_areRefused() {
        QCOMPARE(QString::fromStdString(refusal(" \n\n")),
                 QString("lens file 'l.yml': is empty, not a lens YAML"));
        QCOMPARE(QString::fromStdString(refusal("%YAML:1.0\n- 1\n- [ 2, 3 ]\n")),
                 QString("lens file 'l.yml': is not OpenCV FileStorage YAML (no top-level map)"));
    }
};

QTEST_APPLESS_MAIN(FileStorageInputTest)
#include "FileStorageInputTest.moc"
