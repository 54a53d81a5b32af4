// exoguard train predictor / evaluate predictor: the fall predictor of one sensor set (issue 7).
// Hooked into cmd_train.cpp and cmd_evaluate.cpp by one call each.
#include <filesystem>
#include <fstream>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/human_profile_flag.h"
#include "cli/flag_checks.h"
#include "cli/policy_setup.h"
#include "cli/source_commit.h"
#include "tasks/falls/fall_dataset.h"
#include "tasks/falls/fall_predictor_training.h"
#include "config/input_error.h"
#include "model/sensors.h"

namespace exoguard::cli {

// Defined in cmd_dataset.cpp.
std::unique_ptr<learning::FallDatasetWalker> makeFallWalker(const std::string& policy,
                                                            learning::FallPushDistribution* pushes,
                                                            std::optional<model::HumanProfile> profile,
                                                            const std::string& exo);

namespace {

struct TrainPredictorFlags {
    std::string sensors = "imu+encoder";
    std::string data, out;
    int folds = 6, grid_samples = 4000, max_train = 0;
    unsigned seed = 1;
    std::vector<double> Cs = {0.1, 1, 10, 100, 1000}, gammas = {0.01, 0.03, 0.1, 0.3, 1, 3};
};

struct EvaluatePredictorFlags {
    std::string dir, data, policy;
    int folds = 6, max_samples = 10000, trials = 100;
    double walk_seconds = 60, heldout_min_deg = 45;
    unsigned seed = 1;
    bool json = false;
    HumanProfileFlag profile;
};

}  // namespace

Runner withTrainPredictorCommand(CLI::App& train, const std::string& commandLine, Runner other) {
    auto* sub = train.add_subcommand("predictor", "The fall predictor of one sensor set: RBF SVM, grid search on k-fold CV");
    auto f = std::make_shared<TrainPredictorFlags>();
    sub->add_option("--sensors", f->sensors, "imu, encoder or imu+encoder")->capture_default_str();
    sub->add_option("--data", f->data, "Fall dataset (exoguard dataset falls)")->required();
    sub->add_option("--out", f->out, "Output directory: model.svm, scaling.txt, metadata.json")->required();
    sub->add_option("--folds", f->folds, "Cross-validation folds of the grid search")->capture_default_str();
    sub->add_option("--grid-samples", f->grid_samples, "Grid search on a random subset of this many (0: all)")
        ->capture_default_str();
    sub->add_option("--max-train", f->max_train, "Final fit on a random subset of this many (0: all)")->capture_default_str();
    sub->add_option("--C", f->Cs, "C values of the grid")->capture_default_str();
    sub->add_option("--gamma", f->gammas, "gamma values of the grid (scaled features)")->capture_default_str();
    sub->add_option("--seed", f->seed, "Seed of libsvm's rand() and of the subsets")
        ->check(nonNegativeInteger())
        ->capture_default_str();
    Runner mine = [f, commandLine]() {
        learning::PredictorTrainOptions opt;
        opt.sensors = model::parseSensorSet(f->sensors, "--sensors");
        if (f->folds < 2 || f->folds > 20) throw InputError(fmt::format("--folds = {}: expected 2..20", f->folds));
        for (double c : f->Cs)
            if (!(c > 0)) throw InputError(fmt::format("--C {}: expected > 0", c));
        for (double g : f->gammas)
            if (!(g > 0)) throw InputError(fmt::format("--gamma {}: expected > 0", g));
        opt.C_grid = f->Cs;
        opt.gamma_grid = f->gammas;
        opt.folds = f->folds;
        opt.grid_samples = f->grid_samples;
        opt.max_train_samples = f->max_train;
        opt.seed = f->seed;
        opt.command = commandLine;
        opt.commit = sourceCommit();
        opt.data_path = f->data;
        const learning::FallDataset data = learning::readFallDataset(f->data);
        const learning::PredictorTrainResult r = learning::trainFallPredictor(data, opt, f->out);
        fmt::print("{}: {} predictor, C {}, gamma {}, {}-fold CV accuracy {:.4f}, {} support vectors of {} samples, "
                   "{:.1f} s\n",
                   f->out, f->sensors, r.C, r.gamma, f->folds, r.cv_accuracy, r.support_vectors, r.train_samples,
                   r.wall_seconds);
        return 0;
    };
    return [sub, mine, other]() { return sub->parsed() ? mine() : other(); };
}

Runner withEvaluatePredictorCommand(CLI::App& evaluate, Runner other) {
    auto* sub = evaluate.add_subcommand("predictor", "A fall predictor: CV metrics, held-out pushes, false alarms, lead time");
    auto f = std::make_shared<EvaluatePredictorFlags>();
    f->profile.add(*sub);
    sub->add_option("dir", f->dir, "Predictor directory (exoguard train predictor --out)")->required();
    sub->add_option("--data", f->data, "Fall dataset; default: the one it was trained on");
    sub->add_option("--policy", f->policy,
                    "Walker for the online checks (policy directory or 'standing'); default: the dataset's; 'none' "
                    "skips them");
    sub->add_option("--folds", f->folds, "Cross-validation folds")->capture_default_str();
    sub->add_option("--max-samples", f->max_samples, "Cross-validate on a random subset of this many (0: all)")
        ->capture_default_str();
    sub->add_option("--trials", f->trials, "Pushed trials for the lead time")->capture_default_str();
    sub->add_option("--walk-seconds", f->walk_seconds, "Unperturbed walking for the false-alarm rate [s]")
        ->capture_default_str();
    sub->add_option("--heldout-min-deg", f->heldout_min_deg, "Held out of training: push directions >= this [deg]")
        ->capture_default_str();
    sub->add_option("--seed", f->seed, "Seed of the folds and of libsvm")
        ->check(nonNegativeInteger())
        ->capture_default_str();
    sub->add_flag("--json", f->json, "Machine-readable output on stdout");
    Runner mine = [f]() {
        const std::string metaPath = f->dir + "/metadata.json";
        if (!std::filesystem::exists(metaPath)) throw InputError(fmt::format("predictor {}: {} is missing", f->dir, metaPath));
        nlohmann::json meta;
        try {
            meta = nlohmann::json::parse(std::ifstream(metaPath));
        } catch (const nlohmann::json::exception& e) {
            throw InputError(fmt::format("{}: {}", metaPath, e.what()));
        }
        const std::string dataPath = f->data.empty() ? meta.at("data").at("path").get<std::string>() : f->data;
        learning::FallDataset data = learning::readFallDataset(dataPath);
        // A dataset resumed after training has grown at its end (samples are written in index
        // order): by default evaluate on the samples the predictor was trained on, its prefix.
        const std::size_t trainedOn = meta.at("data").value("samples", std::size_t{0});
        if (f->data.empty() && trainedOn > 0 && data.samples.size() > trainedOn) data.samples.resize(trainedOn);
        std::string policy = f->policy;
        if (policy.empty()) policy = learning::findDatasetWalker(data, {shippedWalkingPolicy()});
        if (f->folds < 2 || f->folds > 20) throw InputError(fmt::format("--folds = {}: expected 2..20", f->folds));
        if (f->trials < 0 || !(f->walk_seconds > 0))
            throw InputError(fmt::format("--trials = {}, --walk-seconds = {}: expected >= 0 and > 0", f->trials,
                                         f->walk_seconds));
        std::unique_ptr<learning::FallDatasetWalker> walker;
        // The online trials dress the person as the data did (the header's "walker": "exo").
        const std::string exo = data.header.contains("walker") ? data.header["walker"].value("exo", std::string()) : std::string();
        if (policy != "none") walker = makeFallWalker(policy, nullptr, f->profile.get(), exo);
        learning::PredictorEvaluationOptions opt;
        opt.folds = f->folds;
        opt.seed = f->seed;
        opt.max_samples = f->max_samples;
        opt.trials = f->trials;
        opt.walk_seconds = f->walk_seconds;
        opt.heldout_direction_min_deg = f->heldout_min_deg;
        nlohmann::ordered_json j = learning::evaluateFallPredictor(f->dir, data, walker.get(), opt);
        j["data"] = dataPath;
        j["data_samples"] = data.samples.size();
        j["walker"] = policy;
        if (f->json) std::cout << j.dump(2) << "\n";
        else fmt::print("{}\n", j.dump(2));
        return 0;
    };
    return [sub, mine, other]() { return sub->parsed() ? mine() : other(); };
}

}  // namespace exoguard::cli
