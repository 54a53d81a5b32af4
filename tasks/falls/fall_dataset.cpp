#include "tasks/falls/fall_dataset.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <random>
#include <sstream>

#include <fmt/format.h>

#include "controllers/pd_gains.h"
#include "controllers/rollout.h"
#include "tasks/walk/walker_scene.h"
#include "controllers/pd_hold_controller.h"
#include "config/atomic_file.h"
#include "rl/binary_io.h"
#include "rl/mpi_context.h"
#include "config/input_error.h"
#include "model/model_description.h"
#include "model/quaternion.h"
#include "model/simulation.h"

namespace exoguard::learning {

namespace {

constexpr const char* kMagic = "# exoguard fall dataset";
constexpr int kFormatVersion = 1;

std::uint64_t splitmix64(std::uint64_t x) {
    x += 0x9E3779B97F4A7C15ULL;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
    return x ^ (x >> 31);
}

/// The seed of one attempt of one sample: independent of the rank that simulates it.
std::uint64_t sampleSeed(std::uint64_t seed, long long index, int attempt) {
    return splitmix64(splitmix64(splitmix64(seed) ^ static_cast<std::uint64_t>(index)) ^
                      static_cast<std::uint64_t>(attempt));
}

std::string fileChecksum(const std::string& path) {
    try {
        const std::string bytes = readWholeFile(path);
        return fmt::format("{:016x}", calcFnv1a64(bytes.data(), bytes.size()));
    } catch (const std::exception&) {
        return "unreadable";
    }
}

class StandingWalker : public FallDatasetWalker {
public:
    explicit StandingWalker(const model::ModelConfig& config)
        : m_sys(model::loadHumanDescription(model::defaultHumanDescriptionPath()), config),
          m_s0(m_sys.makeDefaultState()) {
        m_sys.getCoordinateValues(m_s0, m_pose.data());
    }
    const model::HumanExoSystem& getSystem() const override { return m_sys; }
    std::unique_ptr<controllers::HumanController> start(double, SimTK::State& state, double& phase) const override {
        state = m_s0;
        state.setTime(0.0);
        phase = 0.0;
        return std::make_unique<controllers::PdHoldController>(controllers::defaultPdGains(), m_pose,
                                                              controllers::defaultBalanceGains(m_sys.getHumanProfile()));
    }
    nlohmann::json describe() const override {
        return {{"kind", "standing"},
                {"controller", "PdHoldController (default PD gains, ankle balance) holding the default pose"},
                {"exo", model::toString(m_sys.getConfig().exo.variant)},
                {"human_profile", model::toString(m_sys.getHumanProfile())}};
    }

private:
    model::HumanExoSystem m_sys;
    SimTK::State m_s0;
    std::array<double, controllers::kNumActuated> m_pose{};
};

class PolicyWalker : public FallDatasetWalker {
public:
    PolicyWalker(const ExportedPolicy& policy, const WalkTaskConfig& task, const std::string& dir)
        : m_walker{dir, policy, task}, m_scene(m_walker) {}
    const model::HumanExoSystem& getSystem() const override { return m_scene.getSystem(); }
    std::unique_ptr<controllers::HumanController> start(double u01, SimTK::State& state, double& phase) const override {
        phase = u01 * m_scene.getPeriod();
        state = m_scene.makeStartState(phase);
        return m_scene.makeWalker(phase);
    }
    nlohmann::json describe() const override {
        return {{"kind", "policy"},
                {"policy_dir", m_walker.dir},
                {"policy_fnv1a64", fileChecksum(m_walker.dir + "/policy.exgp")},
                {"train_config_fnv1a64", fileChecksum(m_walker.dir + "/train_config.toml")},
                {"exo", m_walker.task.exo},
                {"gait_period_s", m_scene.getPeriod()}};
    }

private:
    WalkerPolicy m_walker;  // this walker's own copy of the policy (inference uses work buffers)
    WalkerScene m_scene;
};

/// What one control step leaves for a possible observation.
struct StepRecord {
    double t = 0;
    model::DeviceReading reading;
    std::array<double, 23> q{}, u{};
    SimTK::Vec3 p_GP, v_GP, w_GP, p_GCom, v_GCom;
    std::array<double, 4> quat{};
};

StepRecord recordStep(const model::HumanExoSystem& sys, const SimTK::State& s, const model::DeviceReading& delayed) {
    StepRecord r;
    r.t = s.getTime();
    r.reading = delayed;
    sys.getCoordinateValues(s, r.q.data());
    sys.getCoordinateSpeeds(s, r.u.data());
    const SimTK::MobilizedBody& pelvis = sys.getPelvis();
    r.p_GP = pelvis.getBodyOriginLocation(s);
    r.v_GP = pelvis.getBodyOriginVelocity(s);
    r.w_GP = pelvis.getBodyAngularVelocity(s);
    r.quat = model::wxyzFromRotation(pelvis.getBodyRotation(s));
    r.p_GCom = sys.calcHumanComPosition(s);
    r.v_GCom = sys.calcHumanComVelocity(s);
    return r;
}

void fillSample(FallSample& out, const StepRecord& r) {
    out.observe_time = r.t;
    out.reading = r.reading;
    out.q = r.q;
    out.u = r.u;
    out.p_GP = r.p_GP;
    out.v_GP = r.v_GP;
    out.w_GP = r.w_GP;
    out.quat_GP = r.quat;
    out.p_GCom = r.p_GCom;
    out.v_GCom = r.v_GCom;
}

/// The pushed rollout of one draw and its observations: observation j is `observeAfter[j]` after
/// the push onset, or, if the person falls sooner, at `refallU[j]` of the way from the onset to
/// the fall (a state on the ground is no sample). Runs to the last observation + horizon or the
/// fall. nullopt: the walker fell before the push or the simulation diverged.
std::optional<std::vector<FallSample>> labelPushedRollout(const FallDatasetWalker& walker,
                                                          const FallDatasetOptions& opt, double phaseU,
                                                          const model::Push& push,
                                                          const std::vector<double>& observeAfter,
                                                          const std::vector<double>& refallU) {
    const model::HumanExoSystem& sys = walker.getSystem();
    SimTK::State s0;
    double phase = 0;
    std::unique_ptr<controllers::HumanController> ctrl = walker.start(phaseU, s0, phase);
    model::Simulation sim(sys);
    sim.initialize(s0);
    const double dt = sim.getControlInterval();
    // Step k ends at k dt. Records are kept from the first step ending at or after the onset.
    const long long kPush = std::max(1LL, static_cast<long long>(std::ceil(push.start / dt - 1e-9)));
    const long long kHorizon = std::llround(opt.horizon / dt);
    std::vector<long long> kObs(observeAfter.size());
    for (std::size_t j = 0; j < kObs.size(); ++j)
        kObs[j] = std::max(kPush, std::llround((push.start + observeAfter[j]) / dt));
    const long long kObsLast = *std::max_element(kObs.begin(), kObs.end());
    const long long kEnd = kObsLast + kHorizon;
    std::vector<StepRecord> window;
    window.reserve(static_cast<std::size_t>(kObsLast - kPush + 1));
    controllers::RolloutOptions ro;
    ro.duration = static_cast<double>(kEnd) * dt;
    ro.pushes = {push};
    ro.sensors = opt.sensors;
    ro.record = false;
    const controllers::RolloutResult res = controllers::runRollout(
        sim, *ctrl, nullptr, ro, [&](const controllers::ControlStep& step, const controllers::StepReport&) {
            const long long k = step.getStepCount();
            if (k >= kPush && k <= kObsLast) window.push_back(recordStep(sys, sim.getState(), step.getSensors()->getDelayed()));
            return controllers::MonitorVerdict::kContinue;
        });
    if (res.diverged) return std::nullopt;
    long long kFall = -1;
    double tFall = 0;
    if (res.fell) {
        kFall = res.control_steps;
        if (kFall <= kPush) return std::nullopt;  // fell before (or as) the push began: not its outcome
        tFall = res.fall_time;
    }
    std::vector<FallSample> out(kObs.size());
    for (std::size_t j = 0; j < kObs.size(); ++j) {
        FallSample& x = out[j];
        x.phase = phase;
        x.push = push;
        long long k = kObs[j];  // the step observed
        if (kFall >= 0 && kFall <= k) {
            // Records kPush .. kFall-1 are before the fall: observe one of them instead.
            const long long span = kFall - kPush;
            k = kPush + std::min(span - 1, static_cast<long long>(std::floor(refallU[j] * span)));
        }
        fillSample(x, window[static_cast<std::size_t>(k - kPush)]);
        // The label of the instant observed: a window longer than the horizon can put a redrawn
        // instant more than a horizon before the fall.
        x.fell = kFall >= 0 && kFall - k <= kHorizon;
        x.time_to_fall = x.fell ? tFall - x.observe_time : -1;
    }
    return out;
}

std::string formatLine(const FallSample& x) {
    fmt::memory_buffer b;
    auto num = [&](double v) { fmt::format_to(std::back_inserter(b), ",{:.9g}", v); };
    auto vec = [&](const SimTK::Vec3& v) { num(v[0]); num(v[1]); num(v[2]); };
    fmt::format_to(std::back_inserter(b), "{},{}", x.index, x.attempt);
    num(x.phase);
    num(x.push.magnitude);
    num(x.push.direction * 180.0 / SimTK::Pi);
    num(x.push.start);
    num(x.push.duration);
    num(x.observe_time);
    fmt::format_to(std::back_inserter(b), ",{}", x.fell ? 1 : 0);
    num(x.time_to_fall);
    const model::DeviceReading& r = x.reading;
    vec(r.w_GE); vec(r.dw_GE); vec(r.v_GCom); vec(r.a_GCom);
    for (double v : r.hip_q) num(v);
    for (double v : r.hip_u) num(v);
    for (double v : x.q) num(v);
    for (double v : x.u) num(v);
    vec(x.p_GP);
    for (double v : x.quat_GP) num(v);
    vec(x.v_GP); vec(x.w_GP); vec(x.p_GCom); vec(x.v_GCom);
    b.push_back('\n');
    return fmt::to_string(b);
}

std::vector<std::string> splitCsv(const std::string& line) {
    std::vector<std::string> out;
    std::string cell;
    std::istringstream in(line);
    while (std::getline(in, cell, ',')) out.push_back(cell);
    if (!line.empty() && line.back() == ',') out.emplace_back();
    return out;
}

/// Header lines of a dataset file and the byte offset of the first data line.
struct ParsedHeader {
    nlohmann::json json;
    std::size_t dataOffset = 0;
};

ParsedHeader parseHeader(const std::string& text, const std::string& path) {
    ParsedHeader h;
    const std::size_t e1 = text.find('\n');
    if (e1 == std::string::npos || text.compare(0, e1, kMagic) != 0)
        throw InputError(fmt::format("{}: line 1: expected '{}' (not a fall dataset)", path, kMagic));
    const std::size_t e2 = text.find('\n', e1 + 1);
    if (e2 == std::string::npos || text.compare(e1 + 1, 2, "# ") != 0)
        throw InputError(fmt::format("{}: line 2: expected '# ' and the JSON header", path));
    try {
        h.json = nlohmann::json::parse(text.substr(e1 + 3, e2 - e1 - 3));
    } catch (const nlohmann::json::exception& e) {
        throw InputError(fmt::format("{}: line 2: the JSON header does not parse: {}", path, e.what()));
    }
    const std::size_t e3 = text.find('\n', e2 + 1);
    if (e3 == std::string::npos) throw InputError(fmt::format("{}: line 3: expected the column names", path));
    std::string names;
    for (const auto& c : fallDatasetColumns()) names += (names.empty() ? "" : ",") + c;
    if (text.compare(e2 + 1, e3 - e2 - 1, names) != 0)
        throw InputError(fmt::format("{}: line 3: the column names differ from this version's ({} columns expected)",
                                     path, fallDatasetColumns().size()));
    h.dataOffset = e3 + 1;
    return h;
}

FallSample parseLine(const std::string& line, const std::string& path, long long lineNo) {
    const std::vector<std::string> c = splitCsv(line);
    const std::size_t n = fallDatasetColumns().size();
    if (c.size() != n)
        throw InputError(fmt::format("{}: line {}: {} columns, expected {}", path, lineNo, c.size(), n));
    std::size_t i = 0;
    auto num = [&]() {
        const std::string& t = c[i];
        char* end = nullptr;
        const double v = std::strtod(t.c_str(), &end);
        // The writer never writes a non-finite value; one here is a damaged file (a NaN feature once trained
        // a predictor without a word).
        if (t.empty() || end != t.c_str() + t.size() || !std::isfinite(v))
            throw InputError(fmt::format("{}: line {}: column {} ('{}') = '{}': expected a finite number", path, lineNo,
                                         i + 1, fallDatasetColumns()[i], t));
        ++i;
        return v;
    };
    auto vec = [&]() {
        SimTK::Vec3 v;
        for (int k = 0; k < 3; ++k) v[k] = num();
        return v;
    };
    FallSample x;
    x.index = static_cast<long long>(num());
    x.attempt = static_cast<int>(num());
    x.phase = num();
    x.push.magnitude = num();
    x.push.direction = num() * SimTK::Pi / 180.0;
    x.push.start = num();
    x.push.duration = num();
    x.observe_time = num();
    const double fell = num();
    if (fell != 0 && fell != 1)
        throw InputError(fmt::format("{}: line {}: column 'fell' = {}: expected 0 or 1", path, lineNo, fell));
    x.fell = fell == 1;
    x.time_to_fall = num();
    model::DeviceReading& r = x.reading;
    r.w_GE = vec(); r.dw_GE = vec(); r.v_GCom = vec(); r.a_GCom = vec();
    for (double& v : r.hip_q) v = num();
    for (double& v : r.hip_u) v = num();
    for (double& v : x.q) v = num();
    for (double& v : x.u) v = num();
    x.p_GP = vec();
    for (double& v : x.quat_GP) v = num();
    x.v_GP = vec(); x.w_GP = vec(); x.p_GCom = vec(); x.v_GCom = vec();
    return x;
}

/// Rank 0: prepares `path` (new header, or a checked resume) and returns the samples already in it.
long long prepareFile(const std::string& path, const nlohmann::json& header, const nlohmann::json& definition,
                      int perRollout) {
    namespace fs = std::filesystem;
    if (!fs::exists(path) || fs::file_size(path) == 0) {
        if (fs::path(path).has_parent_path()) fs::create_directories(fs::path(path).parent_path());
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        if (!out) throw InputError(fmt::format("--out {}: cannot create the file", path));
        out << kMagic << "\n# " << header.dump() << "\n";
        std::string names;
        for (const auto& c : fallDatasetColumns()) names += (names.empty() ? "" : ",") + c;
        out << names << "\n";
        if (!out.flush()) throw InputError(fmt::format("--out {}: cannot write the header", path));
        return 0;
    }
    const std::string text = readWholeFile(path);
    const ParsedHeader h = parseHeader(text, path);
    if (!h.json.contains("definition") || h.json["definition"] != definition)
        throw InputError(fmt::format(
            "--out {}: resuming needs the same definition; the file has {} but this run makes {} (use another --out "
            "or the same flags)",
            path, h.json.value("definition", nlohmann::json()).dump(), definition.dump()));
    // Complete lines only: a run killed mid-write leaves a partial last line, dropped here.
    // Whole rollouts only: a run killed mid-write leaves a partial line, or part of a rollout's
    // lines; both are dropped here and simulated again.
    std::size_t pos = h.dataOffset, keep = pos;
    long long count = 0, kept = 0;
    while (true) {
        const std::size_t e = text.find('\n', pos);
        if (e == std::string::npos) break;
        const std::string line = text.substr(pos, e - pos);
        const std::size_t comma = line.find(',');
        if (comma == std::string::npos || std::to_string(count) != line.substr(0, comma))
            throw InputError(fmt::format("{}: data line {}: expected sample {} first", path, count + 1, count));
        ++count;
        pos = e + 1;
        if (count % perRollout == 0) {
            keep = pos;
            kept = count;
        }
    }
    if (keep < text.size()) fs::resize_file(path, keep);
    return kept;
}

std::string progressBar(long long done, long long total, double rate, double eta) {
    const int width = 30;
    const int filled = total > 0 ? static_cast<int>(width * done / total) : width;
    return fmt::format("\rfalls [{}{}] {}/{} ({:.0f}%) {:.2f} samples/s ETA {:.0f} s   ", std::string(filled, '#'),
                       std::string(width - filled, '.'), done, total, total > 0 ? 100.0 * done / total : 100.0, rate,
                       eta);
}

}  // namespace

nlohmann::json FallPushDistribution::toJson() const {
    nlohmann::json j = {{"magnitude_N", {magnitude_min, magnitude_max}},
                        {"direction_deg", {-direction_max_deg, direction_max_deg}},
                        {"duration_s", duration},
                        {"onset_s", {start_min, start_max}},
                        {"law", "uniform magnitude, direction and onset; 0 deg forward, +90 deg to the left"}};
    if (dv_max > 0) j["velocity_change_mps"] = {{"range", {dv_min, dv_max}}, {"pushed_mass_kg", pushed_mass}};
    return j;
}

FallPushDistribution pushDistributionOf(const WalkTaskConfig& task) {
    FallPushDistribution d;
    d.magnitude_max = task.push_max;
    d.direction_max_deg = task.push_direction_max;
    d.duration = task.push_duration;
    d.start_min = task.first_push_min;
    d.start_max = task.first_push_max;
    return d;
}

std::unique_ptr<FallDatasetWalker> makeStandingWalker(const model::ModelConfig& config) {
    return std::make_unique<StandingWalker>(config);
}

std::unique_ptr<FallDatasetWalker> makePolicyWalker(const ExportedPolicy& policy, const WalkTaskConfig& task,
                                                    const std::string& policyDir) {
    return std::make_unique<PolicyWalker>(policy, task, policyDir);
}

nlohmann::json FallDatasetOptions::definition(const FallDatasetWalker& walker) const {
    const model::FallConfig& fall = walker.getSystem().getConfig().fall;
    // The walker is its files' checksums, not where they are: a clone elsewhere resumes the file.
    nlohmann::json who = walker.describe();
    who.erase("policy_dir");
    return {{"format_version", kFormatVersion},
            {"seed", seed},
            {"walker", who},
            {"horizon_s", horizon},
            {"observe_window_s", observe_window},
            {"observations_per_rollout", observations_per_rollout},
            {"max_attempts", max_attempts},
            {"pushes", pushes.toJson()},
            {"sensor_delay_s", sensors.delay},
            {"gyro_noise_rad_per_s", sensors.gyro_noise},
            {"encoder_noise_rad", sensors.encoder_noise},
            {"fall", {{"min_pelvis_height_m", fall.min_pelvis_height}, {"non_foot_contact", fall.non_foot_contact}}},
            {"control_interval_s", walker.getSystem().getConfig().integrator.control_interval}};
}

std::vector<std::string> fallDatasetColumns() {
    std::vector<std::string> c = {"sample", "attempt", "phase_s", "push_magnitude_N", "push_direction_deg",
                                  "push_start_s", "push_duration_s", "observe_time_s", "fell", "time_to_fall_s"};
    auto v3 = [&](const std::string& n) {
        for (const char* a : {"x", "y", "z"}) c.push_back(n + "_" + a);
    };
    v3("dev_w_GE"); v3("dev_dw_GE"); v3("dev_v_GCom"); v3("dev_a_GCom");
    for (const char* n : {"flex_l", "flex_r", "add_l", "add_r"}) c.push_back(std::string("dev_hip_q_") + n);
    for (const char* n : {"flex_l", "flex_r", "add_l", "add_r"}) c.push_back(std::string("dev_hip_u_") + n);
    for (int k = 0; k < 23; ++k) c.push_back(fmt::format("q{}", k));
    for (int k = 0; k < 23; ++k) c.push_back(fmt::format("u{}", k));
    v3("p_GP");
    for (const char* a : {"w", "x", "y", "z"}) c.push_back(std::string("quat_GP_") + a);
    v3("v_GP"); v3("w_GP"); v3("p_GCom"); v3("v_GCom");
    return c;
}

FallSample labelPushedState(const FallDatasetWalker& walker, const FallDatasetOptions& options, double phaseU,
                            const model::Push& push, double observeAfter, double refallU) {
    const auto s = labelPushedRollout(walker, options, phaseU, push, {observeAfter}, {refallU});
    if (!s) throw InputError(fmt::format("the walker fell before the push at {} s or the simulation diverged", push.start));
    return s->front();
}

std::vector<FallSample> simulateFallRollout(const FallDatasetWalker& walker, const FallDatasetOptions& opt,
                                            long long rollout) {
    const FallPushDistribution& d = opt.pushes;
    const int K = opt.observations_per_rollout;
    for (int attempt = 0; attempt < opt.max_attempts; ++attempt) {
        std::mt19937_64 rng(sampleSeed(opt.seed, rollout, attempt));
        std::uniform_real_distribution<double> u01(0.0, 1.0);
        const double uPhase = u01(rng);
        model::Push p;
        // (max − min) u + min: with min = 0 the same bits as the datasets drawn before min existed.
        p.magnitude = (d.magnitude_max - d.magnitude_min) * u01(rng) + d.magnitude_min;
        p.direction = (2 * u01(rng) - 1) * d.direction_max_deg * SimTK::Pi / 180.0;
        p.start = d.start_min + (d.start_max - d.start_min) * u01(rng);
        p.duration = d.duration;
        std::vector<double> observeAfter(static_cast<std::size_t>(K)), refallU(static_cast<std::size_t>(K));
        for (int j = 0; j < K; ++j) {
            observeAfter[static_cast<std::size_t>(j)] = opt.observe_window * u01(rng);
            refallU[static_cast<std::size_t>(j)] = u01(rng);
        }
        auto s = labelPushedRollout(walker, opt, uPhase, p, observeAfter, refallU);
        if (s) {
            for (int j = 0; j < K; ++j) {
                (*s)[static_cast<std::size_t>(j)].index = rollout * K + j;
                (*s)[static_cast<std::size_t>(j)].attempt = attempt;
            }
            return *s;
        }
    }
    throw InputError(fmt::format("rollout {}: the walker ({}) fell before the push or diverged in all {} attempts: it "
                                 "cannot walk to the push onsets {}..{} s",
                                 rollout, walker.describe().dump(), opt.max_attempts, d.start_min, d.start_max));
}

FallSample simulateFallSample(const FallDatasetWalker& walker, const FallDatasetOptions& opt, long long index) {
    const long long K = opt.observations_per_rollout;
    return simulateFallRollout(walker, opt, index / K)[static_cast<std::size_t>(index % K)];
}

std::string findDatasetWalker(const FallDataset& data, const std::vector<std::string>& candidates) {
    const nlohmann::json def = data.header.value("definition", nlohmann::json::object());
    const nlohmann::json who = def.value("walker", nlohmann::json::object());
    if (who.value("kind", "") == "standing") return "standing";
    const std::string want = who.value("policy_fnv1a64", "");
    std::vector<std::string> places;
    if (data.header.contains("walker")) places.push_back(data.header["walker"].value("policy_dir", ""));
    if (who.contains("policy_dir")) places.push_back(who.value("policy_dir", ""));  // files of before
    places.insert(places.end(), candidates.begin(), candidates.end());
    std::string looked;
    for (const std::string& dir : places) {
        if (dir.empty()) continue;
        if (!want.empty() && fileChecksum(dir + "/policy.exgp") == want) return dir;
        looked += (looked.empty() ? "" : ", ") + dir;
    }
    throw InputError(fmt::format("the dataset's walking policy (policy.exgp with FNV-1a {}) is in none of: {}; give "
                                 "it with --policy DIR",
                                 want.empty() ? "unrecorded" : want, looked.empty() ? "(no candidates)" : looked));
}

std::vector<long long> fallRolloutGroups(const FallDataset& data) {
    const nlohmann::json def = data.header.value("definition", nlohmann::json::object());
    const long long K = def.value("observations_per_rollout", 1LL);
    std::vector<long long> g;
    g.reserve(data.samples.size());
    for (const FallSample& x : data.samples) g.push_back(x.index / std::max(1LL, K));
    return g;
}

FallDatasetSummary generateFallDataset(const FallDatasetWalker& walker, const FallDatasetOptions& opt,
                                       const std::string& path) {
    if (opt.samples < 0) throw InputError(fmt::format("--samples = {}: expected >= 0", opt.samples));
    if (!(opt.horizon > 0 && opt.horizon <= 60))
        throw InputError(fmt::format("--horizon = {} s: expected (0, 60]", opt.horizon));
    if (!(opt.observe_window >= 0 && opt.observe_window <= 10))
        throw InputError(fmt::format("--observe-window = {} s: expected [0, 10] s", opt.observe_window));
    if (opt.chunk < 1) throw InputError(fmt::format("chunk = {}: expected >= 1", opt.chunk));
    const int K = opt.observations_per_rollout;
    if (K < 1 || K > 100)
        throw InputError(fmt::format("--observations-per-push = {}: expected 1..100", K));
    if (opt.samples % K != 0)
        throw InputError(fmt::format("--samples = {}: expected a multiple of --observations-per-push = {} (whole "
                                     "rollouts)", opt.samples, K));
    const auto wall0 = std::chrono::steady_clock::now();
    const MpiContext& mpi = MpiContext::get();
    const nlohmann::json definition = opt.definition(walker);
    nlohmann::json header;
    header["format"] = "exoguard fall dataset";
    header["command"] = opt.command;
    header["commit"] = opt.commit;
    header["definition"] = definition;
    header["walker"] = walker.describe();  // with the policy's directory as given
    header["label"] = "fell = 1 if the person falls (fall criterion) within horizon_s after observe_time_s; "
                      "time_to_fall_s = fall time - observe_time_s, -1 if no fall within the horizon";
    header["features"] = "dev_* = the device's sensors at observe_time_s, delayed by sensor_delay_s; the rest is "
                         "the full human state at observe_time_s (q, u of the 23 actuated joints, pelvis, COM), in G";
    // Rank 0 opens the file; every rank learns where to start or the error.
    std::string message;
    std::vector<double> start{0.0};
    if (mpi.isRoot()) {
        try {
            start[0] = static_cast<double>(prepareFile(path, header, definition, K));
        } catch (const InputError& e) {
            message = e.what();
        }
    }
    mpi.broadcastFromRoot(message);
    if (!message.empty()) throw InputError(message);
    mpi.broadcastFromRoot(start);
    FallDatasetSummary sum;
    sum.skipped = static_cast<long long>(start[0]);
    long long done = sum.skipped;
    // stop_after is rounded up to whole rollouts.
    const long long target =
        opt.stop_after >= 0 ? std::min(opt.samples, done + (opt.stop_after + K - 1) / K * K) : opt.samples;
    std::ofstream out;
    if (mpi.isRoot()) out.open(path, std::ios::binary | std::ios::app);
    const int ranks = mpi.getSize(), rank = mpi.getRank();
    while (done < target) {
        // A batch is whole rollouts: rank r simulates rollouts r, r + ranks, ... of it.
        const long long rollouts = std::min<long long>(static_cast<long long>(ranks) * opt.chunk, (target - done) / K);
        const long long batch = rollouts * K;
        const long long first = done / K;
        std::string local;
        try {
            for (long long r = first + rank; r < first + rollouts; r += ranks)
                for (const FallSample& x : simulateFallRollout(walker, opt, r)) local += formatLine(x);
        } catch (const InputError& e) {
            local = std::string("\x01") + e.what();
        }
        const std::vector<std::string> all = mpi.gatherToRoot(local);
        std::string error;
        if (mpi.isRoot()) {
            for (const auto& a : all)
                if (!a.empty() && a[0] == '\x01' && error.empty()) error = a.substr(1);
            if (error.empty()) {
                // Interleave: rollout first + b is rank (b mod ranks)'s next K lines.
                std::vector<std::istringstream> streams;
                for (const auto& a : all) streams.emplace_back(a);
                std::string line;
                for (long long i = 0; i < batch; ++i) {
                    std::getline(streams[static_cast<std::size_t>((i / K) % ranks)], line);
                    out << line << '\n';
                    const std::vector<std::string> cells = splitCsv(line);
                    sum.fell += cells.size() > 8 && cells[8] == "1";
                }
                out.flush();
                if (!out) error = fmt::format("--out {}: write failed", path);
            }
        }
        mpi.broadcastFromRoot(error);
        if (!error.empty()) throw InputError(error);
        done += batch;
        sum.written += batch;
        if (mpi.isRoot() && opt.progress) {
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
            const double rate = sum.written / std::max(wall, 1e-9);
            std::cerr << progressBar(done, opt.samples, rate, (opt.samples - done) / std::max(rate, 1e-9)) << std::flush;
        }
    }
    if (mpi.isRoot() && opt.progress && sum.written > 0) std::cerr << "\n";
    sum.total = done;
    sum.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return sum;
}

FallDataset readFallDataset(const std::string& path) {
    if (!std::filesystem::exists(path))
        throw InputError(fmt::format("--data {}: no such file{}", path,
                                     std::filesystem::exists(path + ".gz")
                                         ? fmt::format(" ({}.gz is there: gunzip -k it first)", path)
                                         : std::string()));
    const std::string text = readWholeFile(path);
    const ParsedHeader h = parseHeader(text, path);
    FallDataset d;
    d.header = h.json;
    std::size_t pos = h.dataOffset;
    long long lineNo = 4;
    while (pos < text.size()) {
        std::size_t e = text.find('\n', pos);
        if (e == std::string::npos) break;  // an incomplete last line (a run being written or killed)
        d.samples.push_back(parseLine(text.substr(pos, e - pos), path, lineNo));
        pos = e + 1;
        ++lineNo;
    }
    return d;
}

}  // namespace exoguard::learning
