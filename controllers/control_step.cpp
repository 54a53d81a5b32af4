#include "controllers/control_step.h"

#include <stdexcept>

#include <fmt/format.h>

namespace exoguard::controllers {

ControlStep::ControlStep(model::Simulation& sim, HumanController& human) : m_sim(sim), m_human(human) {}

void ControlStep::setDevice(ExoController* device) {
    m_device = device;
    m_exoMode = device ? ExoMode::kDevice : ExoMode::kNone;
    if (device) m_exoTorques.assign(m_sim.getModel().numExoActuators(), 0.0);
}

void ControlStep::holdExoTorques(const std::vector<double>& torques) {
    if (static_cast<int>(torques.size()) != m_sim.getModel().numExoActuators())
        throw std::invalid_argument(fmt::format("ControlStep::holdExoTorques: {} torques for {} exo actuators",
                                                torques.size(), m_sim.getModel().numExoActuators()));
    m_device = nullptr;
    m_exoMode = ExoMode::kHeld;
    m_exoTorques = torques;
}

void ControlStep::releaseExo() {
    m_device = nullptr;
    m_exoMode = ExoMode::kNone;
    m_applied.clear();
}

void ControlStep::reset(bool controllers) {
    const SimTK::State& s = m_sim.getState();
    if (m_sensors) m_sensors->reset(s);
    if (controllers) {
        m_human.reset(m_sim.getModel(), s);
        if (m_device) m_device->reset();
    }
    m_report = StepReport{};
    m_steps = 0;
}

const StepReport& ControlStep::advance() {
    const model::HumanExoSystem& sys = m_sim.getModel();
    m_report = StepReport{};
    m_human.compute(sys, m_sim.getState(), m_commands);
    if (m_exoMode == ExoMode::kDevice) {
        if (!m_sensors) throw std::logic_error("ControlStep: a device needs the device sensors (setSensors)");
        m_device->compute(m_sensors->getDelayed(), m_exoTorques);
    }
    SimTK::State& cs = m_sim.updCommandState();
    sys.setJointCommands(cs, m_commands);
    if (m_exoMode != ExoMode::kNone && sys.hasExo()) m_applied = sys.setExoTorques(cs, m_exoTorques);
    if (m_sim.step() != model::StepStatus::Ok) {
        m_report.diverged = true;
        m_report.divergence = m_sim.getDivergenceMessage();
        return m_report;
    }
    ++m_steps;
    const SimTK::State& after = m_sim.getState();
    if (m_sensors) m_sensors->update(after);
    m_report.fall = model::checkFall(sys, after);
    return m_report;
}

}  // namespace exoguard::controllers
