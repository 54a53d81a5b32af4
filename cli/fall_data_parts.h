// A fall dataset (exoguard dataset falls) committed as gzip parts DIR/part000.csv.gz, part001, ...:
// `zcat DIR/part*.csv.gz` gives back a prefix of the dataset, complete rollouts only, which
// `dataset falls --out` resumes from. Each part is the lines the dataset gained since the part
// before, so a long run is committed as it lands without storing a line twice.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace exoguard::cli {

/// The dataset file's header: "# exoguard fall dataset", its JSON line and the column names.
inline constexpr long long kFallDatasetHeaderLines = 3;

/// DIR's part*.csv.gz in name order (the shell's glob order for part000...).
std::vector<std::filesystem::path> listFallDataParts(const std::filesystem::path& dir);

/// The parts of `dir` are not a prefix of the dataset: they belong to another run.
class NotAPrefix : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct PackResult {
    std::filesystem::path part;        ///< the part written; empty when there was nothing new
    long long samples_before = 0;      ///< samples already in the parts
    long long first_sample = 0;        ///< the new part's samples, first..last (0-based)
    long long last_sample = -1;
};

/// Appends to `dir` (created if missing) a new part holding the dataset's lines after the parts'
/// prefix up to its last complete rollout of `observations_per_push` samples; a line still being
/// written (no newline yet) is not counted. The part is compressed like `gzip -9n` (no file name,
/// mtime 0) and written atomically. @throws InputError naming the file if `csv` cannot be read,
/// NotAPrefix if the parts are not a prefix of it.
PackResult packFallData(const std::filesystem::path& csv, const std::filesystem::path& dir, int observations_per_push);

/// `zcat DIR/part*.csv.gz > out`, written to OUT.tmp and renamed. @throws InputError naming DIR if
/// it has no part, or a part that is not gzip.
void joinFallDataParts(const std::filesystem::path& dir, const std::filesystem::path& out);

}  // namespace exoguard::cli
