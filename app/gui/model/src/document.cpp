#include "evmc/model/document.h"

#include <QCoreApplication>
#include <QUndoCommand>

namespace evmc::app {

namespace {

// Every change is a swap between two complete states: simple, obviously reversible, and cheap
// enough (a 10,000-cube lattice copies in well under a millisecond).
class StateCommand : public QUndoCommand {
public:
    StateCommand(Document* doc, core::Lattice before, core::Lattice after, int stepBefore, int stepAfter, const QString& text)
        : QUndoCommand(text), doc_(doc), before_(std::move(before)), after_(std::move(after)), stepBefore_(stepBefore),
          stepAfter_(stepAfter)
    {
    }
    void undo() override { doc_->setState(before_, stepBefore_); }
    void redo() override { doc_->setState(after_, stepAfter_); }

private:
    Document* doc_;
    core::Lattice before_, after_;
    int stepBefore_, stepAfter_;
};

} // namespace

Document::Document(QObject* parent) : QObject(parent)
{
    connect(&undo_, &QUndoStack::cleanChanged, this, [this](bool) { emit modifiedChanged(isModified()); });
}

void Document::reset(const Project& p, const QString& path, bool modified)
{
    undo_.clear();
    project_ = p;
    path_ = path;
    dirtyWithoutUndo_ = modified;
    emit scriptChanged();
    emit latticeChanged();
    emit fileChanged();
    emit modifiedChanged(isModified());
}

void Document::setFilePath(const QString& path)
{
    path_ = path;
    emit fileChanged();
}

void Document::markSaved()
{
    dirtyWithoutUndo_ = false;
    undo_.setClean();
    emit modifiedChanged(false);
}

void Document::setState(const core::Lattice& lattice, int nextStep)
{
    project_.configuration = lattice;
    project_.next_step = nextStep;
    emit latticeChanged();
}

QString Document::addCube(const core::Vec3i& cell)
{
    if (lattice().occupied(cell)) return tr("cell %1 is already occupied").arg(QString::fromStdString(core::toString(cell)));
    if (!lattice().empty() && lattice().faceNeighbourCount(cell) == 0)
        return tr("cell %1 touches no cube face").arg(QString::fromStdString(core::toString(cell)));
    core::Lattice after = lattice();
    core::Cube c;
    c.id = after.nextFreeId();
    c.cell = cell;
    if (after.add(c) != core::Lattice::AddError::None)
        return tr("cell %1 cannot take a cube").arg(QString::fromStdString(core::toString(cell)));
    undo_.push(new StateCommand(this, lattice(), after, nextStep(), nextStep(), tr("Add cube %1").arg(c.id)));
    return {};
}

QString Document::removeCubes(const std::set<int>& ids)
{
    if (ids.empty()) return tr("nothing is selected");
    core::Lattice after = lattice();
    for (int id : ids)
        if (!after.remove(id)) return tr("there is no cube %1").arg(id);
    if (!after.isConnected()) return tr("removing these cubes would split the structure");
    const QString text = ids.size() == 1 ? tr("Remove cube %1").arg(*ids.begin()) : tr("Remove %n cube(s)", nullptr, int(ids.size()));
    undo_.push(new StateCommand(this, lattice(), after, nextStep(), nextStep(), text));
    return {};
}

QString Document::moveCubes(const std::set<int>& ids, const core::Vec3i& offset)
{
    if (ids.empty()) return tr("nothing is selected");
    core::Lattice after = lattice();
    std::vector<core::Cube> moving;
    for (int id : ids) {
        const core::Cube* c = after.find(id);
        if (!c) return tr("there is no cube %1").arg(id);
        moving.push_back(*c);
    }
    for (const auto& c : moving) after.remove(c.id);
    for (auto c : moving) {
        c.cell += offset;
        if (after.add(c) != core::Lattice::AddError::None)
            return tr("cell %1 is occupied").arg(QString::fromStdString(core::toString(c.cell)));
    }
    if (!after.isConnected()) return tr("the moved cubes would not be face-connected to the rest");
    const QString text = tr("Move %n cube(s)", nullptr, int(ids.size()));
    undo_.push(new StateCommand(this, lattice(), after, nextStep(), nextStep(), text));
    return {};
}

core::Resolution Document::performManeuver(const core::ManeuverRequest& request, bool advanceScript)
{
    core::Resolution r = core::resolve(lattice(), request);
    if (!r.ok()) return r;
    core::Lattice after = lattice();
    core::apply(after, *r.maneuver);
    const int stepAfter = advanceScript ? nextStep() + 1 : nextStep();
    const QString text = tr("%1 of cube %2 about %3 %4")
                             .arg(r.maneuver->kind == core::ManeuverKind::Pivot ? tr("Pivot") : tr("Traversal"))
                             .arg(request.cube_id)
                             .arg(QLatin1Char(core::axisName(request.axis)))
                             .arg(QLatin1String(core::directionName(request.direction)));
    undo_.push(new StateCommand(this, lattice(), after, nextStep(), stepAfter, text));
    return r;
}

void Document::resetToScriptStart()
{
    const core::Lattice start = project_.script.initialLattice();
    if (start == lattice() && nextStep() == 0) return;
    undo_.push(new StateCommand(this, lattice(), start, nextStep(), 0, tr("Reset to the script's start")));
}

} // namespace evmc::app
