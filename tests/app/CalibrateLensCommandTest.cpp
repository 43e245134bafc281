// `visguide calibrate-lens` run as a process on opencv-doc's real chessboard photographs
// (left01.jpg ... left14.jpg, 9x6 inner corners): a good run prints the RMS in pixels, each view
// used with its RMS and each view rejected, and writes a lens `calibrate --lens` loads; every
// bad input exits 2 with one line on stderr and writes nothing.
#include <QtTest>
#include <opencv2/imgcodecs.hpp>

#include "camera/LensModel.h"

using visguide::LensModel;

namespace {

const QString kData = "/usr/share/doc/opencv-doc/examples/data/";
const QStringList kViews = {"01", "02", "03", "04", "05", "06", "07",
                            "08", "09", "11", "12", "13", "14"};

struct Run {
    int code = -1;
    QString out, err;
};

Run runVisguide(const QStringList& args) {
    QProcess p;
    p.start(QStringLiteral(VISGUIDE_CLI), args);
    Run r;
    if (!p.waitForFinished(120000)) {
        p.kill();
        p.waitForFinished();
        return r;
    }
    r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

QString views(int count) {
    QStringList paths;
    for (int i = 0; i < count; ++i) paths << kData + "left" + kViews[i] + ".jpg";
    return paths.join(',');
}

}  // namespace

class CalibrateLensCommandTest : public QObject {
    Q_OBJECT

  private slots:
    void initTestCase() {
        QVERIFY2(QFile::exists(kData + "left01.jpg"),
                 "opencv-doc's left*.jpg are not installed (resources/bootstrap.sh)");
    }

    void realSeries_printsRmsAndViews_andWritesTheLens() {
        QTemporaryDir dir;
        const QString out = dir.filePath("lens.yml");
        const Run r = runVisguide({"calibrate-lens", "--images", views(13), "--board", "9x6",
                                   "--square", "25", "--out", out});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.err.isEmpty(), qPrintable(r.err));
        const QStringList lines = r.out.split('\n', Qt::SkipEmptyParts);
        QVERIFY2(lines[0].startsWith("rms_px 0.1") &&
                     lines[0].endsWith("(13 of 13 images, board 9x6, square 25 mm)"),
                 qPrintable(lines[0]));
        QCOMPARE(
            lines.filter(QRegularExpression("^used .*left\\d\\d\\.jpg rms_px 0\\.\\d{4}$")).size(),
            13);
        QVERIFY(lines.last() == "wrote " + out);
        const LensModel lens = LensModel::load(out.toStdString());
        QCOMPARE(QString::number(lens.rms_px, 'f', 4), lines[0].split(' ')[1]);
        QVERIFY(lens.rms_px < 0.2);
        QCOMPARE(lens.image_width, 640);
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 1);
    }

    void folder_namesTheViewsWithoutTheBoard() {
        QTemporaryDir dir;
        const QString images = dir.filePath("views");
        QVERIFY(QDir().mkpath(images));
        for (int i = 0; i < 4; ++i)
            QVERIFY(QFile::copy(kData + "left" + kViews[i] + ".jpg",
                                images + "/left" + kViews[i] + ".jpg"));
        QVERIFY(cv::imwrite((images + "/zz_blank.png").toStdString(),
                            cv::Mat(480, 640, CV_8UC1, cv::Scalar(120))));
        const QString out = dir.filePath("lens.yml");
        const Run r = runVisguide({"calibrate-lens", "--folder", images, "--board", "9x6",
                                   "--square", "25", "--out", out});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.out.startsWith("rms_px ") && r.out.contains("(4 of 5 images"),
                 qPrintable(r.out));
        QVERIFY2(
            r.out.contains("rejected " + images + "/zz_blank.png: the 9x6 board is not found\n"),
            qPrintable(r.out));
        QVERIFY(QFile::exists(out));
    }

    void badInput_exits2WithOneLineAndWritesNothing_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("fragment");
        const QStringList good{"--board", "9x6", "--square", "25", "--out", "OUT"};
        QTest::newRow("no images") << good << "give the chessboard images by --images";
        QTest::newRow("images and folder")
            << (QStringList{"--images", views(3), "--folder", kData} + good)
            << "give the chessboard images";
        QTest::newRow("empty name in the list")
            << (QStringList{"--images", views(3) + ",,x.jpg"} + good) << "an empty file name";
        QTest::newRow("missing image")
            << (QStringList{"--images", views(3) + ",/no/such.jpg"} + good) << "/no/such.jpg";
        QTest::newRow("not an image")
            << (QStringList{"--images", views(3) + "," + kData + "left_intrinsics.yml"} + good)
            << "left_intrinsics.yml";
        QTest::newRow("two views") << (QStringList{"--images", views(2)} + good)
                                   << "found in 2 of 2 images, at least 3 are needed";
        QTest::newRow("board of squares") << QStringList{"--images", views(3), "--board", "10x7",
                                                         "--square", "25",     "--out",   "OUT"}
                                          << "COLSxROWS counts the inner corners";
        QTest::newRow("bad board") << QStringList{"--images", views(3), "--board", "9by6",
                                                  "--square", "25",     "--out",   "OUT"}
                                   << "option --board: board '9by6' is not COLSxROWS";
        QTest::newRow("zero square")
            << QStringList{"--images", views(3), "--board", "9x6", "--square", "0", "--out", "OUT"}
            << "option --square";
        QTest::newRow("no out") << QStringList{"--images", views(3),   "--board",
                                               "9x6",      "--square", "25"}
                                << "missing required option --out";
        QTest::newRow("two sizes")
            << (QStringList{"--images", views(3) + "," + kData + "HappyFish.jpg"} + good)
            << "one lens calibration is for one image size";
        QTest::newRow("folder without images")
            << (QStringList{"--folder", "EMPTYDIR"} + good) << "option --folder";
        QTest::newRow("unknown option")
            << (QStringList{"--images", views(3), "--fast"} + good) << "unknown option --fast";
    }
    void badInput_exits2WithOneLineAndWritesNothing() {
        QFETCH(QStringList, args);
        QFETCH(QString, fragment);
        QTemporaryDir dir;
        QVERIFY(QDir().mkpath(dir.filePath("empty")));
        QStringList a{"calibrate-lens"};
        for (const QString& s : args)
            a << (s == "OUT"        ? dir.filePath("lens.yml")
                  : s == "EMPTYDIR" ? dir.filePath("empty")
                                    : s);
        const Run r = runVisguide(a);
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.endsWith('\n') && r.err.count('\n') == 1, qPrintable(r.err));
        QVERIFY2(r.err.contains(fragment), qPrintable(r.err));
        QVERIFY2(r.out.isEmpty(), qPrintable(r.out));
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 0);
    }
};

QTEST_GUILESS_MAIN(CalibrateLensCommandTest)
#include "CalibrateLensCommandTest.moc"
