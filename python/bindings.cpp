// The `exoguard._exoguard` extension: the C++ model, the walking task's environment and trained
// walkers, for Python (python/exoguard/ wraps it in the user-facing API). Every call runs the
// same library code as the command line, so numbers agree bit for bit; bad input raises
// exoguard.InputError (a ValueError) with the command line's message.
#include <pybind11/pybind11.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "model/push.h"

#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "config/input_error.h"
#include "model/human_exo_system.h"
#include "model/human_profile.h"
#include "model/model_config.h"
#include "model/model_description.h"
#include "model/model_summary.h"
#include "tasks/recovery/recovery_device.h"
#include "tasks/recovery/recovery_task.h"
#include "tasks/walk/walk_task.h"
#include "tasks/walk/walking_policy.h"

namespace py = pybind11;
using namespace exoguard;

namespace {

/// An exported policy's deterministic action μ(o), in float as the command line runs it.
Eigen::VectorXd meanAction(const learning::ExportedPolicy& p, const Eigen::VectorXd& observation) {
    if (observation.size() != p.getObservationSize())
        throw InputError(fmt::format("observation has {} entries, expected {}", observation.size(), p.getObservationSize()));
    const Eigen::VectorXf o = observation.cast<float>();
    Eigen::VectorXf a(p.getActionSize());
    p.calcAction(o.data(), a.data());
    return a.cast<double>();
}

/// What both environments' step() asks of the call: an episode under way and a whole, finite action.
void checkStep(bool started, bool ended, const Eigen::VectorXd& action, int actionSize) {
    if (!started) throw InputError("step() before reset(): call reset(seed=...) first");
    if (ended) throw InputError("step() after the episode ended: call reset(seed=...)");
    if (action.size() != actionSize)
        throw InputError(fmt::format("action has {} entries, expected {}", action.size(), actionSize));
    if (!action.allFinite()) throw InputError("action has a value that is not finite");
}

/// The model of `exoguard model --human-profile P --exo E`.
class PyModel {
public:
    PyModel(const std::string& profile, const std::string& exo) {
        model::ModelConfig c;
        c.human.profile = model::parseHumanProfile(profile, "profile");
        c.exo.variant = model::parseExoVariant(exo, "exo");
        m_system = std::make_unique<model::HumanExoSystem>(
            model::loadHumanDescription(model::defaultHumanDescriptionPath()), c);
    }
    /// `exoguard model --json` as text (the Python side parses it).
    std::string describeJson() const { return model::describeModel(*m_system).dump(); }

private:
    std::unique_ptr<model::HumanExoSystem> m_system;
};

/// The walking task of `exoguard train walk`: the trained walker's (policy_dir/train_config.toml,
/// its [schedule] at the policy's iteration) or a training config's [env], at an assistant level.
class PyWalkEnv {
public:
    PyWalkEnv(const std::optional<std::string>& policyDir, const std::optional<std::string>& config,
              const std::optional<std::string>& profile, double assist, double pushScale) {
        if (policyDir && config)
            throw InputError("give policy_dir (a trained walker's task) or config (a training config), not both");
        learning::WalkTaskConfig task;
        std::string curriculumFile;
        if (policyDir) {
            task = learning::loadWalkerPolicy(*policyDir).task;
            curriculumFile = *policyDir + "/train_config.toml";
        } else if (config) {
            task = learning::loadWalkTaskConfig(*config);
            curriculumFile = *config;
        }
        if (profile) task.human_profile = model::parseHumanProfile(*profile, "profile");
        m_env = learning::makeWalkEnvAtLevel(task, curriculumFile, assist, pushScale, "assist", "push_scale");
    }
    Eigen::VectorXd reset(std::uint64_t seed) {
        m_started = true;
        m_ended = false;
        return m_env->reset(seed);
    }
    /// Pushes for this episode, replacing the drawn ones: (magnitude N, direction deg, start s, duration s).
    void setPushes(const std::vector<std::array<double, 4>>& pushes) {
        if (!m_started) throw InputError("set_pushes() before reset(): call reset(seed=...) first");
        std::vector<model::Push> out;
        for (const auto& [magnitude, direction, start, duration] : pushes) {
            if (!(magnitude >= 0 && magnitude <= 1e5))
                throw InputError(fmt::format("push magnitude = {} N: expected a value in [0, 100000] N", magnitude));
            if (!(direction >= -360 && direction <= 360))
                throw InputError(fmt::format("push direction = {} deg: expected a value in [-360, 360] deg", direction));
            if (!(start >= 0 && start < m_env->getConfig().episode_seconds))
                throw InputError(fmt::format("push start = {} s: expected a time in [0, {}) s, the episode", start,
                                             m_env->getConfig().episode_seconds));
            if (!(duration > 0 && duration <= 10))
                throw InputError(fmt::format("push duration = {} s: expected a value in (0, 10] s", duration));
            out.push_back({magnitude, direction * M_PI / 180.0, start, duration});
        }
        m_env->setPushes(std::move(out));
    }
    py::tuple step(const Eigen::VectorXd& action) {
        checkStep(m_started, m_ended, action, m_env->getActionSize());
        const learning::StepResult r = m_env->step(action);
        m_ended = r.end != learning::StepEnd::kContinue;
        const learning::WalkRewardTerms& t = m_env->getLastRewardTerms();
        py::dict terms;
        terms["pose"] = t.pose;
        terms["com"] = t.com;
        terms["end_effector"] = t.end_effector;
        terms["torque_sq"] = t.torque_sq;
        terms["grf_excess"] = t.grf_excess;
        terms["phase_rate_offset"] = t.phase_rate_offset;
        terms["com_deviation_m"] = t.com_deviation;
        return py::make_tuple(r.observation, r.reward, r.end == learning::StepEnd::kTerminated,
                              r.end == learning::StepEnd::kTruncated, terms);
    }
    int observationSize() const { return m_env->getObservationSize(); }
    int actionSize() const { return m_env->getActionSize(); }
    double stepSeconds() const {
        return m_env->getConfig().policy_interval_steps * m_env->getSystem().getConfig().integrator.control_interval;
    }
    double episodeSeconds() const { return m_env->getConfig().episode_seconds; }
    std::string humanProfile() const { return model::toString(m_env->getConfig().human_profile); }

private:
    std::unique_ptr<learning::WalkEnv> m_env;
    bool m_started = false, m_ended = false;
};

/// A trained walker's deterministic policy a = μ(o) (DIR/policy.exgp), as the command line runs it.
class PyWalker {
public:
    explicit PyWalker(const std::string& dir) : m_walker(learning::loadWalkerPolicy(dir)) {}
    Eigen::VectorXd act(const Eigen::VectorXd& observation) const { return meanAction(m_walker.policy, observation); }
    int observationSize() const { return m_walker.policy.getObservationSize(); }
    int actionSize() const { return m_walker.policy.getActionSize(); }
    long long trainingIteration() const { return m_walker.policy.getTrainingIteration(); }
    std::string humanProfile() const { return model::toString(m_walker.task.human_profile); }
    std::string dir() const { return m_walker.dir; }

private:
    learning::WalkerPolicy m_walker;
};

/// The recovery task of `exoguard train recovery`: a trained walker wearing the device, pushed, with
/// the device's sensors, gate and reward. From a trained device (its device.toml and predictor) or
/// from a training config with the sensors, actuation and predictor the command line takes.
class PyRecoveryEnv {
public:
    PyRecoveryEnv(const std::string& walk, const std::optional<std::string>& device,
                  const std::optional<std::string>& config, const std::string& sensors, const std::string& actuation,
                  const std::optional<std::string>& predictor) {
        if (device && (config || predictor))
            throw InputError("give device (a trained device's task and predictor) or config and predictor, not both");
        const learning::WalkerPolicy walker = learning::loadWalkerPolicy(walk);
        learning::RecoveryTaskConfig task;
        learning::FallProbabilityFunction p;
        if (device) {
            const learning::RecoveryDevice d = learning::loadRecoveryDevice(*device);
            task = d.config;
            p = d.predictor;
        } else {
            if (config) task = learning::loadRecoveryTaskConfig(*config);
            // As `train recovery --sensors --actuation [--predictor]`: no predictor is the gate-less device.
            task.sensors = sensors;
            task.actuation = actuation;
            task.gate = predictor ? learning::GateMode::kPredictor : learning::GateMode::kAlways;
            task.getSensorSet();  // checks the names
            task.getExoVariant();
            if (predictor) p = learning::loadFallProbabilityFunction(*predictor, task.getSensorSet());
        }
        m_env = std::make_unique<learning::RecoveryEnv>(task, walker.policy, walker.task, p);
    }
    Eigen::VectorXd reset(std::uint64_t seed) {
        m_started = true;
        m_ended = false;
        return m_env->reset(seed);
    }
    py::tuple step(const Eigen::VectorXd& action) {
        checkStep(m_started, m_ended, action, m_env->getActionSize());
        const learning::StepResult r = m_env->step(action);
        m_ended = r.end != learning::StepEnd::kContinue;
        py::dict info;
        info["device_on"] = m_env->getGate().isOn();
        info["switch_ons"] = m_env->getGate().getSwitchOnCount();
        info["applied_torques_Nm"] = m_env->getAppliedTorques();
        info["push_magnitude_N"] = m_env->getPush().magnitude;
        info["push_start_s"] = m_env->getPush().start;
        info["time_s"] = m_env->getSimulation().getTime();
        return py::make_tuple(r.observation, r.reward, r.end == learning::StepEnd::kTerminated,
                              r.end == learning::StepEnd::kTruncated, info);
    }
    int observationSize() const { return m_env->getObservationSize(); }
    int actionSize() const { return m_env->getActionSize(); }

private:
    std::unique_ptr<learning::RecoveryEnv> m_env;
    bool m_started = false, m_ended = false;
};

/// A trained device's deterministic recovery policy a = μ(o) (DIR/policy.exgp), as the device runs it.
class PyDevice {
public:
    explicit PyDevice(const std::string& dir) : m_device(learning::loadRecoveryDevice(dir)) {}
    Eigen::VectorXd act(const Eigen::VectorXd& observation) const { return meanAction(m_device.policy, observation); }
    std::string sensors() const { return m_device.config.sensors; }
    std::string actuation() const { return m_device.config.actuation; }
    double torqueLimit() const { return m_device.config.torque_limit; }

private:
    learning::RecoveryDevice m_device;
};

}  // namespace

