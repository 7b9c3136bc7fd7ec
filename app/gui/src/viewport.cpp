#include "evmc/gui/viewport.h"

#include "evmc/text/core_text.h"
#include "evmc/render/picking.h"

#include "evmc/core/magnet_assignment.h"

#include <QHelpEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace evmc::app {

Viewport::Viewport(Document* document, QWidget* parent) : QOpenGLWidget(parent), doc_(document)
{
    QSurfaceFormat f;
    f.setVersion(3, 3);
    f.setProfile(QSurfaceFormat::CoreProfile);
    f.setDepthBufferSize(24);
    f.setStencilBufferSize(8); // QPainter fills paths through the stencil buffer
    f.setSamples(4);
    setFormat(f);
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(320, 240);
    setAcceptDrops(false); // the main window takes dropped files
    timer_.setInterval(16);
    connect(&timer_, &QTimer::timeout, this, &Viewport::tick);
    connect(doc_, &Document::latticeChanged, this, [this] {
        // Cubes that no longer exist leave the selection.
        std::set<int> keep;
        for (int id : view_.selected)
            if (doc_->lattice().find(id)) keep.insert(id);
        view_.selected = keep;
        view_.blocking.clear();
        poseOverrides_.clear();
        rebuildArrows();
        update();
    });
    connect(doc_, &Document::scriptChanged, this, [this] {
        fittedOnce_ = false;
        autoFit_ = true;
        fitToView();
    });
    connect(doc_, &Document::currentStepChanged, this, [this](int previous, int current, bool animate) {
        if (flying_) return;
        frozen_ = false;
        const core::ReplayStep* s = doc_->replayStep(previous);
        if (animate && current == previous + 1 && s && speed_ > 0) {
            startAnimation(s->maneuver, s->magnets, doc_->configurationBefore(previous));
            setShownStep(previous);
        } else {
            finishAnimation();
            setShownStep(current);
            if (animate) emit animationFinished(); // nothing to animate: the player goes on at once
        }
    });
    connect(doc_, &Document::stepsChanged, this, [this] { update(); });
}

void Viewport::setShownStep(int step)
{
    if (step == shownStep_) return;
    shownStep_ = step;
    emit shownStepChanged(step);
}

Viewport::~Viewport() { releaseGl(); }

void Viewport::releaseGl()
{
    if (!glReady_) return;
    makeCurrent();
    renderer_.release();
    doneCurrent();
    glReady_ = false;
}

void Viewport::initializeGL()
{
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &Viewport::releaseGl, Qt::DirectConnection);
    glReady_ = renderer_.initialize(&glError_);
    if (!glReady_) emit statusMessage(glError_);
}

void Viewport::setFidelity(Fidelity f)
{
    view_.fidelity = f;
    update();
}
void Viewport::setShowCubeIds(bool on)
{
    overlay_.cube_ids = on;
    update();
}
void Viewport::setShowMagnets(bool on)
{
    overlay_.magnet_ids = on;
    update();
}
void Viewport::setShowRequirements(bool on)
{
    showRequirements_ = on;
    update();
}
void Viewport::setAnimationSpeed(double factor) { speed_ = std::max(0.0, factor); }

void Viewport::setMode(Mode m)
{
    mode_ = m;
    rebuildArrows();
    update();
}

void Viewport::setPoseOverrides(const std::map<int, QMatrix4x4>& poses)
{
    poseOverrides_ = poses;
    update();
}

void Viewport::setSelection(const std::set<int>& ids)
{
    view_.selected = ids;
    view_.blocking.clear();
    rebuildArrows();
    emit selectionChanged();
    update();
}

QPointF Viewport::screenPosition(const QVector3D& world) const
{
    const QVector3D s = camera_.project(world, size());
    return {s.x(), s.y()};
}

void Viewport::setTargetGhost(const std::vector<core::Vec3i>& cells)
{
    // The view frames the ghost while there is one, then goes back to the user's camera.
    if (view_.target.empty() && !cells.empty()) cameraBeforeGhost_ = std::pair{camera_, autoFit_};
    view_.target = cells;
    if (cells.empty() && cameraBeforeGhost_) {
        camera_ = cameraBeforeGhost_->first;
        autoFit_ = cameraBeforeGhost_->second;
        cameraBeforeGhost_.reset();
        rebuildArrows();
        update();
        return;
    }
    fitToView();
}

