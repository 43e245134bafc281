#pragma once
// StudioSettings: the operator's choices the Studio remembers between sessions (QSettings, UI
// state only, as Qt's application example keeps it): the teach box's jog step and the conveyor
// page's run settings. Every read has a default, and a stored value the Studio would refuse (a
// step it does not offer, a run setting out of range: an edited or old settings file) gives the
// default instead, so a bad file never reaches the engine. Window layout and overlays stay with
// MainWindow.
#include <QVector>

#include "ConveyorRunRequest.h"

class QSettings;

namespace visguide::ui {

class StudioSettings {
  public:
    // The jog step last chosen, if it is one of `offered`, else `fallback`.
    static double jogStep(const QSettings& s, const QVector<double>& offered, double fallback);
    static void setJogStep(QSettings& s, double step);

    // The conveyor page's settings last used; any field missing or refused takes its default
    // (ConveyorRunRequest's own), and paces other than `offered_paces` too.
    static ConveyorRunRequest conveyorRequest(const QSettings& s,
                                              const QVector<double>& offered_paces);
    static void setConveyorRequest(QSettings& s, const ConveyorRunRequest& r);
};

}  // namespace visguide::ui
