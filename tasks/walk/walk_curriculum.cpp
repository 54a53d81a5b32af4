#include "tasks/walk/walk_curriculum.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include <fmt/format.h>

#include "model/human_exo_system.h"
#include "config/input_error.h"
#include "model/reference_motion.h"

namespace exoguard::learning {

void readWalkCurriculumConfig(StrictTable& t, WalkCurriculumConfig& c) {
    c.enabled = t.getBool("enabled", c.enabled);
    c.assist_position_kp = t.getDoubleIn("assist_position_kp", c.assist_position_kp, 0, 1e6, "N/m");
    c.assist_position_kd = t.getDoubleIn("assist_position_kd", c.assist_position_kd, 0, 1e5, "N s/m");
    c.assist_rotation_kp = t.getDoubleIn("assist_rotation_kp", c.assist_rotation_kp, 0, 1e5, "N m/rad");
    c.assist_rotation_kd = t.getDoubleIn("assist_rotation_kd", c.assist_rotation_kd, 0, 1e4, "N m s/rad");
    c.initial_assist = t.getDoubleIn("initial_assist", c.initial_assist, 0, 1, "");
    c.initial_push_scale = t.getDoubleIn("initial_push_scale", c.initial_push_scale, 0, 1, "");
    c.advance_episode_fraction = t.getDoubleIn("advance_episode_fraction", c.advance_episode_fraction, 0, 1, "");
    c.retreat_episode_fraction = t.getDoubleIn("retreat_episode_fraction", c.retreat_episode_fraction, 0, 1, "");
    if (c.retreat_episode_fraction > 0 && c.retreat_episode_fraction >= c.advance_episode_fraction)
        throw InputError(fmt::format("{}: retreat_episode_fraction = {} must be below advance_episode_fraction = {}",
                                     t.where("retreat_episode_fraction"), c.retreat_episode_fraction,
                                     c.advance_episode_fraction));
    c.advance_min_reward_per_step =
        t.getDoubleIn("advance_min_reward_per_step", c.advance_min_reward_per_step, 0, 1, "reward per control step");
    c.assist_step = t.getDoubleIn("assist_step", c.assist_step, 1e-6, 1, "");
    c.push_step = t.getDoubleIn("push_step", c.push_step, 1e-6, 1, "");
    t.finish();
}

WalkCurriculumConfig loadWalkCurriculumConfig(const std::string& path) {
    WalkCurriculumConfig c;
    if (path.empty()) return c;
    toml::table root = parseTomlFile(path);
    if (const toml::table* cur = root["curriculum"].as_table()) {
        StrictTable t(*cur, path, "[curriculum]");
        readWalkCurriculumConfig(t, c);
    }
    return c;
}

WalkCurriculumLevel advanceCurriculum(const WalkCurriculumConfig& c, WalkCurriculumLevel level, const IterationLog& row,
                                      double episode_seconds, double control_seconds_per_step) {
    if (!c.enabled || !std::isfinite(row.meanEpisodeLength)) return level;
    const double seconds = row.meanEpisodeLength * control_seconds_per_step;
    if (seconds < c.retreat_episode_fraction * episode_seconds) {
        if (level.push_scale > 0)
            level.push_scale = std::max(0.0, level.push_scale - c.push_step);
        else
            level.assist = std::min(1.0, level.assist + c.assist_step);
        return level;
    }
    if (seconds < c.advance_episode_fraction * episode_seconds) return level;
    if (c.advance_min_reward_per_step > 0 &&
        !(row.meanReturn / row.meanEpisodeLength >= c.advance_min_reward_per_step))
        return level;  // long episodes, but not imitating well enough yet: hold
    if (level.assist > 0)
        level.assist = std::max(0.0, level.assist - c.assist_step);
    else
        level.push_scale = std::min(1.0, level.push_scale + c.push_step);
    return level;
}

namespace {
struct Row {
    std::int64_t iteration;
    WalkCurriculumLevel level;
};

std::vector<Row> readRows(const std::filesystem::path& path) {
    std::vector<Row> rows;
    std::ifstream in(path);
    if (!in) return rows;
    std::string line;
    std::getline(in, line);  // header
    int lineNo = 1;
    while (std::getline(in, line)) {
        ++lineNo;
        if (line.empty()) continue;
        std::replace(line.begin(), line.end(), ',', ' ');
        std::istringstream ss(line);
        Row r{};
        if (!(ss >> r.iteration >> r.level.assist >> r.level.push_scale))
            throw InputError(fmt::format("{}:{}: expected 'iteration,assist,push_scale'", path.string(), lineNo));
        rows.push_back(r);
    }
    return rows;
}
}  // namespace

WalkCurriculumLevel CurriculumHistory::levelAt(std::int64_t iteration, WalkCurriculumLevel fallback) const {
    WalkCurriculumLevel level = fallback;
    for (const Row& r : readRows(m_path))
        if (r.iteration <= iteration) level = r.level;
    return level;
}

void CurriculumHistory::append(std::int64_t iteration, const WalkCurriculumLevel& level) const {
    std::vector<Row> rows = readRows(m_path);
    rows.erase(std::remove_if(rows.begin(), rows.end(), [&](const Row& r) { return r.iteration >= iteration; }),
               rows.end());
    rows.push_back({iteration, level});
    const std::filesystem::path tmp = m_path.string() + ".tmp";
    {
        std::ofstream out(tmp);
        out << "iteration,assist,push_scale\n";
        // Shortest round-trip digits: a resumed run must read back the level it left, bit for bit
        // (0.7200000000000003 read as 0.72 gave another assistant and other rollouts).
        for (const Row& r : rows) out << fmt::format("{},{},{}\n", r.iteration, r.level.assist, r.level.push_scale);
    }
    std::filesystem::rename(tmp, m_path);
}

SimTK::SpatialVec calcAssistWrench(const WalkCurriculumConfig& c, double level, const model::HumanExoSystem& system,
                                   const SimTK::State& s, const model::ReferencePose& ref) {
    if (level <= 0) return {SimTK::Vec3(0), SimTK::Vec3(0)};
    const SimTK::MobilizedBody& pelvis = system.getPelvis();
    const SimTK::Transform& X_GP = pelvis.getBodyTransform(s);
    const SimTK::SpatialVec& V_GP = pelvis.getBodyVelocity(s);
    SimTK::Vec3 dp = ref.X_GP.p() - X_GP.p(), dv = ref.V_GP[1] - V_GP[1];
    dp[1] = 0;  // never hold the body up: the legs carry its weight
    dv[1] = 0;
    const SimTK::Vec3 force = level * (c.assist_position_kp * dp + c.assist_position_kd * dv);
    // Orientation error as the rotation vector of R_ref R^T, expressed in G.
    const SimTK::Rotation R_err = ref.X_GP.R() * ~X_GP.R();
    const SimTK::Vec4 aa = R_err.convertRotationToAngleAxis();
    const SimTK::Vec3 rotvec = aa[0] * SimTK::Vec3(aa[1], aa[2], aa[3]);
    const SimTK::Vec3 torque =
        level * (c.assist_rotation_kp * rotvec + c.assist_rotation_kd * (ref.V_GP[0] - V_GP[0]));
    return {torque, force};
}

}  // namespace exoguard::learning
