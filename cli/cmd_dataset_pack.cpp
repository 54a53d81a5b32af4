// exoguard dataset pack: a growing fall dataset's new complete rollouts as one more gzip part
// (cli/fall_data_parts.h). Hooked into cmd_dataset.cpp.
#include <iostream>

#include <fmt/format.h>

#include "cli/commands.h"
#include "cli/fall_data_parts.h"
#include "config/input_error.h"

namespace exoguard::cli {

namespace {
struct PackFlags {
    std::string csv, dir;
    int per_push = 4;
};
}  // namespace

Runner withDatasetPackCommand(CLI::App& dataset, Runner other) {
    auto* sub = dataset.add_subcommand(
        "pack", "Append the complete rollouts a fall dataset gained since the last pack to DIR as a new gzip part "
                "(zcat DIR/part*.csv.gz gives back a prefix of the dataset, which dataset falls --out resumes)");
    auto f = std::make_shared<PackFlags>();
    sub->add_option("DATASET", f->csv, "The fall dataset (exoguard dataset falls --out), possibly still growing")
        ->required();
    sub->add_option("DIR", f->dir, "Folder of its parts part000.csv.gz, part001.csv.gz, ... (created if missing)")
        ->required();
    sub->add_option("--observations-per-push", f->per_push,
                    "Samples per pushed rollout (the dataset's --observations-per-push): only whole rollouts are packed")
        ->capture_default_str();
    Runner mine = [f]() {
        if (f->per_push < 1 || f->per_push > 1000)
            throw InputError(fmt::format("--observations-per-push = {}: expected 1..1000", f->per_push));
        PackResult r;
        try {
            r = packFallData(f->csv, f->dir, f->per_push);
        } catch (const NotAPrefix& e) {
            // Exit 1, not 2: the parts and the dataset disagree (another run's parts), neither is malformed.
            std::cerr << "exoguard dataset pack: error: " << e.what() << "\n";
            return 1;
        }
        if (r.part.empty())
            fmt::print("dataset pack: nothing new ({} samples packed)\n", r.samples_before);
        else
            fmt::print("dataset pack: {}: samples {}..{}\n", r.part.string(), r.first_sample, r.last_sample);
        return 0;
    };
    return [sub, mine, other]() { return sub->parsed() ? mine() : other(); };
}

}  // namespace exoguard::cli
