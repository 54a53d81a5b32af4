// Running this program's own subcommands as child processes, for the pipeline subcommands
// (policy score/ship, predictor ship, device ship).
//
// Why a child process and not a call: simulate, evaluate, validate, train predictor and evaluate
// predictor write their results to stdout from inside their CLI runners (cmd_simulate.cpp,
// cmd_evaluate.cpp, cmd_validate.cpp, cmd_predictor.cpp), so an in-process call would have to
// redirect the whole process's stdout, which cannot be done for two at once; and libsvm seeds the
// process-wide rand(), so two predictors fitted in one process at a time would not be the ones
// fitted alone. A child process gives each step its own stdout and its own rand(), as when a user
// runs them one by one.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace exoguard::cli {

/// Runs this very binary (/proc/self/exe, so a rebuild during a long run changes nothing) with
/// `args`, its stdout written to `stdoutFile` (created or truncated), its stderr to `stdoutFile`
/// too when `mergeStderr`, else to ours. Its argv[0] is ours, so the commands it records in
/// metadata name the program as the user called it. @return its exit code (128 + N if killed by
/// signal N). @throws std::runtime_error if it cannot be started.
int runSelf(const std::vector<std::string>& args, const std::filesystem::path& stdoutFile, bool mergeStderr = false);

/// A step of a pipeline that exited with a code above what it may: the pipeline stops and the
/// subcommand exits with that code, as a shell pipeline under `set -e` would.
class StepFailed : public std::runtime_error {
public:
    StepFailed(const std::string& what, int code) : std::runtime_error(what), m_code(code) {}
    int code() const { return m_code; }

private:
    int m_code;
};

/// runSelf, throwing StepFailed (naming the command) when its exit code exceeds `maxOk`.
/// @return the exit code.
int runSelfStep(const std::vector<std::string>& args, const std::filesystem::path& stdoutFile, bool mergeStderr = false,
                int maxOk = 0);

/// Prints a StepFailed on stderr as "exoguard WHO: error: ...".
void reportStepFailed(const std::string& who, const StepFailed& e);

/// Runs `body` (returning an exit code); a StepFailed is reported and its code returned.
template <class Body>
int exitCodeOfSteps(const std::string& who, Body&& body) {
    try {
        return body();
    } catch (const StepFailed& e) {
        reportStepFailed(who, e);
        return e.code();
    }
}

}  // namespace exoguard::cli
