// A fixed delay of whole control steps: what a sensor read `delay` steps ago.
#pragma once

#include <cstddef>
#include <vector>

namespace exoguard::model {

/// Ring buffer returning the value pushed `delaySteps` pushes ago. Before that many pushes it
/// returns the first value (the sensor is assumed to have read the initial state until then).
template <class T>
class DelayLine {
public:
    explicit DelayLine(int delaySteps = 0) : m_delay(delaySteps), m_buffer(delaySteps + 1) {}
    void reset(const T& value) {
        for (auto& b : m_buffer) b = value;
        m_head = 0;
    }
    /// Pushes the newest value and returns the one from `delaySteps` pushes before it.
    const T& push(const T& value) {
        m_head = (m_head + 1) % m_buffer.size();
        m_buffer[m_head] = value;
        return delayed();
    }
    const T& delayed() const { return m_buffer[(m_head + 1) % m_buffer.size()]; }
    const T& newest() const { return m_buffer[m_head]; }
    int delaySteps() const { return m_delay; }

private:
    int m_delay;
    std::vector<T> m_buffer;
    std::size_t m_head = 0;
};

}  // namespace exoguard::model
