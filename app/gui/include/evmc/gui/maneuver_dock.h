// The Maneuvers dock: the built-in scripts and shapes as buttons, opening a script, the player
// (step, play, pause, stop, reset, speed), the script's maneuvers, and for the current one its
// phases with every magnet assignment (cube, magnet, polarity, duty). A refused step is marked in
// place with its number and the reason.
#pragma once

#include "evmc/model/document.h"

#include "evmc/core/replay.h"

#include <QWidget>

class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QPushButton;
class QTreeWidget;

namespace evmc::app {

class Viewport;

class ManeuverDock : public QWidget {
    Q_OBJECT
public:
    ManeuverDock(Document* document, Viewport* viewport, QWidget* parent = nullptr);

    bool isPlaying() const { return playing_; }
    // The row the list marks as refused (-1 when none), and its text.
    int refusedStep() const { return refusedStep_; }
    QString stepText(int row) const;
    int phaseAssignmentCount() const; // rows under the phases of the shown maneuver

public slots:
    bool step();   // runs the next script step; false when refused or at the end
    void play();
    void pause();
    void stop();
    void reset();
    void setSpeed(double factor);

signals:
    void openBuiltIn(const QString& path);
    void openScriptRequested();
    void speedChanged(double factor);
    void statusMessage(const QString& text);
    // The maneuver the dock shows (its occupancy requirements go to the viewport).
    void currentManeuverChanged(const std::optional<core::ResolvedManeuver>& m);

private:
    void rebuildList();
    void refreshState();
    void showPhases(int row);
    void continuePlaying();

    Document* doc_;
    Viewport* viewport_;
    QListWidget* steps_;
    QTreeWidget* phases_;
    QLabel* phaseTitle_;
    QDoubleSpinBox* speed_;
    QPushButton *stepButton_, *playButton_, *pauseButton_, *stopButton_, *resetButton_;
    core::ReplayResult replay_;
    bool playing_ = false;
    int refusedStep_ = -1;
    QString refusal_;
};

} // namespace evmc::app
