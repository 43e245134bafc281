// visguide-studio [--db FILE] [--cell CELL.json] [--screenshot FILE [--page NAME]]
//   --db FILE          the model database (default: the last one used, else visguide-models.db
//                      in the application data folder)
//   --cell CELL.json   the simulated cell (default: the built-in sample cell, samples/cell/
//                      cell.json, the one `visguide run` uses); a bad file is exit 2
//   --screenshot FILE  render the main window offscreen on the sample cell into FILE and exit
//                      (with the settings of a first start: the operator's are not read or written)
//   --page NAME        with --screenshot: bring a page to the front first (teach, library,
//                      calibration, run, conveyor); "conveyor" plays a short fast run and is
//                      captured live, half-way through, on a frame with both a chosen grip and
//                      a "no clear grip" in view
// Exit 0 on success, 2 on bad arguments, 1 when the cell or database cannot be opened.
#include <QApplication>
#include <QComboBox>
#include <QCommandLineParser>
#include <QDir>
#include <QDoubleSpinBox>
#include <QEventLoop>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>
#include <QStringList>
#include <QTemporaryDir>
#include <QTimer>
#include <cstdio>

#include "ConveyorRunJob.h"
#include "StudioSession.h"
#include "cellfile/CellFile.h"
#include "cellfile/SampleCellDescription.h"
#include "widgets/ConveyorPage.h"
#include "widgets/MainWindow.h"

namespace {

// Plays a short fast run on the conveyor page and returns once the page shows a frame worth a
// screenshot: past 40 % of the run, with at least one instance given a grip and one with no
// clear grip well inside the image (else the run's last frame). The run is left going; the window's
// destruction cancels it.
void playConveyorForScreenshot(visguide::ui::ConveyorPage* page) {
    using visguide::ui::ConveyorFrame;
    using visguide::ui::ConveyorRunJob;
    page->partsBox()->setValue(40);
    page->seedBox()->setValue(2);
    page->touchingBox()->setValue(0.3);
    page->paceBox()->setCurrentIndex(page->paceBox()->findData(0.0));
    QEventLoop loop;
    bool done = false;
    // Connected after the page's own slot: the page has drawn the frame when this one runs.
    QObject::connect(page->job(), &ConveyorRunJob::frameReady, &loop, [&](const ConveyorFrame& f) {
        const bool halfway = page->progressBar()->value() >= 0.4 * page->progressBar()->maximum();
        int blockedInView = 0;  // a "no clear grip" cross away from the image border
        for (const auto& inst : f.overlay.instances)
            if (inst.blocked && inst.uv_obj.y() > 0.15 * f.image.height() &&
                inst.uv_obj.y() < 0.85 * f.image.height())
                ++blockedInView;
        if (!done && halfway && f.with_grip > 0 && blockedInView > 0) {
            done = true;
            loop.quit();
        }
    });
    QObject::connect(page->job(), &ConveyorRunJob::finished, &loop, [&] {
        done = true;
        loop.quit();
    });
    page->startButton()->click();
    if (!done) loop.exec();
}

}  // namespace

int main(int argc, char** argv) {
    // Arguments are checked before any platform plugin loads, so a bad option is exit 2 even
    // without a display.
    QStringList args;
    for (int i = 0; i < argc; ++i) args << QString::fromLocal8Bit(argv[i]);
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "VisGuide Studio: teach grasping models on the simulated cell.");
    parser.addHelpOption();
    QCommandLineOption dbOpt("db", "Model database file.", "FILE");
    QCommandLineOption shotOpt("screenshot", "Render the main window to FILE and exit.", "FILE");
    QCommandLineOption pageOpt(
        "page",
        "With --screenshot: the page in front (teach, library, calibration, run, conveyor; "
        "conveyor is captured during a short live run).",
        "NAME");
    QCommandLineOption cellOpt("cell", "Cell file (default: the sample cell).", "CELL.json");
    parser.addOption(dbOpt);
    parser.addOption(cellOpt);
    parser.addOption(shotOpt);
    parser.addOption(pageOpt);
    if (!parser.parse(args)) {
        std::fprintf(stderr, "visguide-studio: %s\n", qPrintable(parser.errorText()));
        return 2;
    }
    if (parser.isSet("help")) {
        std::printf("%s", qPrintable(parser.helpText()));
        return 0;
    }
    if (!parser.positionalArguments().isEmpty()) {
        std::fprintf(stderr, "visguide-studio: unexpected argument '%s'\n",
                     qPrintable(parser.positionalArguments().first()));
        return 2;
    }
    const QString page = parser.value(pageOpt);
    const QStringList pages = {"teach", "library", "calibration", "run", "conveyor"};
    if (parser.isSet(pageOpt) && (!pages.contains(page) || !parser.isSet(shotOpt))) {
        std::fprintf(stderr, "visguide-studio: --page takes one of %s, with --screenshot\n",
                     qPrintable(pages.join(", ")));
        return 2;
    }
    visguide::CellDescription cell = visguide::sampleCellDescription();
    if (parser.isSet(cellOpt)) {
        try {
            cell = visguide::CellFile::load(parser.value(cellOpt).toStdString());
        } catch (const visguide::CellFileError& e) {
            std::fprintf(stderr, "visguide-studio: --cell: %s\n", e.what());
            return 2;
        }
    }
    // With no display at all, run offscreen and leave a screenshot instead of failing.
    QString shotFile = parser.value(shotOpt);
    const bool noDisplay =
        qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY");
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") && (!shotFile.isEmpty() || noDisplay)) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
        if (shotFile.isEmpty()) {
            shotFile = "visguide-studio.png";
            std::fprintf(stderr, "visguide-studio: no display; rendering offscreen into %s\n",
                         qPrintable(shotFile));
        }
    }
    QApplication app(argc, argv);
    QApplication::setOrganizationName("VisGuide");
    QApplication::setApplicationName("VisGuide Studio");

    QString db = parser.value(dbOpt);
    if (db.isEmpty()) db = QSettings().value("lastDatabase", QString()).toString();
    if (db.isEmpty()) {
        const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
        QDir().mkpath(dir);
        db = dir + "/visguide-models.db";
    }

    // A screenshot shows the Studio as it first starts, whatever the operator chose last (jog
    // step, conveyor settings, window layout), and leaves the operator's settings untouched.
    QTemporaryDir shotSettings;
    if (!shotFile.isEmpty())
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, shotSettings.path());

    std::unique_ptr<visguide::ui::StudioSession> session;
    try {
        session = std::make_unique<visguide::ui::StudioSession>(db, cell);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "visguide-studio: cannot open the cell with database %s: %s\n",
                     qPrintable(db), e.what());
        return 1;
    }
    visguide::ui::MainWindow window(session.get());

    if (!shotFile.isEmpty()) {
        const QString file = shotFile;
        window.resize(1280, 800);  // the README's screenshots: the layout at 1280x800
        window.show();
        QApplication::processEvents();
        if (!page.isEmpty()) {
            window.showPage(page);
            QApplication::processEvents();
        }
        if (page == "conveyor") playConveyorForScreenshot(window.conveyorPage());
        if (!window.grab().save(file)) {
            std::fprintf(stderr, "visguide-studio: cannot write screenshot %s\n", qPrintable(file));
            return 1;
        }
        std::printf("%s\n", qPrintable(file));
        return 0;
    }
    window.show();
    return app.exec();
}
