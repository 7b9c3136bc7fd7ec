// The magnets' forces, their work, the hinge joint and when it opens, and the telemetry samples.
#include "maneuver_run.h"

#include "evmc/core/cube_geometry.h"

#include <algorithm>
#include <cmath>

namespace evmc::preview::detail {

std::vector<PairSpec> pairsOf(const core::MagnetPlan& plan)
{
    std::map<int, PairSpec> byNumber;
    std::map<int, int> seen;
    for (const core::Phase& ph : plan.phases)
        for (const core::MagnetAssignment& a : ph.assignments) {
            PairSpec& p = byNumber[a.pair];
            p.pair = a.pair;
            p.role = a.role;
            const bool already = (p.cube[0] == a.cube_id && p.magnet[0] == a.magnet_id) ||
                                 (p.cube[1] == a.cube_id && p.magnet[1] == a.magnet_id);
            if (already) continue;
            int& n = seen[a.pair];
            if (n < 2) {
                p.cube[n] = a.cube_id;
                p.magnet[n] = a.magnet_id;
            }
            ++n;
        }
    std::vector<PairSpec> out;
    for (auto& [k, p] : byNumber)
        if (seen[k] == 2) out.push_back(p);
    return out;
}

double Run::angle()
{
    // Relative rotation of the mover in the origin's frame since the launch, about the hinge axis;
    // unwrapped so that a half turn stays pi rather than jumping to -pi.
    const Quat rel = mul(conj(bodyQuat(origin_->body)), bodyQuat(mover_->body));
    const Quat d = mul(rel, conj(relRef_));
    double a = 2 * std::atan2(d.x * axisInOrigin_.x + d.y * axisInOrigin_.y + d.z * axisInOrigin_.z, d.w);
    while (a - lastAngle_ > kPi) a -= 2 * kPi;
    while (a - lastAngle_ < -kPi) a += 2 * kPi;
    lastAngle_ = a;
    return a;
}

double Run::rate() const
{
    const Vec3 axis = rotate(bodyQuat(origin_->body), axisInOrigin_);
    const Vec3 w = (toV3(dBodyGetAngularVel(mover_->body)) - toV3(dBodyGetAngularVel(origin_->body)));
    return dot(w, axis);
}

void Run::makeHinge()
{
    // The stops are the faces meeting: at 0 (the origin's face) and at the maneuver's angle (the
    // destination's face). ODE measures hinge angles in (-pi, pi] from the pose at attachment, so
    // attach with the mover turned half way: the stops are then -+ target/2, clear of the wrap.
    const Quat q0 = bodyQuat(mover_->body);
    const Vec3 p0 = toV3(dBodyGetPosition(mover_->body));
    const double h = target_ / 2;
    const Quat turn{std::cos(h / 2), axisWorld_.x * std::sin(h / 2), axisWorld_.y * std::sin(h / 2),
                    axisWorld_.z * std::sin(h / 2)};
    const Quat qm = mul(turn, q0);
    const Vec3 pm = (anchor_ + rotate(turn, (p0 - anchor_)));
    const dQuaternion qmid = {qm.w, qm.x, qm.y, qm.z};
    dBodySetQuaternion(mover_->body, qmid);
    dBodySetPosition(mover_->body, pm.x, pm.y, pm.z);
    hinge_ = dJointCreateHinge(scene_.world(), nullptr);
    dJointAttach(hinge_, mover_->body, origin_->kinematic ? nullptr : origin_->body);
    dJointSetHingeAnchor(hinge_, anchor_.x, anchor_.y, anchor_.z);
    dJointSetHingeAxis(hinge_, axisWorld_.x, axisWorld_.y, axisWorld_.z);
    dJointSetHingeParam(hinge_, dParamLoStop, -h);
    // A traversal's mover lands on the destination's face (landingContacts); the origin's joint
    // must not stop it first, so its upper stop is well beyond.
    dJointSetHingeParam(hinge_, dParamHiStop, landing_ ? h + 0.2 : h);
    dJointSetHingeParam(hinge_, dParamBounce, cfg_.restitution);
    dJointSetFeedback(hinge_, &hingeFeedback_);
    const dQuaternion qorig = {q0.w, q0.x, q0.y, q0.z};
    dBodySetQuaternion(mover_->body, qorig);
    dBodySetPosition(mover_->body, p0.x, p0.y, p0.z);
}

void Run::applyForces(std::vector<PairForce>* record)
{
    const double r = law_.coil_outer_radius_m;
    for (const PairSpec& p : pairs_) {
        const MagnetState s1 = magnet(p.cube[0], p.magnet[0]);
        const MagnetState s2 = magnet(p.cube[1], p.magnet[1]);
        if (s1.polarity == 0 || s2.polarity == 0) continue;
        CubeBody* b1 = scene_.find(p.cube[0]);
        CubeBody* b2 = scene_.find(p.cube[1]);
        if (!b1 || !b2) continue;
        const Vec3 c1 = scene_.magnetPosition(*b1, p.magnet[0]);
        const Vec3 c2 = scene_.magnetPosition(*b2, p.magnet[1]);
        const Vec3 d = (c2 - c1);
        const double dist = norm(d);
        if (dist < 1e-9) continue;
        const Vec3 u = (d * 1 / dist);
        // The moments in the world: like (parallel) side-by-side coils repel, unlike attract. The
        // cosine between them scales the tabulated side-by-side force, a first-order account of
        // coils that have turned away from each other.
        const double align = dot((scene_.magnetAxis(*b1, p.magnet[0]) * s1.polarity),
                                 (scene_.magnetAxis(*b2, p.magnet[1]) * s2.polarity));
        const double i1 = cfg_.max_current_A * cfg_.current_scale * s1.duty / 255.0;
        const double i2 = cfg_.max_current_A * cfg_.current_scale * s2.duty / 255.0;
        const double current = std::sqrt(std::max(0.0, i1 * i2));
        const double gap = std::max(dist - 2 * r, 0.0);
        const double f = align * law_.force_N(gap, current); // on coil 2 along u: > 0 repels
        const Vec3 f2 = (u * f);
        if (!b2->kinematic) dBodyAddForceAtPos(b2->body, f2.x, f2.y, f2.z, c2.x, c2.y, c2.z);
        if (!b1->kinematic) dBodyAddForceAtPos(b1->body, -f2.x, -f2.y, -f2.z, c1.x, c1.y, c1.z);
        // The step's work is added after the step (addStepWork), from the power before and after it.
        pendingWork_.push_back({b1, b2, p.magnet[0], p.magnet[1], f2, 0});
        pendingWork_.back().power_before_W = relativePower(pendingWork_.back());
        if (record) record->push_back({p.role, p.cube[0], p.magnet[0], p.cube[1], p.magnet[1], gap, f});
    }
    if (cfg_.environment == Environment::AirTable && cfg_.air_drag_N_s_m > 0)
        for (CubeBody* c : dynamic_) {
            const dReal* v = dBodyGetLinearVel(c->body);
            dBodyAddForce(c->body, -cfg_.air_drag_N_s_m * v[0], -cfg_.air_drag_N_s_m * v[1],
                          -cfg_.air_drag_N_s_m * v[2]);
        }
}

double Run::relativePower(const AppliedForce& a) const
{
    const Vec3 c1 = scene_.magnetPosition(*a.b1, a.m1), c2 = scene_.magnetPosition(*a.b2, a.m2);
    dVector3 v1, v2;
    dBodyGetPointVel(a.b1->body, c1.x, c1.y, c1.z, v1);
    dBodyGetPointVel(a.b2->body, c2.x, c2.y, c2.z, v2);
    return dot(a.f2, toV3(v2)) - dot(a.f2, toV3(v1));
}

void Run::addStepWork()
{
    for (const AppliedForce& a : pendingWork_) magnetWork_ += 0.5 * cfg_.dt_s * (a.power_before_W + relativePower(a));
    pendingWork_.clear();
}

void Run::checkHinge()
{
    // The joint stands for the edges' contact, which can push but not pull: the magnets' pull is
    // already applied as a force. A pull from the joint, or a tilting moment larger than the push
    // times half the edge, means the real hinge would open.
    const Vec3 cm = scene_.magnetPosition(*mover_, hingeMagnet_[0]);
    const Vec3 co = scene_.magnetPosition(*origin_, hingeMagnet_[1]);
    Vec3 u = (cm - co);
    const Vec3 e = rotate(bodyQuat(origin_->body), axisInOrigin_);
    u = (u - (e * dot(u, e)));
    const double len = norm(u);
    if (len < 1e-9) return;
    u = (u * 1 / len);
    const Vec3 f = toV3(hingeFeedback_.f1);
    const Vec3 t = toV3(hingeFeedback_.t1);
    const Vec3 com = toV3(dBodyGetPosition(mover_->body));
    dVector3 anchorNow;
    dJointGetHingeAnchor(hinge_, anchorNow);
    const Vec3 moment = (t + cross((com - toV3(anchorNow)), f)); // about the hinge line's middle
    const double push = dot(f, u);
    const double tilt = std::fabs(dot(moment, cross(e, u)));
    const bool holds =
        push > -cfg_.hinge_open_tolerance_N &&
        tilt <= std::max(push, 0.0) * cfg_.cube_size_m / 2 + cfg_.hinge_open_tolerance_N * cfg_.cube_size_m;
    if (holds) {
        tensionSince_ = -1;
        return;
    }
    if (tensionSince_ < 0) tensionSince_ = 0;
    tensionSince_ += cfg_.dt_s;
    if (tensionSince_ >= cfg_.hinge_open_dwell_s) {
        dJointDestroy(hinge_);
        hinge_ = nullptr;
        hingeOpened_ = true;
    }
}

TelemetrySample Run::sample(double t, core::PhaseKind phase, std::vector<PairForce> pairs)
{
    TelemetrySample s;
    s.t_s = in_.start_s + t;
    s.step = in_.step;
    s.phase = phase;
    s.hinge_angle_rad = lastAngle_;
    s.hinge_rate_rad_s = rate();
    const double inertia = cfg_.cube_mass_kg * cfg_.cube_size_m * cfg_.cube_size_m / 6; // uniform cube
    const auto& cubes = scene_.cubes();
    for (std::size_t k = 0; k < cubes.size(); ++k) {
        if (cubes[k].kinematic) continue;
        const Vec3 v = toV3(dBodyGetLinearVel(cubes[k].body));
        const Vec3 w = toV3(dBodyGetAngularVel(cubes[k].body));
        s.kinetic_J += 0.5 * cfg_.cube_mass_kg * dot(v, v) + 0.5 * inertia * dot(w, w);
        const Vec3 x = toV3(dBodyGetPosition(cubes[k].body));
        const Vec3 l = (cross(x, (v * cfg_.cube_mass_kg)) + (w * inertia));
        s.momentum_kg_m_s += v * cfg_.cube_mass_kg;
        s.angular_momentum_kg_m2_s += l;
        if (cfg_.environment == Environment::Gravity)
            s.potential_J +=
                cfg_.cube_mass_kg * cfg_.gravity_m_s2 * (dBodyGetPosition(cubes[k].body)[1] - initialY_[k]);
        if (cfg_.record_poses) s.poses.push_back(scene_.pose(cubes[k]));
    }
    s.magnet_work_J = magnetWork_;
    s.pairs = std::move(pairs);
    return s;
}

} // namespace evmc::preview::detail
