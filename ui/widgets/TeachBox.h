#pragma once
// TeachBox: the pendant of the simulated SCARA. Jog in world, tool or joint mode with a step
// and a speed, CLOSE (CLOSEI/OPENI/CLOSEI) / OPEN, HERE, move to the safe point; the joints (with
// their limits) and the V+ location are always shown. Keys: arrows X/Y (J1/J2), PgUp/PgDn Z
// (J3), , and . roll (J4), Space close/open, H here, S safe, 1/2/3 world/tool/joint -- live only
// while the teach box or the camera view has keyboard focus, or while "Jog keys everywhere" is
// on (JogKeyGate); the indicator at the top says when they are.
// The jog step is remembered between sessions (StudioSettings).
// "MOVE" takes a V+ location typed as x, y, z, yaw, pitch, roll (DO MOVE TRANS(...)).
#include <QWidget>

class QComboBox;
class QLineEdit;
class QLabel;
class QPushButton;
class QSpinBox;

namespace visguide::ui {

class JogKeyGate;
class StudioSession;

class TeachBox : public QWidget {
    Q_OBJECT
  public:
    explicit TeachBox(StudioSession* session, QWidget* parent = nullptr);

    QPushButton* jogButton(int axis, bool plus) const { return jog_[axis][plus ? 1 : 0]; }
    QPushButton* gripperButton() const { return grip_; }
    QPushButton* hereButton() const { return here_; }
    QPushButton* safeButton() const { return safe_; }
    QPushButton* setSafeButton() const { return setSafe_; }
    QPushButton* jogKeysToggle() const { return everywhere_; }
    QLabel* jogKeysIndicator() const { return indicator_; }
    QComboBox* modeBox() const { return mode_; }
    QComboBox* stepBox() const { return step_; }
    QLabel* locationLabel() const { return location_; }
    QLabel* refusalLabel() const { return refusal_; }
    QLineEdit* moveEdit() const { return move_; }
    JogKeyGate* jogKeys() const { return gate_; }
    double stepSize() const;

  private:
    void jog(int axis, int sign);
    void refresh();
    void relabelAxes();
    void showLive(bool live);

    StudioSession* session_;
    JogKeyGate* gate_;
    QLabel* indicator_;
    QPushButton* everywhere_;
    QComboBox* mode_;
    QComboBox* step_;
    QSpinBox* speed_;
    QPushButton* jog_[4][2];
    QPushButton* grip_;
    QPushButton* here_;
    QPushButton* safe_;
    QPushButton* setSafe_;
    QLabel* joints_;
    QLabel* location_;
    QLabel* refusal_;
    QLineEdit* move_;
};

}  // namespace visguide::ui