const core::ResolvedManeuver* Viewport::requirementsManeuver(bool hovered) const
{
    if (!showRequirements_ || animation_) return nullptr;
    if (hovered && hoveredArrow_ >= 0 && arrows_[hoveredArrow_].resolution.ok())
        return &*arrows_[hoveredArrow_].resolution.maneuver;
    const auto& sel = doc_->selectedSteps();
    const int k = sel.size() == 1 && *sel.begin() == doc_->currentStep() ? *sel.begin() : doc_->currentStep();
    if (const core::ReplayStep* s = doc_->replayStep(k)) return &s->maneuver;
    return nullptr;
}

void Viewport::fitToView()
{
    autoFit_ = true;
    const core::Lattice& l = animation_ ? animationLattice_ : doc_->lattice();
    // The cubes and every cell drawn around them: the current step's requirements, the ghost.
    std::vector<core::Vec3i> cells;
    for (const core::Cube& c : l.cubes()) cells.push_back(c.cell);
    if (const core::ResolvedManeuver* m = requirementsManeuver(false)) {
        cells.insert(cells.end(), m->required_empty.begin(), m->required_empty.end());
        cells.insert(cells.end(), m->required_occupied.begin(), m->required_occupied.end());
    }
    cells.insert(cells.end(), view_.target.begin(), view_.target.end());
    if (!cells.empty()) {
        core::Vec3i lo = cells.front(), hi = cells.front();
        for (const core::Vec3i& c : cells) {
            lo = {std::min(lo.x, c.x), std::min(lo.y, c.y), std::min(lo.z, c.z)};
            hi = {std::max(hi.x, c.x), std::max(hi.y, c.y), std::max(hi.z, c.z)};
        }
        camera_.fit(toVector(lo), toVector(hi), float(width()) / float(std::max(1, height())));
    }
    fittedOnce_ = true;
    rebuildArrows();
    update();
}

void Viewport::rebuildArrows()
{
    arrows_.clear();
    hoveredArrow_ = -1;
    if (mode_ != Mode::Maneuver || view_.selected.size() != 1 || animation_) return;
    const core::Cube* c = doc_->lattice().find(*view_.selected.begin());
    if (!c) return;
    const QVector3D centre = toVector(c->cell);
    const QVector3D toEye = camera_.eye() - centre;
    for (int a = 0; a < 3; ++a) {
        const core::Axis axis = core::axisFromIndex(a);
        const QVector3D ua = toVector(core::unit(axis));
        const QVector3D ub = toVector(core::unit(core::axisFromIndex((a + 1) % 3)));
        const QVector3D uc = toVector(core::unit(core::axisFromIndex((a + 2) % 3)));
        // On the face towards the viewer, the two senses side by side.
        const float side = QVector3D::dotProduct(toEye, ua) >= 0 ? 1.0f : -1.0f;
        const QVector3D across = std::abs(QVector3D::dotProduct(toEye.normalized(), ub)) < 0.7f ? ub : uc;
        for (core::Direction d : {core::Direction::CCW, core::Direction::CW}) {
            Arrow ar;
            ar.request.cube_id = c->id;
            ar.request.axis = axis;
            ar.request.direction = d;
            ar.resolution = core::resolve(doc_->lattice(), ar.request);
            const float s = d == core::Direction::CCW ? 1.0f : -1.0f;
            ar.anchor = centre + ua * (0.85f * side) + across * (0.32f * s);
            ar.position = screenPosition(ar.anchor);
            // Seen from the -axis side a counter-clockwise turn looks clockwise.
            const bool looksCcw = (d == core::Direction::CCW) == (side > 0);
            ar.glyph = QString(QChar(looksCcw ? 0x21BA : 0x21BB)) + QLatin1Char(core::axisName(axis));
            arrows_.push_back(ar);
        }
    }
}

void Viewport::placeArrows()
{
    for (Arrow& a : arrows_) a.position = screenPosition(a.anchor);
}

