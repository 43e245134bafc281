// The model library's file commands for an operator (issue 13) through the real window: File >
// New database (by its shortcut and its own file dialog) makes and opens an empty database and
// refuses an existing file, the open database included, without touching it; Export is one undo
// step that removes only the file it wrote (or gives an overwritten file its old contents back);
// closing the window, or opening another database, asks first while a delete's undo would be lost.
#include <QAbstractButton>
#include <QApplication>
#include <QCryptographicHash>
#include <QFile>
#include <QFileDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>
#include <QTreeView>
#include <QUndoStack>
#include <QtTest>

#include "StudioSession.h"
#include "models/ClassTreeModel.h"
#include "store/ModelDatabase.h"
#include "widgets/MainWindow.h"
#include "widgets/ModelLibraryWidget.h"

using namespace visguide;
using namespace visguide::ui;

namespace {
QByteArray sha(const QString& file) {
    QFile f(file);
    if (!f.open(QIODevice::ReadOnly)) return {};
    return QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256).toHex();
}
QByteArray contents(const QString& file) {
    QFile f(file);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}
void writeFile(const QString& file, const QByteArray& bytes) {
    QFile f(file);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(bytes);
}
}  // namespace

class StudioModelLibraryTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    std::unique_ptr<StudioSession> s_;
    std::unique_ptr<MainWindow> w_;
    QStringList boxes_;  // the text of every message box the operator answered

    // Answers the modal dialogs the next action opens, from the event loop they run: a file
    // dialog gets `path` typed into its name box and Enter; a message box is answered with the
    // button named `button` (or its default button).
    void answerDialogs(const QString& path, const QString& button = QString()) {
        QTimer::singleShot(0, this, [this, path, button] {
            for (int i = 0; i < 250; ++i) {
                QWidget* modal = QApplication::activeModalWidget();
                if (auto* d = qobject_cast<QFileDialog*>(modal)) {
                    auto* edit = d->findChild<QLineEdit*>("fileNameEdit");
                    if (!edit) return;
                    edit->setText(path);
                    QTest::keyClick(edit, Qt::Key_Return);
                    answerDialogs(QString(), button);  // a refusal's message box may follow
                    return;
                }
                if (auto* b = qobject_cast<QMessageBox*>(modal)) {
                    boxes_ << b->text();
                    QAbstractButton* which = button.isEmpty()
                                                 ? b->defaultButton()
                                                 : b->findChild<QAbstractButton*>(button);
                    if (!which) which = b->buttons().value(0);
                    QTest::mouseClick(which, Qt::LeftButton);
                    return;
                }
                QTest::qWait(20);
            }
        });
    }
    void ctrl(Qt::Key key) {
        QApplication::setActiveWindow(w_.get());
        QTest::keyClick(w_.get(), key, Qt::ControlModifier);
    }

  private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QApplication::setAttribute(Qt::AA_DontUseNativeDialogs);
        QVERIFY(dir_.isValid());
        // The sample database: classes with grips to export and delete.
        const QString db = dir_.filePath("models.db");
        QVERIFY(QFile::copy(QStringLiteral(VISGUIDE_SAMPLES_DIR) + "/cell/models.db", db));
        QFile(db).setPermissions(QFile::ReadOwner | QFile::WriteOwner);
        s_ = std::make_unique<StudioSession>(db);
        QVERIFY(s_->hasClass("LIG"));
        w_ = std::make_unique<MainWindow>(s_.get());
        w_->resize(1280, 800);
        w_->show();
        QVERIFY(QTest::qWaitForWindowExposed(w_.get()));
        QApplication::setActiveWindow(w_.get());
        QVERIFY(QTest::qWaitForWindowActive(w_.get()));
    }

    void init() {
        boxes_.clear();
        QApplication::setActiveWindow(w_.get());
        QVERIFY(QTest::qWaitForWindowActive(w_.get()));
    }

    // Ctrl+N, a new name in the dialog: an empty database, opened, named in the title; the old
    // one keeps its classes. The session alone refuses the same as the window does.
    void newDatabase_byShortcut_opensAnEmptyOne_titleNamesIt() {
        const QString old_db = s_->databasePath();
        const QString fresh = dir_.filePath("fresh.db");
        QSignalSpy changed(s_.get(), &StudioSession::databaseChanged);
        answerDialogs(fresh);
        ctrl(Qt::Key_N);
        QCOMPARE(changed.count(), 1);
        QCOMPARE(s_->databasePath(), fresh);
        QVERIFY(QFile::exists(fresh));
        QVERIFY(s_->classes().isEmpty());
        QVERIFY2(w_->windowTitle().startsWith("fresh.db"), qPrintable(w_->windowTitle()));
        QVERIFY(boxes_.isEmpty());
        // Back to the sample database through the session: its classes are all there.
        QString error;
        QVERIFY2(s_->openDatabase(old_db, &error), qPrintable(error));
        QVERIFY(s_->hasClass("LIG") && s_->hasClass("COIN"));
        QVERIFY2(w_->windowTitle().startsWith("models.db"), qPrintable(w_->windowTitle()));
    }

    void newDatabase_existingFile_isRefusedAndNothingChanges_data() {
        QTest::addColumn<QString>("name");
        QTest::addColumn<QString>("said");
        QTest::newRow("the open database") << "models.db"
                                           << "is the open database";
        QTest::newRow("another database") << "fresh.db"
                                          << "exists already";
        QTest::newRow("any other file") << "notes.txt"
                                        << "exists already";
    }
    void newDatabase_existingFile_isRefusedAndNothingChanges() {
        QFETCH(QString, name);
        QFETCH(QString, said);
        const QString path = dir_.filePath(name);
        if (!QFile::exists(path)) writeFile(path, "not a database\n");
        const QByteArray before = sha(path);
        const QByteArray open_before = sha(s_->databasePath());
        const QString open = s_->databasePath();
        QSignalSpy changed(s_.get(), &StudioSession::databaseChanged);
        QSignalSpy refused(s_.get(), &StudioSession::refused);
        answerDialogs(path);
        ctrl(Qt::Key_N);
        QCOMPARE(changed.count(), 0);
        QCOMPARE(s_->databasePath(), open);
        QCOMPARE(sha(path), before);
        QCOMPARE(sha(open), open_before);
        QCOMPARE(refused.count(), 1);
        const QString why = refused.first().first().toString();
        QVERIFY2(why.contains(said) && !why.contains('\n'), qPrintable(why));
        QCOMPARE(boxes_.size(), 1);  // and told in a box, which the operator closed
        QVERIFY2(boxes_.first().contains(said), qPrintable(boxes_.first()));
        QVERIFY(s_->hasClass("LIG"));
        // The same rule without the window.
        QString error;
        QVERIFY(!s_->newDatabase(path, &error));
        QVERIFY2(error.contains(said), qPrintable(error));
        QVERIFY(!s_->newDatabase(dir_.filePath("no-such-folder/x.db"), &error));
        QVERIFY(!QFile::exists(dir_.filePath("no-such-folder")));
    }

    // Export, Ctrl+Z: the file it wrote is gone; Ctrl+Shift+Z writes it again, the same bytes.
    void export_undoRemovesTheFileItWrote_redoWritesItAgain() {
        ModelLibraryWidget* lib = w_->library();
        w_->showPage("library");
        lib->selectClass("TE");
        const QString file = dir_.filePath("te.json");
        QVERIFY(!QFile::exists(file));
        const int count = s_->undoStack()->count();
        answerDialogs(file);
        QTest::mouseClick(lib->findChild<QPushButton*>("exportClassButton"), Qt::LeftButton);
        QVERIFY(QFile::exists(file));
        QCOMPARE(s_->undoStack()->count(), count + 1);
        const QByteArray written = contents(file);
        QVERIFY(written.contains("\"TE\""));
        QVERIFY2(lib->messageLabel()->text().contains("Exported"),
                 qPrintable(lib->messageLabel()->text()));
        ctrl(Qt::Key_Z);
        QVERIFY(!QFile::exists(file));
        QVERIFY(s_->hasClass("TE"));  // the database is not touched by an export's undo
        s_->undoStack()->redo();
        QCOMPARE(contents(file), written);
        // An export onto the open database is refused, and nothing is on the stack.
        QString error;
        const QByteArray db = sha(s_->databasePath());
        QVERIFY(!s_->exportClass("TE", s_->databasePath(), &error));
        QVERIFY2(error.contains("open database"), qPrintable(error));
        QCOMPARE(sha(s_->databasePath()), db);
        QCOMPARE(s_->undoStack()->count(), count + 1);
    }

    // Undo of an export that overwrote a file gives that file its old contents; a file changed
    // since the export is not the export's any more and is left as it is.
    void export_undo_restoresAnOverwrittenFile_leavesAChangedOne() {
        const QString file = dir_.filePath("mine.json");
        writeFile(file, "the operator's own notes\n");
        QString error;
        QVERIFY2(s_->exportClass("COIN", file, &error), qPrintable(error));
        QVERIFY(contents(file).contains("\"COIN\""));
        s_->undoStack()->undo();
        QCOMPARE(contents(file), QByteArray("the operator's own notes\n"));

        const QString other = dir_.filePath("coin.json");
        QVERIFY2(s_->exportClass("COIN", other, &error), qPrintable(error));
        writeFile(other, "edited after the export\n");
        QSignalSpy messages(s_.get(), &StudioSession::message);
        s_->undoStack()->undo();
        QCOMPARE(contents(other), QByteArray("edited after the export\n"));
        QVERIFY(!messages.isEmpty());
        QVERIFY2(messages.last().first().toString().contains("changed since"),
                 qPrintable(messages.last().first().toString()));
    }

    // A delete asks nothing (Edit > Undo brings the class back); closing while that undo would be
    // lost asks: Cancel keeps the window open and the undo; with the delete undone, nothing asks.
    void close_withADeleteOnTheStack_asksFirst() {
        ModelLibraryWidget* lib = w_->library();
        w_->showPage("library");
        lib->selectClass("LA");
        QTest::mouseClick(lib->deleteButton(), Qt::LeftButton);
        QVERIFY(!s_->hasClass("LA"));
        QVERIFY(boxes_.isEmpty());  // the delete itself asked nothing
        QCOMPARE(s_->deletesLostWithUndo(), QStringList{"LA"});

        answerDialogs(QString(), "undoLossCancel");
        QVERIFY(!w_->close());
        QCOMPARE(boxes_.size(), 1);
        QVERIFY2(boxes_.first().contains("LA"), qPrintable(boxes_.first()));
        QVERIFY(w_->isVisible());
        // Opening another database would lose it too: asked, Cancel, nothing opened.
        const QString open = s_->databasePath();
        answerDialogs(QString(), "undoLossCancel");
        ctrl(Qt::Key_N);
        QCOMPARE(boxes_.size(), 2);
        QCOMPARE(s_->databasePath(), open);

        ctrl(Qt::Key_Z);  // the undo is still there
        QVERIFY(s_->hasClass("LA"));
        QVERIFY(s_->deletesLostWithUndo().isEmpty());
        QVERIFY(w_->close());  // nothing to lose: closes without asking
        QCOMPARE(boxes_.size(), 2);
        QVERIFY(!w_->isVisible());

        w_->show();
        QVERIFY(QTest::qWaitForWindowExposed(w_.get()));
        s_->deleteClass("LA");
        answerDialogs(QString(), "undoLossGoOn");
        QVERIFY(w_->close());
        QCOMPARE(boxes_.size(), 3);
        QVERIFY(!s_->hasClass("LA"));
    }
};

QTEST_MAIN(StudioModelLibraryTest)
#include "StudioModelLibraryTest.moc"
