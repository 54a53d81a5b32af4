// exoguard stability: the stability region of the walker (largest push survived per direction).
#include <filesystem>
#include <iostream>
#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/policy_setup.h"
#include "controllers/rollout.h"
#include "learning/exported_policy.h"
#include "learning/walk_task.h"
#include "model/data_paths.h"
#include "model/input_error.h"
#include "model/reference_motion.h"
#include "validation/stability_region.h"

namespace exoguard::cli {

namespace {
struct StabilityFlags {
    std::string policy = dataPath("trained/walk");
    std::string device = "none";
    double phase_pct = 30.0;
    int directions = 72;
    double resolution = 10.0;
    double max_magnitude = 1000.0;
    double push_duration = 0.040;
    double warmup = 2.0;
    double settle = 4.0;
    int threads = 2;
    std::string out;
    bool json = false;
};
}  // namespace

Runner addStabilityCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand("stability", "Stability region: the largest push survived in each direction");
    auto f = std::make_shared<StabilityFlags>();
    cmd->add_option("--policy", f->policy, "Walking policy directory")->capture_default_str();
    cmd->add_option("--device", f->device, "Recovery policy directory, or none")->capture_default_str();
    cmd->add_option("--phase", f->phase_pct, "Push onset, % of the gait cycle of the reference clip")->capture_default_str();
    cmd->add_option("--directions", f->directions, "Number of directions over 360 deg")->capture_default_str();
    cmd->add_option("--resolution", f->resolution, "Magnitude resolution [N]")->capture_default_str();
    cmd->add_option("--max", f->max_magnitude, "Largest magnitude tried [N]")->capture_default_str();
    cmd->add_option("--threads", f->threads, "Simulations in parallel")->capture_default_str();
    cmd->add_option("--warmup", f->warmup, "Walking before the push, rounded up to whole gait cycles [s]")->capture_default_str();
    cmd->add_option("--settle", f->settle, "Walking after the push that counts as survived [s]")->capture_default_str();
    cmd->add_option("--out", f->out, "Write region.csv, region.json and the polar figure here");
    cmd->add_flag("--json", f->json, "area_N2 and max_survived_N_by_direction on stdout");
    return [f]() {
        if (f->device != "none")
            throw InputError(fmt::format("--device {}: recovery policies are not available yet (issue 8); use --device none",
                                         f->device));
        if (!(f->phase_pct >= 0 && f->phase_pct < 100))
            throw InputError(fmt::format("--phase = {}: expected a percentage in [0, 100)", f->phase_pct));
        if (f->directions < 3 || f->directions > 3600)
            throw InputError(fmt::format("--directions = {}: expected 3..3600", f->directions));
        if (f->threads < 1 || f->threads > 64) throw InputError(fmt::format("--threads = {}: expected 1..64", f->threads));
        const WalkingPolicy loaded = loadWalkingPolicy(f->policy);
        const learning::ExportedPolicy& policy = loaded.policy;
        const learning::WalkTaskConfig& task = loaded.task;
        model::ModelConfig mc;
        model::HumanExoSystem sys(model::loadHumanDescription(model::defaultHumanDescriptionPath()), mc);
        const auto ref = model::ReferenceMotion::loadTable(model::ReferenceMotion::defaultTablePath(), sys);
        // Walk from the clip's first frame to the push onset: the first time after the warm-up
        // at the requested phase. Every push branches from this one saved state.
        const double T = ref.getPeriod();
        double tPush = std::ceil(f->warmup / T) * T + f->phase_pct / 100.0 * T;
        tPush = std::round(tPush / 0.002) * 0.002;
        SimTK::State s = sys.makeDefaultState();
        model::applyReferencePose(sys, ref.sample(0.0), s);
        learning::WalkPolicyController walker(sys, ref, policy, task);
        model::Simulation sim(sys);
        sim.initialize(s);
        controllers::RolloutOptions approach;
        approach.duration = tPush;
        approach.record = false;
        const auto a = controllers::runRollout(sim, walker, nullptr, approach);
        if (a.fell || a.diverged)
            throw InputError(fmt::format("--policy {}: the walker fell at {:.2f} s, before the push at {:.2f} s: no "
                                         "stability region without steady walking", f->policy, a.fall_time, tPush));
        const model::Snapshot snapshot = sim.saveSnapshot();
        // Survival of one push: branch the simulation and a copy of the controller.
        auto survives = [&](double direction, double magnitude) {
            const learning::ExportedPolicy ownPolicy = policy;  // not shared between threads
            learning::WalkPolicyController branch(walker, ownPolicy);
            model::Simulation b(sys);
            b.restoreSnapshot(snapshot);
            controllers::RolloutOptions o;
            o.duration = f->push_duration + f->settle;
            o.pushes = {model::Push{magnitude, direction, tPush, f->push_duration}};
            o.record = false;
            o.reset_controllers = false;
            const auto r = controllers::runRollout(b, branch, nullptr, o);
            return !r.fell && !r.diverged;
        };
        validation::RegionSearchOptions opt;
        opt.run_tasks = [&](std::vector<std::function<void()>>& tasks) {
            std::atomic<std::size_t> next{0};
            std::vector<std::thread> pool;
            for (int k = 0; k < f->threads; ++k)
                pool.emplace_back([&] {
                    for (std::size_t i = next++; i < tasks.size(); i = next++) tasks[i]();
                });
            for (auto& t : pool) t.join();
        };
        const auto t0 = std::chrono::steady_clock::now();
        const validation::StabilityRegion region =
            validation::computeStabilityRegion(survives, f->directions, f->max_magnitude, f->resolution, opt);
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        nlohmann::ordered_json j = validation::regionToJson(region);
        j["push_time_s"] = tPush;
        j["phase_pct"] = f->phase_pct;
        j["push_duration_s"] = f->push_duration;
        j["exhaustive_grid_evaluations"] = validation::exhaustiveGridEvaluations(f->directions, f->max_magnitude, f->resolution);
        j["wall_seconds"] = wall;
        if (!f->out.empty()) {
            std::filesystem::create_directories(f->out);
            validation::writeRegionCsv(std::filesystem::path(f->out) / "region.csv", region);
            validation::writeRegionJson(std::filesystem::path(f->out) / "region.json", region);
            const std::string err = validation::writeStabilityRegionFigure({{"walking policy, no device", region}}, f->out,
                                                                           "stability_region", "Stability region");
            if (!err.empty()) std::cerr << "figure: " << err << "\n";
        }
        if (f->json) std::cout << j.dump(2) << "\n";
        else fmt::print("area {:.0f} N^2 from {} simulations ({} on an exhaustive grid) in {:.1f} s\n", region.area_N2,
                        region.evaluations, j["exhaustive_grid_evaluations"].get<long long>(), wall);
        return 0;
    };
}

}  // namespace exoguard::cli
