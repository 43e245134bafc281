// `visguide calibrate` run as a process: a good run prints the RMS and writes a loadable file;
// every bad input exits 2 with one line on stderr and writes nothing.
#include <QtTest>
#include <cmath>
#include <memory>
#include <vector>

#include "calib/Calibration.h"
#include "calib/CalibrationPairsCsv.h"
#include "camera/LensModel.h"

using visguide::Calibration;
using visguide::CalibrationPair;
using visguide::CalibrationPairsCsv;

namespace {

struct Run {
    int code = -1;
    QString out, err;
};

Run finish(QProcess& p) {
    if (!p.waitForFinished(20000)) {
        p.kill();
        p.waitForFinished();
        return {};
    }
    Run r;
    r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

Run runVisguide(const QStringList& args) {
    QProcess p;
    p.start(QStringLiteral(VISGUIDE_CLI), args);
    return finish(p);
}

// A mirrored down-looking camera over x ~ 450: +u along +x, +v along -y, 0.25 mm/px.
Eigen::Vector2d truthBase(const Eigen::Vector2d& uv) {
    return {290.0 + 0.25 * uv.x(), 128.0 - 0.25 * uv.y()};
}

std::vector<CalibrationPair> gridPairs(int n = 4) {
    std::vector<CalibrationPair> pairs;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const Eigen::Vector2d uv(100 + 1080.0 * i / (n - 1), 80 + 860.0 * j / (n - 1));
            pairs.push_back({uv, truthBase(uv)});
        }
    return pairs;
}

void writeText(const QString& path, const QByteArray& text) {
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(text);
}

}  // namespace

struct BadCase {
    QString name;
    QByteArray csv;     // written to pairs.csv unless null
    QStringList extra;  // after `calibrate`; PAIRS and OUT are replaced by the paths
    QString fragment;   // the stderr line must contain it
};

std::vector<BadCase> badCases() {
    const QByteArray good = QByteArray::fromStdString(CalibrationPairsCsv::format(gridPairs()));
    const QStringList normal{"--pairs", "PAIRS", "--out", "OUT"};
    auto with = [&](QStringList more) { return normal + more; };
    return {
        {"missing pairs file", QByteArray(), normal, "no such file"},
        {"empty file", QByteArray(""), normal, "is empty"},
        {"bad header", "x,y,u,v\n1,2,3,4\n", normal, "header must be 'u,v,x,y'"},
        {"non-numeric cell", "u,v,x,y\n0,0,1,2\n10,abc,3,4\n", normal,
         "line 3: column v 'abc' is not a finite number"},
        {"nan cell", "u,v,x,y\n0,0,nan,2\n", normal, "line 2: column x"},
        {"three cells", "u,v,x,y\n0,0,1\n", normal, "line 2: expected 4 cells"},
        {"too few points", "u,v,x,y\n0,0,290,128\n100,0,315,128\n", normal,
         "at least 3 point pairs, got 2"},
        {"collinear points",
         "u,v,x,y\n0,0,290,128\n100,100,315,103\n200,200,340,78\n300,300,365,53\n", normal,
         "collinear"},
        {"homography with 3 points", "u,v,x,y\n0,0,290,128\n100,0,315,128\n0,100,290,103\n",
         with({"--model", "homography"}), "at least 4 point pairs, got 3"},
        {"unknown model", good, with({"--model", "projective"}),
         "unknown calibration model 'projective'"},
        {"missing --out", good, {"--pairs", "PAIRS"}, "missing required option --out"},
        {"missing --pairs", good, {"--out", "OUT"}, "missing required option --pairs"},
        {"bad --table-z", good, with({"--table-z", "low"}), "option --table-z"},
        {"bad --image-size", good, with({"--image-size", "640"}), "option --image-size"},
        {"unknown option", good, with({"--fast", "1"}), "unknown option --fast"},
        {"missing lens file", good, with({"--lens", "/no/such/lens.yml"}),
         "lens file '/no/such/lens.yml': no such file"},
        {"lens file not YAML", good, with({"--lens", "PAIRS"}),
         "line 1: 'u,v,x,y' is not 'key: value'"},
        {"--roi and --roi-polygon", good,
         with({"--roi", "0,0,10,10", "--roi-polygon", "0,0,9,0,0,9"}), "give one"},
        {"--roi with 3 numbers", good, with({"--roi", "0,0,10"}),
         "option --roi: region of interest"},
        {"--roi empty", good, with({"--roi", "5,5,0,10"}), "the rectangle is empty"},
        {"--roi outside the image", good,
         with({"--image-size", "640,480", "--roi", "600,0,100,50"}),
         "vertex 2 (699, 0) is outside the 640x480 image"},
        {"--roi-polygon two vertices", good, with({"--roi-polygon", "0,0,10,10"}),
         "at least 3 vertices, got 2"},
        {"--roi-polygon word", good, with({"--roi-polygon", "0,0,10,ten,5,5"}),
         "'ten' is not a finite number"},
        {"--roi-polygon crossing", good, with({"--roi-polygon", "0,0,100,100,100,0,0,100"}),
         "cross"},
        {"--roi-polygon collinear", good, with({"--roi-polygon", "0,0,50,50,100,100"}),
         "the polygon is empty"},
    };
}

