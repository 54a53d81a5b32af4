#include "model/sensors.h"

#include <cmath>

#include <fmt/format.h>

#include "config/input_error.h"

namespace exoguard::model {

const char* toString(SensorSet s) {
    switch (s) {
        case SensorSet::Imu: return "imu";
        case SensorSet::Encoder: return "encoder";
        case SensorSet::ImuEncoder: return "imu+encoder";
    }
    return "?";
}

SensorSet parseSensorSet(const std::string& text, const std::string& what) {
    if (text == "imu") return SensorSet::Imu;
    if (text == "encoder") return SensorSet::Encoder;
    if (text == "imu+encoder") return SensorSet::ImuEncoder;
    throw InputError(fmt::format("{} = '{}': expected imu, encoder or imu+encoder", what, text));
}

int sensorFeatureCount(SensorSet s) { return s == SensorSet::Imu ? 12 : s == SensorSet::Encoder ? 4 : 10; }

std::vector<double> sensorFeatures(const DeviceReading& r, SensorSet s) {
    std::vector<double> f;
    auto add = [&](const SimTK::Vec3& v) { f.insert(f.end(), {v[0], v[1], v[2]}); };
    switch (s) {
        case SensorSet::Imu: add(r.w_GE); add(r.dw_GE); add(r.v_GCom); add(r.a_GCom); break;
        case SensorSet::Encoder: f = {r.hip_q[0], r.hip_q[1], r.hip_u[0], r.hip_u[1]}; break;
        case SensorSet::ImuEncoder:
            add(r.dw_GE); add(r.w_GE);
            f.insert(f.end(), {r.hip_q[0], r.hip_q[1], r.hip_u[0], r.hip_u[1]});
            break;
    }
    return f;
}

int delayInSteps(double delay, double dt, const std::string& what) {
    const double steps = delay / dt;
    if (delay < 0 || std::abs(steps - std::round(steps)) > 1e-6)
        throw InputError(fmt::format("{} = {} s: expected a non-negative multiple of the control interval {} s",
                                     what, delay, dt));
    return static_cast<int>(std::lround(steps));
}

DeviceSensors::DeviceSensors(const HumanExoSystem& system, SensorConfig config, double dt)
    : m_system(system), m_config(config), m_dt(dt), m_line(delayInSteps(config.delay, dt, "sensor delay")) {}

DeviceReading DeviceSensors::read(const SimTK::State& s) const {
    DeviceReading r;
    const SimTK::MobilizedBody& imuBody = m_system.hasExo() ? m_system.getExoFrame() : m_system.getPelvis();
    r.w_GE = imuBody.getBodyAngularVelocity(s);
    r.v_GCom = m_system.calcHumanComVelocity(s);
    const int axes = std::max(2, m_system.numExoActuators());
    for (int a = 0; a < 4; ++a) {
        if (a < axes || !m_system.hasExo()) {
            r.hip_q[a] = m_system.getExoJointAngle(s, a);
            r.hip_u[a] = m_system.getExoJointRate(s, a);
        }
    }
    return r;
}

void DeviceSensors::reset(const SimTK::State& s, unsigned long long seed) {
    m_rng.seed(seed);
    m_previous = read(s);
    m_line.reset(m_previous);
}

const DeviceReading& DeviceSensors::update(const SimTK::State& s) {
    DeviceReading r = read(s);
    // Accelerations by differencing over one control step, as a device would from its gyro.
    r.dw_GE = (r.w_GE - m_previous.w_GE) / m_dt;
    r.a_GCom = (r.v_GCom - m_previous.v_GCom) / m_dt;
    m_previous = r;
    if (m_config.gyro_noise > 0 || m_config.encoder_noise > 0) {
        std::normal_distribution<double> n(0.0, 1.0);
        for (int k = 0; k < 3; ++k) r.w_GE[k] += m_config.gyro_noise * n(m_rng);
        for (auto& q : r.hip_q) q += m_config.encoder_noise * n(m_rng);
    }
    return m_line.push(r);
}

std::array<double, 52> calcHumanObservation(const HumanExoSystem& system, const SimTK::State& s) {
    std::array<double, 52> o{};
    system.getCoordinateValues(s, o.data());
    system.getCoordinateSpeeds(s, o.data() + 23);
    const SimTK::Vec3 v = system.calcHumanComVelocity(s), w = system.calcHumanComAngularVelocity(s);
    for (int k = 0; k < 3; ++k) {
        o[46 + k] = v[k];
        o[49 + k] = w[k];
    }
    return o;
}

}  // namespace exoguard::model
