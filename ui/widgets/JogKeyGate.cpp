#include "widgets/JogKeyGate.h"

#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QShortcut>
#include <QTextEdit>
#include <QWidget>

namespace visguide::ui {

namespace {
// Widgets the operator types into: they keep every key, whatever the gate says.
bool isTextEntry(const QWidget* w) {
    if (qobject_cast<const QLineEdit*>(w) || qobject_cast<const QAbstractSpinBox*>(w)) return true;
    if (const auto* c = qobject_cast<const QComboBox*>(w)) return c->isEditable();
    if (const auto* t = qobject_cast<const QTextEdit*>(w)) return !t->isReadOnly();
    if (const auto* t = qobject_cast<const QPlainTextEdit*>(w)) return !t->isReadOnly();
    return false;
}
}  // namespace

JogKeyGate::JogKeyGate(QObject* parent) : QObject(parent) {
    connect(qApp, &QApplication::focusChanged, this, &JogKeyGate::update);
}

void JogKeyGate::addZone(QWidget* zone) {
    zones_.push_back(zone);
    update();
}

void JogKeyGate::addShortcut(QShortcut* shortcut, const QString& what) {
    shortcuts_.push_back({shortcut, what});
    shortcut->setEnabled(live_);
}

bool JogKeyGate::liveFor(const QWidget* focus) const {
    if (focus && isTextEntry(focus)) return false;
    if (everywhere_) return true;
    if (!focus) return false;
    for (const auto& z : zones_)
        if (z && (z == focus || z->isAncestorOf(focus))) return true;
    return false;
}

void JogKeyGate::setEverywhere(bool on) {
    if (on == everywhere_) return;
    everywhere_ = on;
    emit everywhereChanged(on);
    update();
}

void JogKeyGate::update() {
    const bool live = liveFor(QApplication::focusWidget());
    for (const auto& e : shortcuts_)
        if (e.shortcut) e.shortcut->setEnabled(live);
    if (live == live_) return;
    live_ = live;
    emit liveChanged(live);
}

}  // namespace visguide::ui
