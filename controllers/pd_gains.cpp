#include "controllers/pd_gains.h"

#include <fmt/format.h>

#include "config/input_error.h"
#include "config/strict_toml.h"

namespace exoguard::controllers {

PdGains defaultPdGains() {
    // {kp, kd, tau_max} per coordinate (order of docs/notation.md).
    struct Row { double kp, kd, tau_max; };
    const Row hip_flex{850, 50, 340}, hip_add{850, 40, 340}, hip_rot{400, 20, 340};
    const Row knee{850, 50, 255}, ankle_df{680, 10, 150}, ankle_inv{300, 2, 150};
    const Row lumbar{1700, 60, 340}, spine{1000, 40, 340};
    const Row sh_flex{500, 20, 170}, sh_add{500, 20, 170}, sh_rot{200, 5, 170}, elbow{300, 10, 100};
    const Row rows[kNumActuated] = {hip_flex, hip_add, hip_rot, knee, ankle_df, ankle_inv,
                                    hip_flex, hip_add, hip_rot, knee, ankle_df, ankle_inv,
                                    lumbar, lumbar, spine,
                                    sh_flex, sh_add, sh_rot, elbow, sh_flex, sh_add, sh_rot, elbow};
    PdGains g;
    for (int i = 0; i < kNumActuated; ++i) {
        g.kp[i] = rows[i].kp;
        g.kd[i] = rows[i].kd;
        g.tau_max[i] = rows[i].tau_max;
    }
    return g;
}

void readPdGains(StrictTable& t, const model::HumanExoSystem& system, PdGains& g) {
    auto readMap = [&](const char* key, std::array<double, kNumActuated>& out, double high, const char* unit) {
        auto sub = t.getTable(key);
        if (!sub) return;
        for (const auto& c : system.getCoordinates()) {
            if (sub->has(c.name)) out[system.findCoordinate(c.name)] = sub->requireDoubleIn(c.name, 0, high, unit);
        }
        sub->finish();  // a name that is not a coordinate is an unknown key
    };
    readMap("kp", g.kp, 1e5, "N m/rad");
    readMap("kd", g.kd, 1e4, "N m s/rad");
    readMap("tau_max", g.tau_max, 1e4, "N m");
    t.finish();
}

}  // namespace exoguard::controllers