void Viewport::resizeGL(int, int)
{
    if (autoFit_) fitToView();
    // The arrows sit on the faces towards the viewer; a new size moves them on screen.
    rebuildArrows();
}

int Viewport::arrowAt(const QPointF& p) const
{
    for (int k = 0; k < int(arrows_.size()); ++k)
        if (QLineF(p, arrows_[k].position).length() <= 14) return k;
    return -1;
}

QString Viewport::arrowText(const Arrow& a) const
{
    const QString what =
        tr("cube %1 about %2 %3")
            .arg(a.request.cube_id)
            .arg(QLatin1Char(core::axisName(a.request.axis)))
            .arg(a.request.direction == core::Direction::CCW ? tr("counter-clockwise") : tr("clockwise"));
    if (a.resolution.ok()) {
        const auto& m = *a.resolution.maneuver;
        return m.kind == core::ManeuverKind::Pivot ? tr("%1: pivot (180 degrees) on cube %2").arg(what).arg(m.pivot_id)
                                                   : tr("%1: traversal (90 degrees) along cube %2 to cube %3")
                                                         .arg(what)
                                                         .arg(m.pivot_id)
                                                         .arg(m.destination_id);
    }
    return tr("%1: not possible: %2").arg(what, translated(a.resolution.refusal->message()));
}

void Viewport::showRefusal(const core::Refusal& r)
{
    view_.blocking = r.blocking_cells;
    emit statusMessage(tr("Refused: %1").arg(translated(r.message())));
    update();
}

core::Resolution Viewport::runManeuver(const core::ManeuverRequest& request)
{
    finishAnimation();
    if (flying_) {
        emit statusMessage(tr("A run is being streamed: the view follows it."));
        return {};
    }
    frozen_ = false;
    const core::Lattice before = doc_->lattice();
    core::Resolution r;
    core::MagnetPlan plan;
    if (recording_) {
        r = doc_->recordManeuver(request);
        if (r.ok())
            if (const core::ReplayStep* s = doc_->replayStep(doc_->currentStep() - 1)) plan = s->magnets;
    } else {
        Document::Preview p = doc_->previewManeuver(request);
        r = p.resolution;
        plan = p.magnets;
    }
    if (!r.ok()) {
        showRefusal(*r.refusal);
        return r;
    }
    const auto& m = *r.maneuver;
    const QString what = m.kind == core::ManeuverKind::Pivot
                             ? tr("Pivot of cube %1 on cube %2").arg(m.cube_id).arg(m.pivot_id)
                             : tr("Traversal of cube %1 along cube %2").arg(m.cube_id).arg(m.pivot_id);
    emit statusMessage(recording_ ? tr("%1: recorded as step %2").arg(what).arg(doc_->currentStep())
                                  : tr("%1: preview only, recording is off (the script is unchanged)").arg(what));
    if (speed_ <= 0) {
        emit animationFinished();
        return r;
    }
    if (recording_) setShownStep(doc_->currentStep() - 1);
    startAnimation(m, plan, before);
    return r;
}

void Viewport::startAnimation(const core::ResolvedManeuver& m, const core::MagnetPlan& plan,
                              const core::Lattice& before)
{
    animation_.emplace(m, plan);
    animationLattice_ = before;
    animationTime_s_ = 0;
    animationPhase_ = -1;
    clock_.start();
    arrows_.clear();
    timer_.start();
    tick();
}

void Viewport::showFlight(int step, double t_s)
{
    const core::ReplayStep* s = doc_->replayStep(step);
    if (!s) return;
    if (!flying_ || !animation_ || shownStep_ != step) {
        timer_.stop();
        flying_ = true;
        frozen_ = false;
        animation_.emplace(s->maneuver, s->magnets);
        animationLattice_ = doc_->configurationBefore(step);
        arrows_.clear();
        setShownStep(step);
    }
    animationTime_s_ = t_s;
    view_.moving_cube = s->maneuver.cube_id;
    view_.moving_transform = animation_->transformAt(std::clamp(t_s, 0.0, animation_->duration_s()));
    view_.polarity = animation_->polaritiesAt(t_s);
    emit magnetsChanged(view_.polarity);
    update();
}

