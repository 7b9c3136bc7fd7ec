// The document the window edits: a project (configuration + script), its file, and the undo stack
// through which every edit and every maneuver goes. No widgets and no GL, so tests drive it
// directly.
#pragma once

#include "evmc/model/project.h"

#include "evmc/core/maneuver.h"

#include <QObject>
#include <QString>
#include <QUndoStack>

#include <set>

namespace evmc::app {

class Document : public QObject {
    Q_OBJECT
public:
    explicit Document(QObject* parent = nullptr);

    const core::Lattice& lattice() const { return project_.configuration; }
    const core::Script& script() const { return project_.script; }
    const Project& project() const { return project_; }
    int nextStep() const { return project_.next_step; }
    QUndoStack* undoStack() { return &undo_; }

    QString filePath() const { return path_; }
    bool isModified() const { return !undo_.isClean() || dirtyWithoutUndo_; }

    // Replaces everything (new, open, a built-in script); clears the undo stack.
    void reset(const Project& p, const QString& path, bool modified = false);
    void setFilePath(const QString& path);
    void markSaved();

    // Each returns an empty string when done (and pushes an undo command), otherwise why not.
    QString addCube(const core::Vec3i& cell);
    QString removeCubes(const std::set<int>& ids);
    QString moveCubes(const std::set<int>& ids, const core::Vec3i& offset);
    // Resolves and applies a maneuver request on the current configuration. `advanceScript`: the
    // request is the script's next step, so the step counter moves with it (and back on undo).
    core::Resolution performManeuver(const core::ManeuverRequest& request, bool advanceScript = false);
    // Back to the script's initial configuration (undoable).
    void resetToScriptStart();

    // Used by the undo commands.
    void setState(const core::Lattice& lattice, int nextStep);

signals:
    void latticeChanged();
    void scriptChanged();
    void fileChanged();
    void modifiedChanged(bool modified);

private:
    Project project_;
    QUndoStack undo_;
    QString path_;
    bool dirtyWithoutUndo_ = false;
};

} // namespace evmc::app
