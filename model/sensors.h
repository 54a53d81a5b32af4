// What the device's sensors and the person's senses report, with latency and optional noise.
#pragma once

#include <array>
#include <random>
#include <vector>

#include <Simbody.h>

#include "model/delay_line.h"
#include "model/human_exo_system.h"

namespace exoguard::model {

/// One reading of the exo's sensors, in G. With no exo worn, the IMU is taken as strapped to the
/// pelvis and the encoders read the human hip angles (for the predictor's baseline).
struct DeviceReading {
    SimTK::Vec3 w_GE{0};       ///< IMU angular velocity [rad/s]
    SimTK::Vec3 dw_GE{0};      ///< IMU angular acceleration [rad/s^2], differenced over one step
    SimTK::Vec3 v_GCom{0};     ///< COM velocity [m/s] (the device's COM estimate; here exact)
    SimTK::Vec3 a_GCom{0};     ///< COM acceleration [m/s^2], differenced over one step
    std::array<double, 4> hip_q{};  ///< encoder angles: flexion l, r, adduction l, r [rad]
    std::array<double, 4> hip_u{};  ///< encoder rates [rad/s]
};

/// Which sensors a device design has.
enum class SensorSet { Imu, Encoder, ImuEncoder };
const char* toString(SensorSet s);
SensorSet parseSensorSet(const std::string& text, const std::string& what);
/// Feature vector of a sensor set: imu = w, dw, v_com, a_com (12); encoder = hip flexion angles
/// and rates (4); imu+encoder = the paper's 10-D state: dw, w, hip angles, hip rates.
std::vector<double> sensorFeatures(const DeviceReading& r, SensorSet set);
int sensorFeatureCount(SensorSet set);

struct SensorConfig {
    double delay = 0.040;        ///< [s], a whole number of control steps (the paper: 40-50 ms)
    double gyro_noise = 0;       ///< white-noise SD [rad/s]
    double encoder_noise = 0;    ///< [rad]
};

/// The device's sensors, sampled once per control step and delivered `delay` later.
class DeviceSensors {
public:
    DeviceSensors(const HumanExoSystem& system, SensorConfig config, double controlInterval);
    /// Starts the delay line and the differencing from `state`.
    void reset(const SimTK::State& state, unsigned long long seed = 0);
    /// Reads the sensors at the end of a control step; returns the delayed reading.
    const DeviceReading& update(const SimTK::State& state);
    const DeviceReading& getDelayed() const { return m_line.delayed(); }
    const DeviceReading& getNewest() const { return m_line.newest(); }
    int delaySteps() const { return m_line.delaySteps(); }

private:
    DeviceReading read(const SimTK::State& state) const;
    const HumanExoSystem& m_system;
    SensorConfig m_config;
    double m_dt;
    DelayLine<DeviceReading> m_line;
    DeviceReading m_previous;
    std::mt19937_64 m_rng;
};

/// The human policy's 52 physical inputs (the phase is added by the policy): 23 joint angles,
/// 23 joint speeds, COM linear velocity (3) and COM angular velocity (3), in G.
std::array<double, 52> calcHumanObservation(const HumanExoSystem& system, const SimTK::State& state);

/// Number of control steps in `delay` seconds; InputError unless it is a whole number of steps.
int delayInSteps(double delay, double controlInterval, const std::string& what);

}  // namespace exoguard::model
