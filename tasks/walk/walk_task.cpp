#include "tasks/walk/walk_task.h"
#include "tasks/walk/walk_schedule.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "controllers/control_step.h"
#include "model/fall_detector.h"
#include "config/input_error.h"
#include "model/sensors.h"
#include "config/strict_toml.h"

namespace exoguard::learning {

void readWalkTaskConfig(StrictTable& t, WalkTaskConfig& c) {
    c.policy_interval_steps = static_cast<int>(t.getInteger("policy_interval_steps", c.policy_interval_steps, 1, 500));
    c.episode_seconds = t.getDoubleIn("episode_seconds", c.episode_seconds, 0.1, 3600, "s");
    c.observation_delay = t.getDoubleIn("observation_delay", c.observation_delay, 0, 1, "s");
    c.action_limit = t.getDoubleIn("action_limit", c.action_limit, 0.01, 3.2, "rad");
    c.w_q = t.getDoubleIn("w_q", c.w_q, 0, 100, "");
    c.w_c = t.getDoubleIn("w_c", c.w_c, 0, 100, "");
    c.w_e = t.getDoubleIn("w_e", c.w_e, 0, 100, "");
    c.w_tau = t.getDoubleIn("w_tau", c.w_tau, 0, 100, "");
    c.w_grf = t.getDoubleIn("w_grf", c.w_grf, 0, 100, "");
    c.grf_threshold = t.getDoubleIn("grf_threshold", c.grf_threshold, 0.5, 5, "body weights");
    c.w_rate = t.getDoubleIn("w_rate", c.w_rate, 0, 100, "");
    c.k_q = t.getDoubleIn("k_q", c.k_q, 0, 1e4, "1/rad^2");
    c.k_c = t.getDoubleIn("k_c", c.k_c, 0, 1e4, "1/m^2");
    c.k_e = t.getDoubleIn("k_e", c.k_e, 0, 1e4, "1/m^2");
    c.torque_scale = t.getDoubleIn("torque_scale", c.torque_scale, 1e-3, 1e4, "N m");
    c.reward_scale = t.getDoubleIn("reward_scale", c.reward_scale, 1e-6, 1e6, "");
    c.push_max = t.getDoubleIn("push_max", c.push_max, 0, 1e4, "N");
    c.push_direction_max = t.getDoubleIn("push_direction_max", c.push_direction_max, 0, 180, "deg");
    c.push_duration = t.getDoubleIn("push_duration", c.push_duration, 1e-3, 10, "s");
    c.first_push_min = t.getDoubleIn("first_push_min", c.first_push_min, 0, 3600, "s");
    c.first_push_max = t.getDoubleIn("first_push_max", c.first_push_max, c.first_push_min, 3600, "s");
    c.push_interval_min = t.getDoubleIn("push_interval_min", c.push_interval_min, 0.1, 3600, "s");
    c.push_interval_max = t.getDoubleIn("push_interval_max", c.push_interval_max, c.push_interval_min, 3600, "s");
    c.max_com_deviation = t.getDoubleIn("max_com_deviation", c.max_com_deviation, 0.01, 100, "m");
    if (t.has("human_profile"))
        c.human_profile = model::parseHumanProfile(t.requireString("human_profile"), t.where("human_profile"));
    c.target_lead = t.getDoubleIn("target_lead", c.target_lead, 0, 0.2, "s");
    c.phase_rate_action = t.getBool("phase_rate_action", c.phase_rate_action);
    c.phase_rate_min = t.getDoubleIn("phase_rate_min", c.phase_rate_min, 0.1, 1.0, "");
    c.phase_rate_max = t.getDoubleIn("phase_rate_max", c.phase_rate_max, 1.0, 3.0, "");
    c.reference_stride_scale = t.getDoubleIn("reference_stride_scale", c.reference_stride_scale, 0.5, 1.5, "");
    c.reference_cadence_scale = t.getDoubleIn("reference_cadence_scale", c.reference_cadence_scale, 0.5, 1.5, "");
    c.exo = t.getString("exo", c.exo);
    model::parseExoVariant(c.exo, t.where("exo"));
    const std::string sync = t.getString("phase_sync", c.phase_sync == WalkTaskConfig::PhaseSync::kClock ? "clock" : "touchdown");
    if (sync == "clock") c.phase_sync = WalkTaskConfig::PhaseSync::kClock;
    else if (sync == "touchdown") c.phase_sync = WalkTaskConfig::PhaseSync::kTouchdown;
    else throw InputError(fmt::format("{}: '{}', expected \"clock\" or \"touchdown\"", t.where("phase_sync"), sync));
    c.phase_sync_max_jump = t.getDoubleIn("phase_sync_max_jump", c.phase_sync_max_jump, 1e-3, 0.5, "cycles");
    c.phase_sync_min_clear = t.getDoubleIn("phase_sync_min_clear", c.phase_sync_min_clear, 0, 10, "s");
    c.phase_sync_blend = t.getDoubleIn("phase_sync_blend", c.phase_sync_blend, 0, 1, "s");
    if (t.has("integrator")) {
        c.integrator = model::parseIntegratorKind(t.requireString("integrator"), t.where("integrator"));
        if (c.integrator != model::IntegratorKind::SemiExplicitEuler && c.integrator != model::IntegratorKind::ImplicitDampingEuler)
            throw InputError(fmt::format("{} = '{}': expected a fixed-step integrator, semi_explicit_euler or "
                                         "implicit_damping_euler (a rollout's cost must not depend on its state)",
                                         t.where("integrator"), model::toString(c.integrator)));
    }
    c.substep = t.getDoubleIn("substep", c.substep, 1e-5, 0.002, "s");
    {
        model::IntegratorConfig ic;
        const double ratio = ic.control_interval / c.substep;
        if (std::abs(ratio - std::round(ratio)) > 1e-6)
            throw InputError(fmt::format("{} = {} s: expected a divisor of the {} s control interval", t.where("substep"),
                                         c.substep, ic.control_interval));
    }
    if (auto pd = t.getTable("pd_gain_scale")) {
        c.pd_gain_scale.clear();
        for (const std::string& name : pd->keys())
            c.pd_gain_scale.emplace_back(name, pd->requireDoubleIn(name, 0.01, 10, ""));
        pd->finish();
    }
    t.finish();
}

model::ReferenceMotion loadWalkReference(const model::HumanExoSystem& system, const WalkTaskConfig& task) {
    const model::ReferenceMotion clip = model::ReferenceMotion::loadTable(model::ReferenceMotion::defaultTablePath(), system);
    return clip.withGaitScale(system, task.reference_stride_scale, task.reference_cadence_scale,
                              "[env] reference_stride_scale, reference_cadence_scale");
}

model::ModelConfig makeWalkerModelConfig(const WalkTaskConfig& task) {
    model::ModelConfig mc;
    mc.human.profile = task.human_profile;
    mc.exo.variant = model::parseExoVariant(task.exo, "[env] exo");
    mc.integrator.kind = task.integrator;
    mc.integrator.substep = task.substep;
    return mc;
}

namespace {

// [env] of a config file over `c` (a file without it leaves `c`).
WalkTaskConfig readWalkTaskConfigFile(const std::string& path, WalkTaskConfig c) {
    if (path.empty()) return c;
    toml::table root = parseTomlFile(path);
    if (const toml::table* env = root["env"].as_table()) {
        StrictTable t(*env, path, "[env]");
        readWalkTaskConfig(t, c);
    }
    return c;
}

}  // namespace

WalkTaskConfig loadWalkTaskConfig(const std::string& path) { return readWalkTaskConfigFile(path, {}); }

WalkTaskConfig loadTrainedWalkTaskConfig(const std::string& path) {
    WalkTaskConfig c;
    c.human_profile = model::HumanProfile::Paper;  // what a config without the key was trained on
    return readWalkTaskConfigFile(path, c);
}

namespace {

// Mirror partner and sign of each of the 23 coordinates (docs/notation.md order).
struct MirrorEntry {
    int partner;
    double sign;
};
constexpr MirrorEntry kCoordinateMirror[kWalkActionSize] = {
    {6, 1},  {7, 1},  {8, 1},  {9, 1},  {10, 1}, {11, 1},   // left leg -> right leg
    {0, 1},  {1, 1},  {2, 1},  {3, 1},  {4, 1},  {5, 1},    // right leg -> left leg
    {12, 1}, {13, -1}, {14, -1},                            // lumbar extension, bending, rotation
    {19, 1}, {20, 1}, {21, 1}, {22, 1},                     // left arm -> right arm
    {15, 1}, {16, 1}, {17, 1}, {18, 1}};                    // right arm -> left arm

void mirrorCoordinates(const double* in, double* out) {
    for (int i = 0; i < kWalkActionSize; ++i) out[i] = kCoordinateMirror[i].sign * in[kCoordinateMirror[i].partner];
}

}  // namespace

Eigen::VectorXd mirrorWalkObservation(const Eigen::VectorXd& o) {
    if (o.size() != kWalkObservationSize)
        throw std::invalid_argument(fmt::format("mirrorWalkObservation: {} entries, expected {}", o.size(), kWalkObservationSize));
    Eigen::VectorXd m(kWalkObservationSize);
    mirrorCoordinates(o.data(), m.data());
    mirrorCoordinates(o.data() + 23, m.data() + 23);
    m[46] = o[46], m[47] = o[47], m[48] = -o[48];     // COM velocity
    m[49] = -o[49], m[50] = -o[50], m[51] = o[51];    // COM angular velocity
    m[52] = std::fmod(o[52] + 0.5, 1.0);
    return m;
}

Eigen::VectorXd mirrorWalkAction(const Eigen::VectorXd& a) {
    if (a.size() != kWalkActionSize && a.size() != kWalkActionSize + 1)
        throw std::invalid_argument(fmt::format("mirrorWalkAction: {} entries, expected {} or {} (with the phase rate)",
                                                a.size(), kWalkActionSize, kWalkActionSize + 1));
    Eigen::VectorXd m(a.size());
    mirrorCoordinates(a.data(), m.data());
    if (a.size() > kWalkActionSize) m[kWalkActionSize] = a[kWalkActionSize];  // a clock's speed has no side
    return m;
}

namespace {

// End effectors: the feet's COMs and the hands (twice the forearm COM offset from the elbow).
struct EndEffector {
    const char* body;
    bool hand;
};
constexpr EndEffector kEndEffectors[4] = {{"foot_l", false}, {"foot_r", false}, {"forearm_l", true}, {"forearm_r", true}};

}  // namespace

WalkTask::WalkTask(const model::HumanExoSystem& system, const model::ReferenceMotion& reference, WalkTaskConfig config)
    : m_system(system), m_reference(reference), m_config(std::move(config)), m_gains(controllers::defaultPdGains()),
      m_delay(model::delayInSteps(m_config.observation_delay, system.getConfig().integrator.control_interval,
                                  "[env] observation_delay")),
      m_weight((system.getHumanMass() + system.getExoMass()) * 9.80665) {
    for (const auto& [name, factor] : m_config.pd_gain_scale) {
        const int i = system.findCoordinate(name);
        if (i < 0)
            throw InputError(fmt::format("[env] pd_gain_scale: '{}' is not an actuated coordinate (e.g. hip_flexion_l)", name));
        m_gains.kp[i] *= factor;
        m_gains.kd[i] *= factor;
    }
    m_scratch = system.makeDefaultState();
    if (m_config.phase_sync == WalkTaskConfig::PhaseSync::kTouchdown)
        for (int foot = 0; foot < 2; ++foot)
            if (reference.getTouchdownPhases()[foot] < 0)
                throw InputError(fmt::format("[env] phase_sync = \"touchdown\": the reference's {} foot never leaves the "
                                             "ground, so it has no landing to reset the phase to",
                                             foot == 0 ? "left" : "right"));
}

WalkTask::Targets WalkTask::targetsOf(const SimTK::State& s) const {
    Targets t;
    t.com = m_system.calcHumanComPosition(s);
    for (int k = 0; k < 4; ++k) {
        const SimTK::MobilizedBody& b = m_system.getBody(kEndEffectors[k].body);
        const SimTK::Vec3 station = kEndEffectors[k].hand ? 2.0 * b.getBodyMassCenterStation(s) : b.getBodyMassCenterStation(s);
        t.ee[k] = b.findStationLocationInGround(s, station) - t.com;
    }
    return t;
}

void WalkTask::reset(const SimTK::State& s, double offset) {
    m_offset = offset;
    m_rate = 1;
    m_lastRecord = s.getTime();
    m_shift = 0;
    m_delay.reset(model::calcHumanObservation(m_system, s));
    m_phaseResets = m_phaseResetsSkipped = 0;
    m_peakVerticalGrf = 0;
    if (m_config.phase_sync == WalkTaskConfig::PhaseSync::kTouchdown)
        for (int foot = 0; foot < 2; ++foot) m_clearSince[foot] = m_system.calcFootSphereDepth(s, foot) > 0 ? -1 : s.getTime();
}

void WalkTask::setPhaseRate(const Eigen::VectorXd& a) {
    if (!m_config.phase_rate_action || a.size() <= kWalkActionSize) return;
    const double r = 1.0 + a[kWalkActionSize];
    m_rate = std::isfinite(r) ? std::clamp(r, m_config.phase_rate_min, m_config.phase_rate_max) : 1.0;
}

void WalkTask::record(const SimTK::State& s) {
    if (m_rate != 1.0) m_offset += (m_rate - 1.0) * (s.getTime() - m_lastRecord);
    m_lastRecord = s.getTime();
    m_delay.push(model::calcHumanObservation(m_system, s));
    if (m_config.w_grf > 0) {
        const std::array<SimTK::Vec3, 2> F = m_system.calcFootGroundForces(s);
        m_peakVerticalGrf = std::max(m_peakVerticalGrf, (F[0][1] + F[1][1]) / m_weight);
    }
    if (m_config.phase_sync == WalkTaskConfig::PhaseSync::kTouchdown) syncPhaseToTouchdowns(s);
}

void WalkTask::syncPhaseToTouchdowns(const SimTK::State& s) {
    const double t = s.getTime();
    if (m_shift != 0 && t >= m_shiftStart + m_shiftDuration) {  // a blended reset is complete
        m_offset += m_shift;
        m_shift = 0;
    }
    for (int foot = 0; foot < 2; ++foot) {
        if (m_system.calcFootSphereDepth(s, foot) <= 0) {
            if (m_clearSince[foot] < 0) m_clearSince[foot] = t;
            continue;
        }
        const bool landing = m_clearSince[foot] >= 0 && t - m_clearSince[foot] >= m_config.phase_sync_min_clear - 1e-9;
        m_clearSince[foot] = -1;
        if (!landing) continue;
        // A reset still blending in (a landing within phase_sync_blend of the last) stops where it
        // is, and the new one starts from there: the clip time stays continuous.
        if (m_shift != 0) {
            m_offset = clipTime(s) - t;
            m_shift = 0;
        }
        // The shortest move of the phase onto the clip's landing phase of this foot.
        double jump = m_reference.getTouchdownPhases()[foot] - m_reference.phaseAt(clipTime(s));
        jump -= std::floor(jump + 0.5);
        if (std::abs(jump) > m_config.phase_sync_max_jump) {
            ++m_phaseResetsSkipped;
            continue;
        }
        if (m_config.phase_sync_blend > 0) {
            m_shift = jump * m_reference.getPeriod();
            m_shiftStart = t;
            m_shiftDuration = m_config.phase_sync_blend;
        } else {
            m_offset += jump * m_reference.getPeriod();
        }
        ++m_phaseResets;
    }
}

Eigen::VectorXd WalkTask::observe(const SimTK::State& s) const {
    Eigen::VectorXd o(kWalkObservationSize);
    const auto& d = m_delay.delayed();
    for (int k = 0; k < 52; ++k) o[k] = d[k];
    o[52] = m_reference.phaseAt(clipTime(s));
    return o;
}

void WalkTask::commands(const SimTK::State& s, const Eigen::VectorXd& a, std::vector<model::JointCommand>& out) const {
    const model::ReferencePose ref = m_reference.sample(clipTime(s) + m_config.target_lead);
    out.resize(kWalkActionSize);
    const double lim = m_config.action_limit;
    for (int i = 0; i < kWalkActionSize; ++i) {
        const double offset = std::isfinite(a[i]) ? std::clamp(a[i], -lim, lim) : 0.0;
        out[i] = {ref.q[i] + offset, ref.u[i], m_gains.kp[i], m_gains.kd[i], 0.0, m_gains.tau_max[i]};
    }
}

WalkRewardTerms WalkTask::calcRewardTerms(const SimTK::State& s) const {
    const model::ReferencePose ref = m_reference.sample(clipTime(s));
    double q[23], tau[23];
    m_system.getCoordinateValues(s, q);
    m_system.calcJointTorques(s, tau);
    WalkRewardTerms t;
    double eq = 0, etau = 0;
    for (int i = 0; i < 23; ++i) {
        t.pose_error[i] = q[i] - ref.q[i];
        eq += t.pose_error[i] * t.pose_error[i];
        etau += (tau[i] / m_config.torque_scale) * (tau[i] / m_config.torque_scale);
    }
    const Targets want = targetsOf(referenceStateAt(clipTime(s))), have = targetsOf(s);
    SimTK::Vec3 d = have.com - want.com;
    const double ec = d.normSqr();
    d[1] = 0;
    t.com_deviation = d.norm();
    double ee = 0;
    for (int k = 0; k < 4; ++k) ee += (have.ee[k] - want.ee[k]).normSqr();
    const auto& c = m_config;
    t.pose = std::exp(-c.k_q * eq);
    t.com = std::exp(-c.k_c * ec);
    t.end_effector = std::exp(-c.k_e * ee);
    t.torque_sq = etau;
    t.total = c.reward_scale * (c.w_q * t.pose + c.w_c * t.com + c.w_e * t.end_effector - c.w_tau * t.torque_sq);
    if (c.w_grf > 0) {  // only then: without it the reward is the paper's, bit for bit
        t.grf_excess = std::max(0.0, m_peakVerticalGrf - c.grf_threshold);
        t.total -= c.reward_scale * c.w_grf * t.grf_excess * t.grf_excess;
    }
    if (c.phase_rate_action) t.phase_rate_offset = m_rate - 1.0;
    if (c.w_rate > 0)  // only then, as the landing penalty: without it the reward is unchanged, bit for bit
        t.total -= c.reward_scale * c.w_rate * t.phase_rate_offset * t.phase_rate_offset;
    return t;
}

const SimTK::State& WalkTask::referenceStateAt(double clip_time) const {
    // The pose is a function of the clip time alone, and applyReferencePose sets every coordinate
    // and speed (the exo's from the human's), so a kept State is the one a new one would be.
    if (!(clip_time == m_scratchClipTime.t)) {
        model::applyReferencePose(m_system, m_reference.sample(clip_time), m_scratch);
        m_scratchClipTime.t = clip_time;
    }
    return m_scratch;
}

double WalkTask::comDeviation(const SimTK::State& s) const {
    SimTK::Vec3 d = m_system.calcHumanComPosition(s) - m_system.calcHumanComPosition(referenceStateAt(clipTime(s)));
    d[1] = 0;
    return d.norm();
}

WalkEnv::WalkEnv(const WalkTaskConfig& config) : m_config(config) {
    m_baseConfig = config;
    const model::ModelConfig mc = makeWalkerModelConfig(config);
    m_system = std::make_unique<model::HumanExoSystem>(model::loadHumanDescription(model::defaultHumanDescriptionPath()), mc);
    m_reference = std::make_unique<model::ReferenceMotion>(loadWalkReference(*m_system, config));
    m_task = std::make_unique<WalkTask>(*m_system, *m_reference, config);
    m_sim = std::make_unique<model::Simulation>(*m_system);
    m_initial = m_system->makeDefaultState();
}

WalkEnv::WalkEnv(const WalkTaskConfig& config, WalkCurriculumConfig curriculum,
                 std::shared_ptr<const WalkCurriculumLevel> level)
    : WalkEnv(config) {
    m_curriculum = std::move(curriculum);
    m_level = std::move(level);
}

void WalkEnv::schedulePushes() {
    const auto& c = m_config;
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    std::vector<model::Push> pushes;
    double t = m_startTime + c.first_push_min + (c.first_push_max - c.first_push_min) * u01(m_rng);
    const double end = m_startTime + c.episode_seconds;
    while (t < end) {
        model::Push p;
        const double scale = m_level ? m_level->push_scale : 1.0;
        p.magnitude = c.push_max * scale * u01(m_rng);
        p.direction = (2 * u01(m_rng) - 1) * c.push_direction_max * SimTK::Pi / 180.0;
        p.start = t;
        p.duration = c.push_duration;
        pushes.push_back(p);
        t += c.push_interval_min + (c.push_interval_max - c.push_interval_min) * u01(m_rng);
    }
    m_sim->setPushes(std::move(pushes));
}

std::unique_ptr<WalkEnv> makeWalkEnvAtLevel(const WalkTaskConfig& task, const std::string& curriculumFile, double assist,
                                            double pushScale, const std::string& assistName,
                                            const std::string& pushScaleName) {
    if (!(assist >= 0 && assist <= 1)) throw InputError(fmt::format("{} = {}: expected 0..1", assistName, assist));
    if (!(pushScale >= 0 && pushScale <= 1))
        throw InputError(fmt::format("{} = {}: expected 0..1", pushScaleName, pushScale));
    WalkCurriculumConfig curriculum;
    if (!curriculumFile.empty()) curriculum = loadWalkCurriculumConfig(curriculumFile);
    if (assist > 0 && !curriculum.enabled)
        throw InputError(fmt::format("{} = {}: {} has no [curriculum] with enabled = true, so no assistant gains",
                                     assistName, assist, curriculumFile.empty() ? "the default task" : curriculumFile));
    curriculum.enabled = true;
    return std::make_unique<WalkEnv>(task, curriculum, std::make_shared<WalkCurriculumLevel>(WalkCurriculumLevel{assist, pushScale}));
}

void WalkEnv::setPushes(std::vector<model::Push> pushes) {
    for (model::Push& p : pushes) p.start += m_startTime;
    m_sim->setPushes(std::move(pushes));
}

void WalkEnv::setSchedule(std::shared_ptr<const WalkSchedule> schedule, std::shared_ptr<const ScheduleClock> clock) {
    m_schedule = std::move(schedule);
    m_clock = std::move(clock);
}

Eigen::VectorXd WalkEnv::reset(std::uint64_t seed) {
    if (m_schedule && m_clock && !m_schedule->empty()) {
        WalkTaskConfig next = m_schedule->apply(m_baseConfig, m_clock->iteration);
        if (next.k_q != m_config.k_q || next.target_lead != m_config.target_lead || next.w_grf != m_config.w_grf ||
            next.w_tau != m_config.w_tau || next.phase_rate_max != m_config.phase_rate_max || next.w_rate != m_config.w_rate ||
            next.pd_gain_scale != m_config.pd_gain_scale) {
            m_config = std::move(next);
            m_task = std::make_unique<WalkTask>(*m_system, *m_reference, m_config);
        }
    }
    m_rng.seed(seed);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    // Start at a random phase of the clip, in its pose and velocity (Reference State Init).
    const double clipStart = u01(m_rng) * m_reference->getPeriod();
    const SimTK::State s = model::makeReferenceStartState(*m_system, *m_reference, clipStart, &m_initial);
    m_startTime = 0.0;
    m_sim->initialize(s);
    m_task->reset(m_sim->getState(), clipStart);
    m_lastTerms = WalkRewardTerms{};
    schedulePushes();
    return m_task->observe(m_sim->getState());
}

namespace {

/// The walk env's person: the task's servo targets for an action held over one policy interval.
class HeldActionController : public controllers::HumanController {
public:
    HeldActionController(WalkTask& task, const Eigen::VectorXd& action) : m_task(task), m_action(action) {}
    void reset(const model::HumanExoSystem&, const SimTK::State&) override {}
    void compute(const model::HumanExoSystem&, const SimTK::State& state,
                 std::vector<model::JointCommand>& commands) override {
        m_task.commands(state, m_action, commands);
    }

private:
    WalkTask& m_task;
    const Eigen::VectorXd& m_action;
};

}  // namespace

StepResult WalkEnv::step(const Eigen::VectorXd& action) {
    StepResult r;
    const double assist = m_level && m_curriculum.enabled ? m_level->assist : 0.0;
    m_task->setPhaseRate(action);
    m_task->beginInterval();
    HeldActionController person(*m_task, action);
    controllers::ControlStep controlStep(*m_sim, person);
    for (int k = 0; k < m_config.policy_interval_steps; ++k) {
        if (assist > 0) {
            const SimTK::State& now = m_sim->getState();
            m_sim->setPelvisAssist(calcAssistWrench(m_curriculum, assist, *m_system, now,
                                                    m_reference->sample(m_task->clipTime(now))));
        } else {
            // The assistant is gone (the level reached 0, perhaps in the middle of an episode that
            // began at 0.01): its last wrench must not stay applied.
            m_sim->setPelvisAssist(SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
        }
        const controllers::StepReport& report = controlStep.advance();
        if (report.diverged) {
            m_lastTerms = WalkRewardTerms{};
            // A diverging simulation ends the episode as a failure; it is reported, not fatal.
            r.end = StepEnd::kTerminated;
            r.observation = m_task->observe(m_sim->getState());
            r.reward = 0.0;
            return r;
        }
        m_task->record(m_sim->getState());
        if (report.fall.fell) {
            r.end = StepEnd::kTerminated;
            break;
        }
    }
    const SimTK::State& s = m_sim->getState();
    r.observation = m_task->observe(s);
    m_lastTerms = m_task->calcRewardTerms(s);
    r.reward = m_lastTerms.total;
    if (!std::isfinite(r.reward) || !r.observation.allFinite()) {
        // A state the integrator accepted but whose torques or kinematics are not finite (seen in
        // the first rollouts of a random policy on a Release Simbody): a failure, not a crash.
        r.end = StepEnd::kTerminated;
        r.reward = 0.0;
        m_lastTerms = WalkRewardTerms{};
        r.observation = r.observation.unaryExpr([](double v) { return std::isfinite(v) ? v : 0.0; });
        return r;
    }
    // The reward's own COM offset, not comDeviation(s): that would redo the reference pose's kinematics.
    if (r.end == StepEnd::kContinue && m_lastTerms.com_deviation > m_config.max_com_deviation) r.end = StepEnd::kTerminated;
    if (r.end == StepEnd::kContinue && s.getTime() >= m_startTime + m_config.episode_seconds - 1e-9)
        r.end = StepEnd::kTruncated;
    return r;
}

WalkPolicyController::WalkPolicyController(const model::HumanExoSystem& system, const model::ReferenceMotion& reference,
                                           const ExportedPolicy& policy, WalkTaskConfig config, double offset)
    : m_task(system, reference, std::move(config)), m_policy(policy), m_offset(offset),
      m_action(Eigen::VectorXd::Zero(walkActionSize(m_task.getConfig()))) {
    if (policy.getObservationSize() != kWalkObservationSize || policy.getActionSize() != walkActionSize(m_task.getConfig()))
        throw InputError(fmt::format("walking policy has {} inputs and {} outputs: expected {} and {} ([env] "
                                     "phase_rate_action = {})",
                                     policy.getObservationSize(), policy.getActionSize(), kWalkObservationSize,
                                     walkActionSize(m_task.getConfig()), m_task.getConfig().phase_rate_action));
}

void WalkPolicyController::reset(const model::HumanExoSystem&, const SimTK::State& state) {
    m_task.reset(state, m_offset);
    m_step = 0;
}

void WalkPolicyController::compute(const model::HumanExoSystem&, const SimTK::State& state,
                                   std::vector<model::JointCommand>& commands) {
    if (m_step > 0) m_task.record(state);
    if (m_step % m_task.getConfig().policy_interval_steps == 0) {
        const Eigen::VectorXf o = m_task.observe(state).cast<float>();
        Eigen::VectorXf a(m_action.size());
        m_policy.calcAction(o.data(), a.data());
        m_action = a.cast<double>();
        m_task.setPhaseRate(m_action);
    }
    m_task.commands(state, m_action, commands);
    ++m_step;
}

}  // namespace exoguard::learning