void Viewport::endFlight(bool completed)
{
    if (!flying_) return;
    flying_ = false;
    if (completed) {
        finishAnimation();
        setShownStep(doc_->currentStep());
        return;
    }
    // Frozen where the run stopped, every magnet off (an abort switches them all off).
    frozen_ = true;
    view_.polarity.clear();
    emit magnetsChanged({});
    update();
}

void Viewport::finishAnimation()
{
    if (!animation_ || flying_) return;
    frozen_ = false;
    animation_.reset();
    timer_.stop();
    view_.moving_cube = 0;
    view_.polarity.clear();
    emit magnetsChanged({});
    rebuildArrows();
    update();
    setShownStep(doc_->currentStep());
    emit animationFinished();
}

void Viewport::tick()
{
    if (!animation_ || flying_) return;
    animationTime_s_ += static_cast<double>(clock_.restart()) / 1000.0 * speed_;
    if (animationTime_s_ >= animation_->duration_s()) {
        finishAnimation();
        return;
    }
    if (const int phase = animation_->phaseAt(animationTime_s_); phase != animationPhase_ && phase < 3) {
        animationPhase_ = phase;
        const auto& m = animation_->maneuver();
        emit statusMessage(tr("%1 of cube %2, phase %3 of 3: %4")
                               .arg(m.kind == core::ManeuverKind::Pivot ? tr("Pivot") : tr("Traversal"))
                               .arg(m.cube_id)
                               .arg(phase + 1)
                               .arg(translatedName(core::phaseName(static_cast<core::PhaseKind>(phase)))));
    }
    view_.moving_cube = animation_->maneuver().cube_id;
    view_.moving_transform = animation_->transformAt(animationTime_s_);
    view_.polarity = animation_->polaritiesAt(animationTime_s_);
    emit magnetsChanged(view_.polarity);
    update();
}