struct BadRun {
    QTemporaryDir dir;
    QString cal_path;
    QProcess process;
    Run run;
};

class CalibrateCommandTest : public QObject {
    Q_OBJECT

    std::vector<std::unique_ptr<BadRun>> bad_runs_;

  private slots:
    void goodPairs_printsRmsAndWritesLoadableFile_data() {
        QTest::addColumn<QString>("model");
        QTest::addColumn<QString>("named");
        QTest::newRow("default") << QString() << "similarity";
        QTest::newRow("similarity") << "similarity"
                                    << "similarity";
        QTest::newRow("affine") << "affine"
                                << "affine";
        QTest::newRow("homography") << "homography"
                                    << "homography";
    }
    void goodPairs_printsRmsAndWritesLoadableFile() {
        QFETCH(QString, model);
        QFETCH(QString, named);
        QTemporaryDir dir;
        const QString pairs = dir.filePath("pairs.csv"), cal_path = dir.filePath("cal.yml");
        auto data = gridPairs();
        data[5].xy += Eigen::Vector2d(0.03, -0.02);  // a little error so rms is not zero
        writeText(pairs, QByteArray::fromStdString(CalibrationPairsCsv::format(data)));
        QStringList args{"calibrate", "--pairs", pairs, "--out", cal_path, "--table-z", "-4.5"};
        if (!model.isEmpty()) args << "--model" << model;
        const Run r = runVisguide(args);
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.err.isEmpty(), qPrintable(r.err));
        const QString first = r.out.split('\n').first();
        QVERIFY2(first.startsWith("rms_mm "), qPrintable(first));
        QVERIFY2(first.endsWith("(16 pairs, " + named + ", reflected)"), qPrintable(first));

