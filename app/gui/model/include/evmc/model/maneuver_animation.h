// The motion of one maneuver over time: the moving cube turns about the hinge edge, phase by
// phase (Launch, Travel, Catch), with the magnets of each phase switched as the plan says. Pure
// computation (no GL, no timer), so tests can sample it.
#pragma once

#include "evmc/core/magnet_assignment.h"
#include "evmc/core/maneuver.h"

#include <QMatrix4x4>
#include <QQuaternion>
#include <QVector3D>

#include <array>
#include <map>

namespace evmc::app {

using Polarities = std::map<int, std::array<int, 12>>; // cube ID -> body polarity of magnets 1..12

class ManeuverAnimation {
public:
    ManeuverAnimation(const core::ResolvedManeuver& m, const core::MagnetPlan& plan);

    double duration_s() const { return plan_.duration_s(); }
    // 0 Launch, 1 Travel, 2 Catch; 3 once finished.
    int phaseAt(double t_s) const;
    // World transform to apply to the moving cube's pose at its start cell.
    QMatrix4x4 transformAt(double t_s) const;
    // Magnets switched on at time t (the release at the end switches them all off).
    Polarities polaritiesAt(double t_s) const;
    // The fraction of the turn done at time t (0..1); Launch starts it, Travel swings, Catch settles.
    double turnFractionAt(double t_s) const;

    const core::ResolvedManeuver& maneuver() const { return m_; }
    const core::MagnetPlan& plan() const { return plan_; }

private:
    core::ResolvedManeuver m_;
    core::MagnetPlan plan_;
    QVector3D hinge_;
    QQuaternion keys_[4]; // orientation at the start of Launch, Travel, Catch and at the end
};

} // namespace evmc::app
