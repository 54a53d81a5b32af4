#include "model/push.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "config/input_error.h"

namespace exoguard::model {

SimTK::Vec3 Push::forceInGround() const {
    return magnitude * SimTK::Vec3(std::cos(direction), 0.0, -std::sin(direction));
}

SimTK::Vec3 calcAveragePushForce(const std::vector<Push>& pushes, double t0, double t1) {
    SimTK::Vec3 F(0);
    for (const Push& p : pushes) {
        const double overlap = std::min(t1, p.start + p.duration) - std::max(t0, p.start);
        if (overlap > 0) F += p.forceInGround() * (overlap / (t1 - t0));
    }
    return F;
}

Push parsePush(const std::string& spec) {
    std::map<std::string, double> values;
    std::stringstream ss(spec);
    std::string item;
    const char* expected = "expected magnitude=N,direction=DEG,start=S,duration=S";
    while (std::getline(ss, item, ',')) {
        const auto eq = item.find('=');
        if (eq == std::string::npos)
            throw InputError(fmt::format("--push '{}': item '{}' has no '=': {}", spec, item, expected));
        const std::string key = item.substr(0, eq), text = item.substr(eq + 1);
        if (key != "magnitude" && key != "direction" && key != "start" && key != "duration")
            throw InputError(fmt::format("--push '{}': unknown item '{}': {}", spec, key, expected));
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || !std::isfinite(v))
            throw InputError(fmt::format("--push '{}': {} = '{}' is not a number", spec, key, text));
        if (!values.emplace(key, v).second)
            throw InputError(fmt::format("--push '{}': {} given twice", spec, key));
    }
    for (const char* k : {"magnitude", "direction", "start", "duration"})
        if (!values.count(k)) throw InputError(fmt::format("--push '{}': missing {}: {}", spec, k, expected));
    Push p;
    p.magnitude = values["magnitude"];
    p.direction = values["direction"] * M_PI / 180.0;
    p.start = values["start"];
    p.duration = values["duration"];
    if (p.magnitude < 0 || p.magnitude > 1e5)
        throw InputError(fmt::format("--push '{}': magnitude = {} N: expected a value in [0, 100000] N", spec, p.magnitude));
    if (!(p.duration > 0) || p.duration > 10)
        throw InputError(fmt::format("--push '{}': duration = {} s: expected a value in (0, 10] s", spec, p.duration));
    if (p.start < 0)
        throw InputError(fmt::format("--push '{}': start = {} s: expected a time >= 0 s", spec, p.start));
    if (!(values["direction"] >= -360 && values["direction"] <= 360))
        throw InputError(fmt::format("--push '{}': direction = {} deg: expected a value in [-360, 360] deg", spec,
                                     values["direction"]));
    return p;
}

}  // namespace exoguard::model