        const Calibration cal = Calibration::load(cal_path.toStdString());
        QCOMPARE(QString(first.split(' ').at(1)), QString::number(cal.rms_mm, 'f', 4));
        QVERIFY(cal.rms_mm > 0 && cal.rms_mm < 0.02);
        QCOMPARE(cal.table_z, -4.5);
        QCOMPARE(cal.residuals_mm.size(), size_t{16});
        QVERIFY((cal.pixelToBase({640, 512}) - truthBase({640, 512})).norm() < 0.03);
        QVERIFY(cal.reflected());
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 2);
    }

    void optionalFlags_areStored() {
        QTemporaryDir dir;
        const QString pairs = dir.filePath("pairs.csv"), cal_path = dir.filePath("cal.yml");
        writeText(pairs, QByteArray::fromStdString(CalibrationPairsCsv::format(gridPairs())));
        const Run r = runVisguide({"calibrate", "--pairs", pairs, "--out", cal_path, "--camera",
                                   "belt", "--image-size", "640,480"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const Calibration cal = Calibration::load(cal_path.toStdString());
        QCOMPARE(cal.camera_name, std::string("belt"));
        QCOMPARE(cal.image_width, 640);
        QCOMPARE(cal.image_height, 480);
    }

    void roi_isStoredWithTheCalibration_data() {
        QTest::addColumn<QStringList>("flags");
        QTest::addColumn<QString>("polygon");
        QTest::newRow("rectangle")
            << QStringList{"--roi", "10,20,300,200"} << "10,20,309,20,309,219,10,219";
        QTest::newRow("polygon") << QStringList{"--roi-polygon", "5,5,600,10,620,470,3,400.5"}
                                 << "5,5,600,10,620,470,3,400.5";
    }
    void roi_isStoredWithTheCalibration() {
        QFETCH(QStringList, flags);
        QFETCH(QString, polygon);
        QTemporaryDir dir;
        const QString pairs = dir.filePath("pairs.csv"), cal_path = dir.filePath("cal.yml");
        writeText(pairs, QByteArray::fromStdString(CalibrationPairsCsv::format(gridPairs())));
        const Run r = runVisguide(QStringList{"calibrate", "--pairs", pairs, "--out", cal_path,
                                              "--image-size", "640,480"} +
                                  flags);
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains("roi_polygon " + polygon + " (4 vertices)\n"), qPrintable(r.out));
        const Calibration cal = Calibration::load(cal_path.toStdString());
        QCOMPARE(QString::fromStdString(cal.roi.toString()), polygon);
        const cv::Mat mask = cal.roi.mask(640, 480);
        QVERIFY(mask.at<uchar>(100, 100) != 0);
        QVERIFY(mask.at<uchar>(470, 630) == 0);
    }

    // Issue 10: `calibrate --pairs` without --image-size recorded 1280x1024, which made `train`
    // refuse images of any other size. Pairs know no image size: it is recorded as unknown.
    void noImageSize_recordsUnknown_notAnInventedSize() {
        QTemporaryDir dir;
        const QString pairs = dir.filePath("pairs.csv"), cal_path = dir.filePath("cal.yml");
        writeText(pairs, QByteArray::fromStdString(CalibrationPairsCsv::format(gridPairs())));
        const Run r = runVisguide({"calibrate", "--pairs", pairs, "--out", cal_path});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const Calibration cal = Calibration::load(cal_path.toStdString());
        QCOMPARE(cal.image_width, 0);
        QCOMPARE(cal.image_height, 0);
        // The output lines are those of before.
        const QStringList lines = r.out.split('\n', Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 5);
        QVERIFY(lines[1].startsWith("max_mm ") && lines[2].startsWith("mm_per_px 0.25"));
        QVERIFY(lines[3].startsWith("X_base_vis ") && lines[4].startsWith("wrote "));
    }

    // Pixel pairs measured in the raw images of a distorting lens: with --lens they are
    // undistorted before the fit, which is then as exact as on an ideal camera.
    void lens_pairsUndistortedBeforeTheFit_andRecorded() {
        QTemporaryDir dir;
        const QString pairs = dir.filePath("pairs.csv"), cal_path = dir.filePath("cal.yml");
        const QString lens_path = dir.filePath("lens.yml");
        visguide::LensModel lens;
        lens.camera_matrix = cv::Matx33d(1066, 0, 650.5, 0, 1066.2, 505.25, 0, 0, 1);
        lens.distortion = {-0.28, 0.05, 0.001, -0.0005, 0.1};
        lens.image_width = 1280;
        lens.image_height = 1024;
        lens.save(lens_path.toStdString());
        std::vector<CalibrationPair> raw = gridPairs(6);  // uv here: where an ideal camera sees it
        std::vector<cv::Point2d> ideal;
        for (const auto& p : raw) ideal.emplace_back(p.uv.x(), p.uv.y());
        const std::vector<cv::Point2d> seen = lens.distortPoints(ideal);
        for (size_t i = 0; i < raw.size(); ++i) raw[i].uv = {seen[i].x, seen[i].y};
        writeText(pairs, QByteArray::fromStdString(CalibrationPairsCsv::format(raw)));

        const Run with_lens =
            runVisguide({"calibrate", "--pairs", pairs, "--out", cal_path, "--lens", lens_path});
        QVERIFY2(with_lens.code == 0, qPrintable(with_lens.err));
        const Calibration cal = Calibration::load(cal_path.toStdString());
        QVERIFY2(cal.rms_mm < 1e-4, qPrintable(QString::number(cal.rms_mm)));
        QVERIFY(cal.lens.has_value());
        QVERIFY(*cal.lens == lens);
        QCOMPARE(cal.image_width, 1280);
        QCOMPARE(cal.image_height, 1024);
        const Eigen::Vector2d corner(seen.back().x, seen.back().y);
        QVERIFY((cal.pixelToBase(cal.lens->undistortPoint(corner)) - raw.back().xy).norm() < 1e-4);
        const QStringList lines = with_lens.out.split('\n', Qt::SkipEmptyParts);
        QVERIFY2(lines[0].startsWith("rms_mm 0.0000 (36 pairs, similarity"), qPrintable(lines[0]));
        QVERIFY2(with_lens.out.contains("\nlens 1280x1024, fx 1066.00"), qPrintable(with_lens.out));

        // The same raw pairs without the lens: the distortion is left in the residuals.
        const Run without = runVisguide({"calibrate", "--pairs", pairs, "--out", cal_path});
        QVERIFY2(without.code == 0, qPrintable(without.err));
        const Calibration plain = Calibration::load(cal_path.toStdString());
        QVERIFY2(plain.rms_mm > 1.0, qPrintable(QString::number(plain.rms_mm)));
        QVERIFY(!plain.lens.has_value());

        // A lens fixes the image size; a different --image-size is refused, nothing written.
        QFile::remove(cal_path);
        const Run clash = runVisguide({"calibrate", "--pairs", pairs, "--out", cal_path, "--lens",
                                       lens_path, "--image-size", "640,480"});
        QCOMPARE(clash.code, 2);
        QVERIFY2(clash.err.contains("disagrees with the lens") && clash.err.count('\n') == 1,
                 qPrintable(clash.err));
        QVERIFY(!QFile::exists(cal_path));

        // Pairs beyond the lens's image (another camera's, or another resolution's): refused.
        visguide::LensModel small = lens;
        small.image_width = 640;
        small.image_height = 480;
        small.save(lens_path.toStdString());
        const Run outside =
            runVisguide({"calibrate", "--pairs", pairs, "--out", cal_path, "--lens", lens_path});
        QCOMPARE(outside.code, 2);
        QVERIFY2(outside.err.contains("is outside the 640x480 image of the lens") &&
                     outside.err.count('\n') == 1,
                 qPrintable(outside.err));
        QVERIFY(!QFile::exists(cal_path));
    }

    void noRoi_isTheWholeImage_andPrintsNoRoiLine() {
        QTemporaryDir dir;
        const QString pairs = dir.filePath("pairs.csv"), cal_path = dir.filePath("cal.yml");
        writeText(pairs, QByteArray::fromStdString(CalibrationPairsCsv::format(gridPairs())));
        const Run r = runVisguide({"calibrate", "--pairs", pairs, "--out", cal_path});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(!r.out.contains("roi"), qPrintable(r.out));
        QVERIFY(Calibration::load(cal_path.toStdString()).roi.isWholeImage());
        QFile f(cal_path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QVERIFY(!f.readAll().contains("roi_polygon"));
    }

    // Starting visguide costs most of a second (loading the libraries), so the bad-input runs
    // are all started at once here and the rows below check what each one did.
    void initTestCase() {
        for (const BadCase& c : badCases()) {
            auto job = std::make_unique<BadRun>();
            QVERIFY(job->dir.isValid());
            const QString pairs = job->dir.filePath("pairs.csv");
            job->cal_path = job->dir.filePath("cal.yml");
            if (!c.csv.isNull()) writeText(pairs, c.csv);
            QStringList args{"calibrate"};
            for (const QString& a : c.extra)
                args << (a == "PAIRS" ? pairs : a == "OUT" ? job->cal_path : a);
            job->process.start(QStringLiteral(VISGUIDE_CLI), args);
            bad_runs_.push_back(std::move(job));
        }
        for (auto& job : bad_runs_) job->run = finish(job->process);
    }

    void badInput_exits2WithOneLineAndWritesNothing_data() {
        QTest::addColumn<int>("index");
        const auto cases = badCases();
        for (int i = 0; i < static_cast<int>(cases.size()); ++i)
            QTest::newRow(qPrintable(cases[i].name)) << i;
    }
    void badInput_exits2WithOneLineAndWritesNothing() {
        QFETCH(int, index);
        const BadCase c = badCases()[index];
        const BadRun& job = *bad_runs_[index];
        const Run& r = job.run;
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.endsWith('\n') && r.err.count('\n') == 1, qPrintable(r.err));
        QVERIFY2(r.err.contains(c.fragment), qPrintable(r.err));
        QVERIFY2(r.out.isEmpty(), qPrintable(r.out));
        QVERIFY(!QFile::exists(job.cal_path));
        // Nothing else either (no temporary left behind).
        QCOMPARE(QDir(job.dir.path()).entryList(QDir::Files | QDir::Hidden).size(),
                 c.csv.isNull() ? 0 : 1);
    }

    void outEqualToPairs_isRefusedAndThePairsKept() {
        QTemporaryDir dir;
        const QString pairs = dir.filePath("pairs.csv");
        const QByteArray csv = QByteArray::fromStdString(CalibrationPairsCsv::format(gridPairs()));
        writeText(pairs, csv);
        const Run r = runVisguide({"calibrate", "--pairs", pairs, "--out", pairs});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.count('\n') == 1, qPrintable(r.err));
        QFile f(pairs);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), csv);
    }

    void badInput_leavesExistingCalibrationUntouched() {
        QTemporaryDir dir;
        const QString pairs = dir.filePath("pairs.csv"), cal_path = dir.filePath("cal.yml");
        writeText(pairs, "u,v,x,y\n0,0,1,2\n");
        writeText(cal_path, "previous calibration");
        const Run r = runVisguide({"calibrate", "--pairs", pairs, "--out", cal_path});
        QCOMPARE(r.code, 2);
        QFile f(cal_path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), QByteArray("previous calibration"));
    }

    void unwritableOut_failsWithoutPartialFile() {
        QTemporaryDir dir;
        const QString pairs = dir.filePath("pairs.csv");
        writeText(pairs, QByteArray::fromStdString(CalibrationPairsCsv::format(gridPairs())));
        const QString cal_path = dir.filePath("no-such-dir/cal.yml");
        const Run r = runVisguide({"calibrate", "--pairs", pairs, "--out", cal_path});
        QVERIFY(r.code != 0);
        QVERIFY2(r.err.contains(cal_path) && r.err.count('\n') == 1, qPrintable(r.err));
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 1);
    }
};

QTEST_GUILESS_MAIN(CalibrateCommandTest)
#include "CalibrateCommandTest.moc"