void Viewport::paintGL()
{
    if (!fittedOnce_ && !doc_->lattice().empty()) fitToView();
    const core::Lattice& lattice = animation_ ? animationLattice_ : doc_->lattice();
    ViewState v = view_;
    // The requirements of the maneuver under the pointer, else of the selected one; none while a
    // maneuver animates (its cells would sit around the moving cube).
    bool requirementsShown = false;
    if (const core::ResolvedManeuver* m = requirementsManeuver(true)) {
        requirementsShown = !m->required_empty.empty() || !m->required_occupied.empty();
        v.must_be_empty = m->required_empty;
        v.must_be_occupied = m->required_occupied;
    }
    if (hoveredArrow_ >= 0 && !arrows_[hoveredArrow_].resolution.ok())
        v.blocking = arrows_[hoveredArrow_].resolution.refusal->blocking_cells;
    for (const auto& [id, pose] : poseOverrides_) v.unanchored.insert(id);
    if (animation_) v.unanchored.clear();
    Scene scene = buildScene(lattice, v);
    if (!poseOverrides_.empty() && !animation_)
        for (CubeInstance& c : scene.cubes)
            if (auto it = poseOverrides_.find(c.id); it != poseOverrides_.end()) c.model = it->second;
    const qreal dpr = devicePixelRatioF();
    if (glReady_) renderer_.render(scene, camera_, QSize(int(width() * dpr), int(height() * dpr)));

    QPainter p(this);
    OverlayOptions o = overlay_;
    // Magnet labels on every cube would bury a large lattice; label the selection (or small ones).
    if (o.magnet_ids && lattice.size() > 8)
        o.magnet_cubes = view_.selected.empty() ? std::set<int>{-1} : view_.selected;
    o.occluders = &lattice;
    o.loose = v.unanchored;
    if (v.moving_cube) o.loose.insert(v.moving_cube);
    drawOverlay(p, scene, camera_, size(), o);
    if (frozen_) {
        p.setPen(QColor(255, 120, 90));
        p.drawText(rect().adjusted(12, 12, -12, -12), Qt::AlignTop | Qt::AlignHCenter,
                   tr("Run stopped at step %1: every magnet off").arg(shownStep_ + 1));
    }
    // The legend of the colours drawn, bottom right.
    std::vector<std::pair<QString, QVector4D>> legend;
    if (requirementsShown) {
        legend.emplace_back(tr("must be empty"), palette::must_be_empty);
        legend.emplace_back(tr("must be occupied"), palette::must_be_occupied);
    }
    if (!v.target.empty()) legend.emplace_back(tr("target of the plan"), palette::target);
    if (!legend.empty()) {
        const QFontMetrics fm(p.font());
        const int box = fm.height() - 4;
        const int n = int(legend.size());
        int w = 0;
        for (const auto& item : legend) w = std::max(w, fm.horizontalAdvance(item.first));
        QRect r(width() - w - box - 24, height() - n * fm.height() - 16, w + box + 16, n * fm.height() + 8);
        p.setPen(Qt::NoPen);
        p.setBrush(QColor(30, 34, 42));
        p.drawRoundedRect(r, 4, 4);
        for (int k = 0; k < n; ++k) {
            const QVector4D& colour = legend[k].second;
            const QColor c = QColor::fromRgbF(colour.x(), colour.y(), colour.z());
            const QRect sw(r.left() + 6, r.top() + 4 + k * fm.height() + 2, box, box);
            p.setPen(QPen(c, 2));
            p.setBrush(
                QColor::fromRgbF(colour.x() * 0.35f + 0.12f, colour.y() * 0.35f + 0.14f, colour.z() * 0.35f + 0.16f));
            p.drawRect(sw);
            p.setPen(Qt::white);
            p.drawText(QRect(sw.right() + 6, r.top() + 4 + k * fm.height(), w + 4, fm.height()),
                       Qt::AlignVCenter | Qt::AlignLeft, legend[k].first);
        }
    }
    if (!glReady_) {
        p.setPen(Qt::white);
        p.drawText(rect(), Qt::AlignCenter, tr("OpenGL 3.3 is not available: %1").arg(glError_));
    }
    placeArrows();
    for (int k = 0; k < int(arrows_.size()); ++k) {
        const Arrow& a = arrows_[k];
        const bool ok = a.resolution.ok();
        QColor fill = ok ? QColor(40, 160, 70) : QColor(190, 50, 45);
        if (k == hoveredArrow_) fill = fill.lighter(135);
        p.setPen(QPen(Qt::white, 1.5));
        p.setBrush(fill);
        p.drawEllipse(a.position, 13, 13);
        p.drawText(QRectF(a.position.x() - 13, a.position.y() - 13, 26, 26), Qt::AlignCenter, a.glyph);
    }
}

void Viewport::mousePressEvent(QMouseEvent* e)
{
    pressPos_ = lastPos_ = e->position().toPoint();
    dragButton_ = e->button();
    dragged_ = false;
}

void Viewport::mouseMoveEvent(QMouseEvent* e)
{
    const QPoint pos = e->position().toPoint();
    const QPoint d = pos - lastPos_;
    lastPos_ = pos;
    if (dragButton_ != Qt::NoButton && (pos - pressPos_).manhattanLength() > 3) dragged_ = true;
    if (dragged_) autoFit_ = false;
    if (dragged_ &&
        (dragButton_ == Qt::MiddleButton || (dragButton_ == Qt::RightButton && (e->modifiers() & Qt::ShiftModifier)))) {
        camera_.pan(float(d.x()), float(d.y()), size());
        rebuildArrows();
        update();
        return;
    }
    if (dragged_ && (dragButton_ == Qt::RightButton || dragButton_ == Qt::LeftButton)) {
        camera_.orbit(-float(d.x()) * 0.4f, float(d.y()) * 0.4f);
        rebuildArrows();
        update();
        return;
    }
    const int arrow = arrowAt(e->position());
    if (arrow != hoveredArrow_) {
        hoveredArrow_ = arrow;
        if (arrow >= 0) emit statusMessage(arrowText(arrows_[arrow]));
        update();
    }
    if (arrow < 0 && !animation_) {
        const auto hit = pickCube(doc_->lattice(), camera_.ray(e->position(), size()));
        const int id = hit ? hit->id : 0;
        if (id != view_.hovered) {
            view_.hovered = id;
            update();
        }
    }
}

