#include "tasks/walk/walk_schedule.h"

#include <algorithm>

#include <fmt/format.h>

#include "config/input_error.h"
#include "config/strict_toml.h"

namespace exoguard::learning {

double ScheduledValue::at(long long it) const {
    if (points.empty()) return 0.0;
    if (it <= points.front().first) return points.front().second;
    if (it >= points.back().first) return points.back().second;
    for (std::size_t k = 1; k < points.size(); ++k) {
        if (it <= points[k].first) {
            const auto& [i0, v0] = points[k - 1];
            const auto& [i1, v1] = points[k];
            return v0 + (v1 - v0) * static_cast<double>(it - i0) / static_cast<double>(i1 - i0);
        }
    }
    return points.back().second;
}

std::vector<const ScheduledValue*> WalkSchedule::allSeries() const {
    std::vector<const ScheduledValue*> all{&k_q, &target_lead, &w_grf, &w_tau, &w_rate, &phase_rate_max};
    for (const auto& [name, value] : pd_gain_scale) all.push_back(&value);
    return all;
}

bool WalkSchedule::empty() const {
    for (const ScheduledValue* v : allSeries())
        if (!v->points.empty()) return false;
    return true;
}

long long WalkSchedule::endIteration() const {
    long long end = 0;
    for (const ScheduledValue* v : allSeries())
        if (!v->points.empty()) end = std::max(end, v->points.back().first);
    return end;
}

WalkTaskConfig WalkSchedule::apply(const WalkTaskConfig& base, long long it) const {
    WalkTaskConfig c = base;
    if (!k_q.points.empty()) c.k_q = k_q.at(it);
    if (!target_lead.points.empty()) c.target_lead = target_lead.at(it);
    if (!w_grf.points.empty()) c.w_grf = w_grf.at(it);
    if (!w_tau.points.empty()) c.w_tau = w_tau.at(it);
    if (!w_rate.points.empty()) c.w_rate = w_rate.at(it);
    if (!phase_rate_max.points.empty()) c.phase_rate_max = phase_rate_max.at(it);
    for (const auto& entry : pd_gain_scale) {
        // Named, not a structured binding: C++17 lambdas cannot capture those (clang refuses).
        const std::string& name = entry.first;
        const ScheduledValue& value = entry.second;
        auto hit = std::find_if(c.pd_gain_scale.begin(), c.pd_gain_scale.end(),
                                [&](const auto& e) { return e.first == name; });
        if (hit != c.pd_gain_scale.end()) hit->second = value.at(it);
        else c.pd_gain_scale.emplace_back(name, value.at(it));
    }
    return c;
}

namespace {

ScheduledValue readSeries(StrictTable& t, const std::string& key, double low, double high, const std::string& unit) {
    const toml::node* node = t.find(key);
    const toml::array* arr = node ? node->as_array() : nullptr;
    const std::string expected = fmt::format("expected [[iteration, value], ...] with iterations increasing from 0 "
                                             "and values in [{}, {}] {}", low, high, unit);
    if (!arr || arr->empty()) throw InputError(fmt::format("{}: {}", t.where(key), expected));
    ScheduledValue s;
    for (const auto& p : *arr) {
        const toml::array* pair = p.as_array();
        if (!pair || pair->size() != 2) throw InputError(fmt::format("{}: {}", t.where(key), expected));
        const auto it = (*pair)[0].value<long long>();
        const auto v = (*pair)[1].value<double>();
        if (!it || !v || *it < 0 || !(*v >= low && *v <= high) ||
            (!s.points.empty() && *it <= s.points.back().first))
            throw InputError(fmt::format("{}: point [{}, {}]: {}", t.where(key), it ? std::to_string(*it) : "?",
                                         v ? fmt::format("{}", *v) : "?", expected));
        s.points.emplace_back(*it, *v);
    }
    return s;
}

}  // namespace

WalkSchedule readWalkSchedule(StrictTable& t) {
    WalkSchedule s;
    if (t.has("k_q")) s.k_q = readSeries(t, "k_q", 0.01, 1000, "1/rad^2");
    if (t.has("target_lead")) s.target_lead = readSeries(t, "target_lead", 0, 0.2, "s");
    if (t.has("w_grf")) s.w_grf = readSeries(t, "w_grf", 0, 100, "");
    if (t.has("w_tau")) s.w_tau = readSeries(t, "w_tau", 0, 100, "");
    if (t.has("w_rate")) s.w_rate = readSeries(t, "w_rate", 0, 100, "");
    if (t.has("phase_rate_max")) s.phase_rate_max = readSeries(t, "phase_rate_max", 1.0, 3.0, "");
    if (auto g = t.getTable("pd_gain_scale")) {
        for (const std::string& name : g->keys()) {
            // The coordinate's name is checked when the task is built (as [env] pd_gain_scale's).
            s.pd_gain_scale.emplace_back(name, readSeries(*g, name, 0.01, 10, ""));
        }
        g->finish();
    }
    t.finish({"k_q", "target_lead", "w_grf", "w_tau", "w_rate", "phase_rate_max", "pd_gain_scale"});
    return s;
}

WalkSchedule loadWalkSchedule(const std::string& path) {
    const toml::table root = parseTomlFile(path);
    const toml::table* sched = root["schedule"].as_table();
    if (!sched) return {};
    StrictTable t(*sched, path, "[schedule]");
    return readWalkSchedule(t);
}

}  // namespace exoguard::learning
