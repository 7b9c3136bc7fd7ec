#include "evmc/model/document.h"

#include <QUndoCommand>

#include <algorithm>

namespace evmc::app {

namespace {

// Every edit is a swap between two complete scripts (with the current step and the selection):
// simple, obviously reversible, and cheap next to the replay that follows it.
class ScriptCommand : public QUndoCommand {
public:
    struct State {
        core::Script script;
        int current = 0;
        std::set<int> selection;
    };
    ScriptCommand(Document* doc, State before, State after, int firstChanged, bool startChanged, const QString& text)
        : QUndoCommand(text), doc_(doc), before_(std::move(before)), after_(std::move(after)), first_(firstChanged),
          startChanged_(startChanged)
    {}
    void undo() override { doc_->setState(before_.script, before_.current, before_.selection, first_, startChanged_); }
    void redo() override { doc_->setState(after_.script, after_.current, after_.selection, first_, startChanged_); }

private:
    Document* doc_;
    State before_, after_;
    int first_;
    bool startChanged_;
};

QString cellText(const core::Vec3i& c) { return QString::fromStdString(core::toString(c)); }

} // namespace

Document::Document(QObject* parent) : QObject(parent)
{
    connect(&undo_, &QUndoStack::cleanChanged, this, [this](bool) { emit modifiedChanged(isModified()); });
    recompute();
}

QString Document::maneuverName(core::ManeuverKind kind, int cube)
{
    return kind == core::ManeuverKind::Pivot ? tr("pivot of cube %1").arg(cube) : tr("traversal of cube %1").arg(cube);
}

QString Document::stepName(int k) const
{
    if (const core::ReplayStep* s = replayStep(k)) return maneuverName(s->maneuver.kind, s->maneuver.cube_id);
    if (k >= 0 && k < stepCount()) return tr("maneuver of cube %1").arg(script_.steps[k].request.cube_id);
    return {};
}

Project Document::project() const
{
    Project p;
    p.script = script_;
    p.configuration = lattice_;
    p.next_step = current_;
    return p;
}

const core::ReplayStep* Document::replayStep(int k) const
{
    if (k < 0 || k >= int(ranIndex_.size()) || ranIndex_[k] < 0) return nullptr;
    return &replay_.steps[ranIndex_[k]];
}

const core::Refusal* Document::refusal(int k) const
{
    for (const auto& r : replay_.refused)
        if (r.index == k) return &r.refusal;
    return nullptr;
}

core::Lattice Document::configurationBefore(int k) const
{
    core::Lattice l = start_;
    for (const core::ReplayStep& s : replay_.steps) {
        if (s.index >= k) break;
        core::apply(l, s.maneuver);
    }
    return l;
}

void Document::recompute()
{
    start_ = script_.initialLattice();
    replay_ = core::replay(script_, true);
    ++replayCount_;
    schedule_ = core::commandSchedule(replay_, replay_.failed_index >= 0 ? replay_.failed_index : stepCount());
    ranIndex_.assign(script_.steps.size(), -1);
    for (std::size_t i = 0; i < replay_.steps.size(); ++i) ranIndex_[replay_.steps[i].index] = int(i);
    current_ = std::clamp(current_, 0, stepCount());
    lattice_ = configurationBefore(current_);
}

void Document::reset(const Project& p, const QString& path, bool modified)
{
    undo_.clear();
    script_ = p.script;
    current_ = std::clamp(p.next_step, 0, int(p.script.steps.size()));
    selection_.clear();
    path_ = path;
    dirtyWithoutUndo_ = modified;
    recompute();
    loadNote_.clear();
    // Older projects could hold a configuration edited apart from the script; the script wins.
    if (!p.configuration.empty() && !(p.configuration == lattice_))
        loadNote_ = tr("The saved configuration is not the one the script leads to at step %1; the script's is shown.")
                        .arg(current_ + 1);
    emit scriptChanged();
    emit startChanged();
    emit stepsChanged(0);
    emit currentStepChanged(current_, current_, false);
    emit selectionChanged();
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

void Document::setCurrentStep(int k, bool animate)
{
    k = std::clamp(k, 0, stepCount());
    if (k == current_) return;
    const int previous = current_;
    // One step on: apply that maneuver; anything else replays the applied steps from the start.
    const core::ReplayStep* s = replayStep(previous);
    if (k == previous + 1 && s)
        core::apply(lattice_, s->maneuver);
    else if (k == previous + 1) {
        // An illegal step changes nothing.
    } else
        lattice_ = configurationBefore(k);
    current_ = k;
    emit currentStepChanged(previous, k, animate);
    emit latticeChanged();
}

void Document::setSelectedSteps(const std::set<int>& steps)
{
    std::set<int> keep;
    for (int k : steps)
        if (k >= 0 && k < stepCount()) keep.insert(k);
    if (keep == selection_) return;
    selection_ = keep;
    emit selectionChanged();
}

void Document::setState(const core::Script& script, int current, const std::set<int>& selection, int firstChanged,
                        bool startChanged)
{
    const int previous = current_;
    const bool selectionChanged_ = selection != selection_;
    script_ = script;
    current_ = current;
    selection_ = selection;
    recompute();
    if (startChanged) emit this->startChanged();
    emit stepsChanged(firstChanged);
    emit currentStepChanged(previous, current_, false);
    if (selectionChanged_) emit selectionChanged();
    emit latticeChanged();
}

QString Document::pushScript(core::Script after, int currentAfter, std::set<int> selectionAfter, int firstChanged,
                             const QString& text)
{
    const bool startChanged = after.cubes != script_.cubes;
    undo_.push(new ScriptCommand(this, {script_, current_, selection_},
                                 {std::move(after), currentAfter, std::move(selectionAfter)}, firstChanged,
                                 startChanged, text));
    return {};
}

Document::Preview Document::previewManeuver(const core::ManeuverRequest& request) const
{
    Preview p;
    p.resolution = core::resolve(lattice_, request);
    if (p.resolution.ok()) p.magnets = core::assignMagnets(lattice_, *p.resolution.maneuver, script_.timing);
    return p;
}

core::Resolution Document::recordManeuver(const core::ManeuverRequest& request)
{
    core::Resolution r = core::resolve(lattice_, request);
    if (!r.ok()) return r;
    core::Script after = script_;
    core::ScriptStep step;
    step.request = request;
    after.steps.insert(after.steps.begin() + current_, step);
    const QString what = maneuverName(r.maneuver->kind, request.cube_id);
    const QString text =
        current_ == stepCount() ? tr("Append %1").arg(what) : tr("Insert %1 as step %2").arg(what).arg(current_ + 1);
    pushScript(std::move(after), current_ + 1, {current_}, current_, text);
    return r;
}

QString Document::insertStep(int at, const core::ScriptStep& step)
{
    if (at < 0 || at > stepCount()) return tr("there is no step %1").arg(at + 1);
    core::Script after = script_;
    after.steps.insert(after.steps.begin() + at, step);
    const QString what = tr("maneuver of cube %1").arg(step.request.cube_id);
    const QString text =
        at == stepCount() ? tr("Append %1").arg(what) : tr("Insert %1 as step %2").arg(what).arg(at + 1);
    return pushScript(std::move(after), current_ > at ? current_ + 1 : current_, {at}, at, text);
}

QString Document::deleteSteps(const std::set<int>& steps)
{
    if (steps.empty()) return tr("no step is selected");
    if (*steps.rbegin() >= stepCount() || *steps.begin() < 0) return tr("there is no step %1").arg(*steps.rbegin() + 1);
    core::Script after = script_;
    int currentAfter = current_;
    for (auto it = steps.rbegin(); it != steps.rend(); ++it) {
        after.steps.erase(after.steps.begin() + *it);
        if (*it < current_) --currentAfter;
    }
    const QString text = steps.size() == 1 ? tr("Delete step %1").arg(*steps.begin() + 1)
                                           : tr("Delete %n steps", nullptr, int(steps.size()));
    return pushScript(std::move(after), currentAfter, {}, *steps.begin(), text);
}

QString Document::duplicateSteps(const std::set<int>& steps)
{
    if (steps.empty()) return tr("no step is selected");
    if (*steps.rbegin() >= stepCount() || *steps.begin() < 0) return tr("there is no step %1").arg(*steps.rbegin() + 1);
    // The copies follow the last selected step, in their order.
    core::Script after = script_;
    const int at = *steps.rbegin() + 1;
    std::vector<core::ScriptStep> copies;
    for (int k : steps) copies.push_back(script_.steps[k]);
    after.steps.insert(after.steps.begin() + at, copies.begin(), copies.end());
    std::set<int> sel;
    for (int k = 0; k < int(copies.size()); ++k) sel.insert(at + k);
    const QString text = steps.size() == 1 ? tr("Duplicate step %1").arg(*steps.begin() + 1)
                                           : tr("Duplicate %n steps", nullptr, int(steps.size()));
    return pushScript(std::move(after), current_ > at - 1 ? current_ + int(copies.size()) : current_, sel, at, text);
}

QString Document::moveSteps(const std::set<int>& steps, int delta)
{
    if (steps.empty()) return tr("no step is selected");
    if (delta != -1 && delta != 1) return tr("steps move one place at a time");
    if (*steps.begin() + delta < 0) return tr("step %1 is already the first").arg(*steps.begin() + 1);
    if (*steps.rbegin() + delta >= stepCount()) return tr("step %1 is already the last").arg(*steps.rbegin() + 1);
    // The neighbour the block passes goes to the other side of it.
    std::vector<int> order(script_.steps.size());
    for (int k = 0; k < int(order.size()); ++k) order[k] = k;
    std::set<int> sel;
    if (delta < 0) {
        for (int k : steps) std::swap(order[k - 1], order[k]), sel.insert(k - 1);
    } else {
        for (auto it = steps.rbegin(); it != steps.rend(); ++it)
            std::swap(order[*it + 1], order[*it]), sel.insert(*it + 1);
    }
    core::Script after = script_;
    for (int k = 0; k < int(order.size()); ++k) after.steps[k] = script_.steps[order[k]];
    const int first = std::min(*steps.begin(), *sel.begin());
    QString text;
    if (steps.size() == 1)
        text =
            delta < 0 ? tr("Move step %1 up").arg(*steps.begin() + 1) : tr("Move step %1 down").arg(*steps.begin() + 1);
    else
        text = delta < 0 ? tr("Move %n steps up", nullptr, int(steps.size()))
                         : tr("Move %n steps down", nullptr, int(steps.size()));
    return pushScript(std::move(after), current_, sel, first, text);
}

QString Document::moveStepTo(int from, int to)
{
    if (from < 0 || from >= stepCount()) return tr("there is no step %1").arg(from + 1);
    to = std::clamp(to, 0, stepCount() - 1);
    if (from == to) return tr("step %1 is already there").arg(from + 1);
    core::Script after = script_;
    const core::ScriptStep s = after.steps[from];
    after.steps.erase(after.steps.begin() + from);
    after.steps.insert(after.steps.begin() + to, s);
    return pushScript(std::move(after), current_, {to}, std::min(from, to),
                      tr("Move step %1 to %2").arg(from + 1).arg(to + 1));
}

QString Document::reorderSteps(const std::vector<int>& order)
{
    std::vector<int> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    for (int k = 0; k < int(sorted.size()); ++k)
        if (sorted[k] != k || int(sorted.size()) != stepCount())
            return tr("the new order does not hold every step once");
    int first = -1, moved = 0;
    for (int k = 0; k < int(order.size()); ++k)
        if (order[k] != k) {
            if (first < 0) first = k;
            ++moved;
        }
    if (first < 0) return tr("nothing changed");
    core::Script after = script_;
    std::set<int> sel;
    for (int k = 0; k < int(order.size()); ++k) {
        after.steps[k] = script_.steps[order[k]];
        if (selection_.contains(order[k])) sel.insert(k);
    }
    return pushScript(std::move(after), current_, sel, first, tr("Reorder %n steps", nullptr, moved));
}

QString Document::setStepOptions(int k, double pause_s, const core::StepOptions& options)
{
    if (k < 0 || k >= stepCount()) return tr("there is no step %1").arg(k + 1);
    if (pause_s < 0 || pause_s > 3600) return tr("a wait lasts 0 to 3600 s");
    for (const auto& d : {options.launch_s, options.travel_s, options.catch_s})
        if (d && (*d < 0 || *d > 60)) return tr("a phase lasts 0 to 60 s");
    if (options.duty && (*options.duty < 0 || *options.duty > 255)) return tr("the PWM duty is 0 to 255");
    const core::ScriptStep& s = script_.steps[k];
    if (s.pause_s == pause_s && s.options == options) return tr("nothing changed");
    core::Script after = script_;
    after.steps[k].pause_s = pause_s;
    after.steps[k].options = options;
    return pushScript(std::move(after), current_, selection_, k, tr("Edit step %1").arg(k + 1));
}

QString Document::insertWait(int k, double seconds)
{
    if (k < 0 || k >= stepCount()) return tr("a wait goes before a step: select one");
    if (seconds <= 0) return tr("a wait must last longer than 0 s");
    const double total = script_.steps[k].pause_s + seconds;
    if (total > 3600) return tr("a wait lasts 0 to 3600 s");
    core::Script after = script_;
    after.steps[k].pause_s = total;
    return pushScript(std::move(after), current_, selection_, k,
                      tr("Wait %1 s before step %2").arg(seconds).arg(k + 1));
}

QString Document::replaceScript(const core::Script& script, const QString& undoText)
{
    return pushScript(script, 0, {}, 0, undoText);
}

QString Document::startEditRefusal() const
{
    if (current_ == 0) return {};
    return tr("the start configuration is edited before step 1 only (the view shows the configuration before step %1): "
              "go to the start, or make this configuration the new start (Script menu)")
        .arg(current_ + 1);
}

QString Document::addCube(const core::Vec3i& cell)
{
    if (QString why = startEditRefusal(); !why.isEmpty()) return why;
    if (lattice().occupied(cell)) return tr("cell %1 is already occupied").arg(cellText(cell));
    if (!lattice().empty() && lattice().faceNeighbourCount(cell) == 0)
        return tr("cell %1 touches no cube face").arg(cellText(cell));
    core::Lattice l = lattice();
    core::Cube c;
    c.id = l.nextFreeId();
    c.cell = cell;
    if (l.add(c) != core::Lattice::AddError::None) return tr("cell %1 cannot take a cube").arg(cellText(cell));
    core::Script after = script_;
    after.cubes = l.cubes();
    return pushScript(std::move(after), 0, selection_, 0, tr("Add cube %1").arg(c.id));
}

QString Document::removeCubes(const std::set<int>& ids)
{
    if (QString why = startEditRefusal(); !why.isEmpty()) return why;
    if (ids.empty()) return tr("nothing is selected");
    core::Lattice l = lattice();
    for (int id : ids)
        if (!l.remove(id)) return tr("there is no cube %1").arg(id);
    if (l.empty()) return tr("the last cube stays");
    if (!l.isConnected()) return tr("removing these cubes would split the structure");
    core::Script after = script_;
    after.cubes = l.cubes();
    const QString text =
        ids.size() == 1 ? tr("Remove cube %1").arg(*ids.begin()) : tr("Remove %n cube(s)", nullptr, int(ids.size()));
    return pushScript(std::move(after), 0, selection_, 0, text);
}

QString Document::moveCubes(const std::set<int>& ids, const core::Vec3i& offset)
{
    if (QString why = startEditRefusal(); !why.isEmpty()) return why;
    if (ids.empty()) return tr("nothing is selected");
    core::Lattice l = lattice();
    std::vector<core::Cube> moving;
    for (int id : ids) {
        const core::Cube* c = l.find(id);
        if (!c) return tr("there is no cube %1").arg(id);
        moving.push_back(*c);
    }
    for (const auto& c : moving) l.remove(c.id);
    for (auto c : moving) {
        c.cell += offset;
        if (l.add(c) != core::Lattice::AddError::None) return tr("cell %1 is occupied").arg(cellText(c.cell));
    }
    if (!l.isConnected()) return tr("the moved cubes would not be face-connected to the rest");
    core::Script after = script_;
    after.cubes = l.cubes();
    return pushScript(std::move(after), 0, selection_, 0, tr("Move %n cube(s)", nullptr, int(ids.size())));
}

QString Document::makeCurrentTheStart()
{
    if (current_ == 0) return tr("the configuration shown is already the start");
    core::Script after = script_;
    after.cubes = lattice_.cubes();
    after.steps.erase(after.steps.begin(), after.steps.begin() + current_);
    return pushScript(std::move(after), 0, {}, 0,
                      tr("Make the configuration before step %1 the start").arg(current_ + 1));
}

} // namespace evmc::app
