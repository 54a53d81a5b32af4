// The walking scene every command, data set and experiment starts from: the person as the walking
// policy was trained (its model configuration, optionally another exo and human file), the
// reference clip posed on that model, and the walker at a clip phase in the reference's pose and
// velocity. It replaces the copies of that setup in the commands, the fall data, the stability
// experiment and the stride map.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include <Simbody.h>

#include "model/human_exo_system.h"
#include "model/model_config.h"
#include "model/reference_motion.h"
#include "tasks/walk/walk_task.h"
#include "tasks/walk/walking_policy.h"

namespace exoguard::learning {

/// How the scene dresses the person, beyond the walker's own training configuration.
struct WalkerSceneOptions {
    /// The human model file (default: the shipped kima model).
    std::string human_file;
    /// The exo the person wears (default: the walker's [env] exo).
    std::optional<model::ExoVariant> exo;
    /// At most this exo torque [N m] (a device's own limit); default: the model's.
    std::optional<double> exo_torque_limit;
};

/// The model configuration of a walker's scene: makeWalkerModelConfig(task) with the options'
/// exo and torque limit.
model::ModelConfig makeWalkerSceneModelConfig(const WalkTaskConfig& task, const WalkerSceneOptions& options);

class WalkerScene {
public:
    /// @param walker the walking policy (not copied: it must outlive the scene).
    explicit WalkerScene(const WalkerPolicy& walker, const WalkerSceneOptions& options = {});
    /// A scene on a model configuration given outright (`exoguard simulate --model-config`).
    WalkerScene(const WalkerPolicy& walker, std::unique_ptr<model::HumanExoSystem> system);

    const model::HumanExoSystem& getSystem() const { return *m_system; }
    const model::ReferenceMotion& getReference() const { return *m_reference; }
    const WalkerPolicy& getWalker() const { return m_walker; }
    double getPeriod() const { return m_reference->getPeriod(); }

    /// The state at time 0 in the reference's pose and velocity at clip time `clipTime` [s].
    SimTK::State makeStartState(double clipTime) const;
    /// The walker's controller for a start at `clipTime`, running `policy` (default: the scene's
    /// own; branches running in parallel need their own copy, inference uses work buffers).
    std::unique_ptr<WalkPolicyController> makeWalker(double clipTime, const ExportedPolicy* policy = nullptr) const;

private:
    const WalkerPolicy& m_walker;
    std::unique_ptr<model::HumanExoSystem> m_system;
    std::unique_ptr<model::ReferenceMotion> m_reference;
    SimTK::State m_default;
};

}  // namespace exoguard::learning