void Viewport::mouseReleaseEvent(QMouseEvent* e)
{
    const Qt::MouseButton button = dragButton_;
    dragButton_ = Qt::NoButton;
    if (dragged_ || button != Qt::LeftButton || e->button() != Qt::LeftButton) return;
    if (flying_) return;
    if (animation_) finishAnimation();
    const int arrow = arrowAt(e->position());
    if (arrow >= 0) {
        const Arrow a = arrows_[arrow];
        if (!a.resolution.ok()) {
            showRefusal(*a.resolution.refusal);
            return;
        }
        runManeuver(a.request);
        return;
    }
    const auto hit = pickCube(doc_->lattice(), camera_.ray(e->position(), size()));
    if (mode_ == Mode::AddCubes) {
        if (!hit) return;
        const QString why = doc_->addCube(hit->cell + hit->normal);
        if (!why.isEmpty()) emit statusMessage(tr("Cannot add a cube: %1").arg(why));
        if (!why.isEmpty() && doc_->currentStep() > 0) emit startEditRefused();
        return;
    }
    if (mode_ == Mode::RemoveCubes) {
        if (!hit) return;
        const QString why = doc_->removeCubes({hit->id});
        if (!why.isEmpty()) emit statusMessage(tr("Cannot remove cube %1: %2").arg(hit->id).arg(why));
        if (!why.isEmpty() && doc_->currentStep() > 0) emit startEditRefused();
        return;
    }
    std::set<int> sel = (e->modifiers() & Qt::ControlModifier) ? view_.selected : std::set<int>{};
    if (hit) {
        if (sel.contains(hit->id))
            sel.erase(hit->id);
        else
            sel.insert(hit->id);
        emit statusMessage(tr("Cube %1 at %2").arg(hit->id).arg(QString::fromStdString(core::toString(hit->cell))));
    }
    setSelection(sel);
}

void Viewport::wheelEvent(QWheelEvent* e)
{
    autoFit_ = false;
    camera_.zoom(float(e->angleDelta().y()) / 120.0f);
    rebuildArrows();
    update();
}

void Viewport::moveSelection(const core::Vec3i& offset)
{
    const QString why = doc_->moveCubes(view_.selected, offset);
    if (!why.isEmpty()) emit statusMessage(tr("Cannot move the selection: %1").arg(why));
    if (!why.isEmpty() && doc_->currentStep() > 0) emit startEditRefused();
}

void Viewport::removeSelection()
{
    const QString why = doc_->removeCubes(view_.selected);
    if (!why.isEmpty()) emit statusMessage(tr("Cannot remove the selection: %1").arg(why));
    if (!why.isEmpty() && doc_->currentStep() > 0) emit startEditRefused();
}

void Viewport::keyPressEvent(QKeyEvent* e)
{
    switch (e->key()) {
    case Qt::Key_Left: moveSelection({-1, 0, 0}); return;
    case Qt::Key_Right: moveSelection({1, 0, 0}); return;
    case Qt::Key_Up: moveSelection({0, 0, -1}); return;
    case Qt::Key_Down: moveSelection({0, 0, 1}); return;
    case Qt::Key_PageUp: moveSelection({0, 1, 0}); return;
    case Qt::Key_PageDown: moveSelection({0, -1, 0}); return;
    case Qt::Key_Escape: setSelection({}); return;
    default: QOpenGLWidget::keyPressEvent(e);
    }
}

void Viewport::leaveEvent(QEvent* e)
{
    // Nothing stays lit for a pointer that has gone.
    if (hoveredArrow_ >= 0 || view_.hovered != 0) {
        hoveredArrow_ = -1;
        view_.hovered = 0;
        update();
    }
    QOpenGLWidget::leaveEvent(e);
}

bool Viewport::event(QEvent* e)
{
    if (e->type() == QEvent::ToolTip) {
        auto* help = static_cast<QHelpEvent*>(e);
        const int arrow = arrowAt(help->pos());
        if (arrow >= 0)
            QToolTip::showText(help->globalPos(), arrowText(arrows_[arrow]), this);
        else
            QToolTip::hideText();
        return true;
    }
    return QOpenGLWidget::event(e);
}

} // namespace evmc::app
