// The mission document: the one owner of the plan the window edits, shows and flies. It holds the
// script (start configuration, steps with their options), the current step and the selected
// steps, and what follows from them, computed once per change by core: the replay (each step's
// resolution or refusal, its phases and magnet assignments, the configuration before and after it)
// and the command schedule. Every edit goes through the undo stack with a name; navigation (the
// current step) and the step selection do not. No widgets and no GL, so tests drive it directly.
#pragma once

#include "evmc/model/project.h"

#include "evmc/core/command_schedule.h"
#include "evmc/core/maneuver.h"
#include "evmc/core/replay.h"

#include <QObject>
#include <QString>
#include <QUndoStack>

#include <set>

namespace evmc::app {

class Document : public QObject {
    Q_OBJECT
public:
    explicit Document(QObject* parent = nullptr);

    const core::Script& script() const { return script_; }
    int stepCount() const { return int(script_.steps.size()); }
    // 0..stepCount(): the configuration shown is the one before this step (after the one before).
    int currentStep() const { return current_; }
    // The configuration before the current step.
    const core::Lattice& lattice() const { return lattice_; }
    const core::Lattice& start() const { return start_; }
    const std::set<int>& selectedSteps() const { return selection_; }
    // The project as saved: the script, the configuration shown, the current step.
    Project project() const;
    QUndoStack* undoStack() { return &undo_; }

    // What follows from the script, computed once per change (core::replay past refusals).
    const core::ReplayResult& replay() const { return replay_; }
    // The replayed step k (nullptr when k is illegal or out of range).
    const core::ReplayStep* replayStep(int k) const;
    // Why step k is illegal (nullptr when it is legal).
    const core::Refusal* refusal(int k) const;
    int firstIllegalStep() const { return replay_.failed_index; }
    // The commands of every step before the first illegal one (core::commandSchedule).
    const core::ScheduleResult& schedule() const { return schedule_; }
    // The configuration before step k (k = stepCount(): after the last).
    core::Lattice configurationBefore(int k) const;
    // How often the replay was computed (tests check one per change).
    int replayCount() const { return replayCount_; }
    // "Pivot of cube 4" etc., for lists and undo names.
    static QString maneuverName(core::ManeuverKind kind, int cube);
    QString stepName(int k) const;

    QString filePath() const { return path_; }
    bool isModified() const { return !undo_.isClean() || dirtyWithoutUndo_; }
    // A note from the last reset (a saved configuration that the script does not lead to).
    QString loadNote() const { return loadNote_; }

    // Replaces everything (new, open, a built-in script); clears the undo stack.
    void reset(const Project& p, const QString& path, bool modified = false);
    void setFilePath(const QString& path);
    void markSaved();

    // Navigation and selection (not edits). `animate`: a view may show the maneuver run.
    void setCurrentStep(int k, bool animate = false);
    void setSelectedSteps(const std::set<int>& steps);

    // A maneuver on the configuration shown that the script does not hold (recording off): its
    // resolution and, when legal, its magnets under the script's timing.
    struct Preview {
        core::Resolution resolution;
        core::MagnetPlan magnets;
    };
    Preview previewManeuver(const core::ManeuverRequest& request) const;

    // Edits. Each returns an empty string when done (one named undo command), otherwise why not.
    // Recording: resolves the request on the current configuration and, when legal, inserts it
    // as the current step (after the one shown) and moves on past it.
    core::Resolution recordManeuver(const core::ManeuverRequest& request);
    QString insertStep(int at, const core::ScriptStep& step);
    QString deleteSteps(const std::set<int>& steps);
    QString duplicateSteps(const std::set<int>& steps);
    // Moves the steps one place up (delta -1) or down (+1), as a block.
    QString moveSteps(const std::set<int>& steps, int delta);
    // Moves one step to another place (a drag in the list).
    QString moveStepTo(int from, int to);
    // Any new order (order[k] = the old index of the step that goes to place k): a drag of several.
    QString reorderSteps(const std::vector<int>& order);
    QString setStepOptions(int k, double pause_s, const core::StepOptions& options);
    // A wait before step k (k = stepCount(): nothing follows, refused).
    QString insertWait(int k, double seconds);
    QString replaceScript(const core::Script& script, const QString& undoText);
    // The start configuration: only at step 0.
    QString addCube(const core::Vec3i& cell);
    QString removeCubes(const std::set<int>& ids);
    QString moveCubes(const std::set<int>& ids, const core::Vec3i& offset);
    // The configuration shown becomes the start; the steps before the current one go.
    QString makeCurrentTheStart();

    // Used by the undo command.
    void setState(const core::Script& script, int current, const std::set<int>& selection, int firstChanged,
                  bool startChanged);

signals:
    // The steps from `first` on may have changed (their text, legality, timing).
    void stepsChanged(int first);
    void startChanged();
    // The script was replaced as a whole (new, open).
    void scriptChanged();
    void currentStepChanged(int previous, int current, bool animate);
    void selectionChanged();
    // The configuration shown changed (for whatever reason).
    void latticeChanged();
    void fileChanged();
    void modifiedChanged(bool modified);

private:
    void recompute();
    QString startEditRefusal() const;
    QString pushScript(core::Script after, int currentAfter, std::set<int> selectionAfter, int firstChanged,
                       const QString& text);

    core::Script script_;
    core::Lattice start_;
    core::Lattice lattice_;
    int current_ = 0;
    std::set<int> selection_;
    core::ReplayResult replay_;
    core::ScheduleResult schedule_;
    std::vector<int> ranIndex_; // step -> index into replay_.steps, or -1
    int replayCount_ = 0;
    QUndoStack undo_;
    QString path_;
    QString loadNote_;
    bool dirtyWithoutUndo_ = false;
};

} // namespace evmc::app
