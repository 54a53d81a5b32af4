#include "tasks/walk/walker_scene.h"

#include <algorithm>

#include "model/model_description.h"

namespace exoguard::learning {

model::ModelConfig makeWalkerSceneModelConfig(const WalkTaskConfig& task, const WalkerSceneOptions& options) {
    model::ModelConfig mc = makeWalkerModelConfig(task);
    if (options.exo) mc.exo.variant = *options.exo;
    if (options.exo_torque_limit) mc.exo.torque_limit = std::min(mc.exo.torque_limit, *options.exo_torque_limit);
    return mc;
}

WalkerScene::WalkerScene(const WalkerPolicy& walker, const WalkerSceneOptions& options)
    : WalkerScene(walker, std::make_unique<model::HumanExoSystem>(
                              model::loadHumanDescription(options.human_file.empty() ? model::defaultHumanDescriptionPath()
                                                                                     : options.human_file),
                              makeWalkerSceneModelConfig(walker.task, options))) {}

WalkerScene::WalkerScene(const WalkerPolicy& walker, std::unique_ptr<model::HumanExoSystem> system)
    : m_walker(walker), m_system(std::move(system)) {
    m_reference = std::make_unique<model::ReferenceMotion>(loadWalkReference(*m_system, m_walker.task));
    m_default = m_system->makeDefaultState();
}

SimTK::State WalkerScene::makeStartState(double clipTime) const {
    return model::makeReferenceStartState(*m_system, *m_reference, clipTime, &m_default);
}

std::unique_ptr<WalkPolicyController> WalkerScene::makeWalker(double clipTime, const ExportedPolicy* policy) const {
    return std::make_unique<WalkPolicyController>(*m_system, *m_reference, policy ? *policy : m_walker.policy,
                                                  m_walker.task, clipTime);
}

}  // namespace exoguard::learning
