#pragma once
// JogKeyGate: decides when the pendant's single keys (jog, gripper, HERE, MOVE safe, mode) may
// act, as on a real teach pendant: only while keyboard focus is in one of its zones (the teach
// box, the camera view) or while the operator has switched "jog keys everywhere" on. Text entry
// (line edits, spin boxes, editable combo boxes, text editors) always keeps its keys, toggle or
// not, so typing a MOVE location never jogs. Everywhere else -- the model library's tree, a
// focused "Batch run" button -- the widget keeps its own keys and the robot does not move.
//
// The gate enables and disables the QShortcuts registered with it: a disabled shortcut does not
// take the key, so the focused widget gets it.
#include <QObject>
#include <QPointer>
#include <QString>
#include <QVector>

class QShortcut;
class QWidget;

namespace visguide::ui {

class JogKeyGate : public QObject {
    Q_OBJECT
  public:
    explicit JogKeyGate(QObject* parent = nullptr);

    // Focus anywhere inside `zone` makes the keys live.
    void addZone(QWidget* zone);
    // `what` says what the key does, for the shortcut list (Help > Keyboard shortcuts).
    void addShortcut(QShortcut* shortcut, const QString& what);

    bool isLive() const { return live_; }
    bool everywhere() const { return everywhere_; }
    // Whether keys would be live with this widget focused (nullptr: no focus).
    bool liveFor(const QWidget* focus) const;

    struct Entry {
        QPointer<QShortcut> shortcut;
        QString what;
    };
    const QVector<Entry>& shortcuts() const { return shortcuts_; }

  public slots:
    void setEverywhere(bool on);
    void update();

  signals:
    void liveChanged(bool live);
    void everywhereChanged(bool on);

  private:
    QVector<QPointer<QWidget>> zones_;
    QVector<Entry> shortcuts_;
    bool everywhere_ = false;
    bool live_ = false;
};

}  // namespace visguide::ui
