// What drives the exoskeleton's hip actuators each control step.
#pragma once

#include <vector>

#include <Simbody.h>

#include "model/human_exo_system.h"
#include "model/sensors.h"

namespace exoguard::controllers {

/// A device controller: it sees only the delayed device reading (what the device's sensors
/// report), never the simulated state. The model clamps what it asks to the torque limit.
class ExoController {
public:
    virtual ~ExoController() = default;
    virtual void reset() = 0;
    /// Writes one torque per actuator [N m] (order of HumanExoSystem::setExoTorques).
    virtual void compute(const model::DeviceReading& delayed, std::vector<double>& torques) = 0;
};

}  // namespace exoguard::controllers