PYBIND11_MODULE(_exoguard, m) {
    m.doc() = "ExoGuard's C++ core (use the exoguard package, not this module)";
    // Bad input: a ValueError whose message is the command line's.
    py::register_exception<InputError>(m, "InputError", PyExc_ValueError);

    py::class_<PyModel>(m, "Model")
        .def(py::init<const std::string&, const std::string&>(), py::arg("profile") = "young", py::arg("exo") = "none")
        .def("describe_json", &PyModel::describeJson);

    py::class_<PyWalkEnv>(m, "WalkEnv")
        .def(py::init<const std::optional<std::string>&, const std::optional<std::string>&,
                      const std::optional<std::string>&, double, double>(),
             py::arg("policy_dir") = std::nullopt, py::arg("config") = std::nullopt, py::arg("profile") = std::nullopt,
             py::arg("assist") = 0.0, py::arg("push_scale") = 1.0)
        .def("reset", &PyWalkEnv::reset, py::arg("seed"))
        .def("step", &PyWalkEnv::step, py::arg("action"))
        .def("set_pushes", &PyWalkEnv::setPushes, py::arg("pushes"))
        .def_property_readonly("observation_size", &PyWalkEnv::observationSize)
        .def_property_readonly("action_size", &PyWalkEnv::actionSize)
        .def_property_readonly("step_seconds", &PyWalkEnv::stepSeconds)
        .def_property_readonly("episode_seconds", &PyWalkEnv::episodeSeconds)
        .def_property_readonly("human_profile", &PyWalkEnv::humanProfile);

    py::class_<PyRecoveryEnv>(m, "RecoveryEnv")
        .def(py::init<const std::string&, const std::optional<std::string>&, const std::optional<std::string>&,
                      const std::string&, const std::string&, const std::optional<std::string>&>(),
             py::arg("walk"), py::arg("device") = std::nullopt, py::arg("config") = std::nullopt,
             py::arg("sensors") = "imu+encoder", py::arg("actuation") = "sagittal", py::arg("predictor") = std::nullopt)
        .def("reset", &PyRecoveryEnv::reset, py::arg("seed"))
        .def("step", &PyRecoveryEnv::step, py::arg("action"))
        .def_property_readonly("observation_size", &PyRecoveryEnv::observationSize)
        .def_property_readonly("action_size", &PyRecoveryEnv::actionSize);

    py::class_<PyDevice>(m, "Device")
        .def(py::init<const std::string&>(), py::arg("device_dir"))
        .def("act", &PyDevice::act, py::arg("observation"))
        .def_property_readonly("sensors", &PyDevice::sensors)
        .def_property_readonly("actuation", &PyDevice::actuation)
        .def_property_readonly("torque_limit_Nm", &PyDevice::torqueLimit);

    py::class_<PyWalker>(m, "Walker")
        .def(py::init<const std::string&>(), py::arg("policy_dir"))
        .def("act", &PyWalker::act, py::arg("observation"))
        .def_property_readonly("observation_size", &PyWalker::observationSize)
        .def_property_readonly("action_size", &PyWalker::actionSize)
        .def_property_readonly("training_iteration", &PyWalker::trainingIteration)
        .def_property_readonly("human_profile", &PyWalker::humanProfile)
        .def_property_readonly("dir", &PyWalker::dir);
}
