#include "predictor/svm_scaling.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "config/atomic_file.h"
#include "config/input_error.h"

namespace exoguard::learning {

FeatureScaling FeatureScaling::fit(const std::vector<std::vector<double>>& rows, std::vector<std::string> names) {
    const std::size_t n = names.size();
    FeatureScaling s;
    s.names = std::move(names);
    s.offset.assign(n, 0.0);
    s.scale.assign(n, 1.0);
    if (rows.empty()) return s;
    for (const auto& r : rows)
        for (std::size_t k = 0; k < n; ++k) s.offset[k] += r.at(k);
    for (auto& m : s.offset) m /= static_cast<double>(rows.size());
    std::vector<double> var(n, 0.0);
    for (const auto& r : rows)
        for (std::size_t k = 0; k < n; ++k) var[k] += (r[k] - s.offset[k]) * (r[k] - s.offset[k]);
    for (std::size_t k = 0; k < n; ++k) {
        const double sd = std::sqrt(var[k] / static_cast<double>(rows.size()));
        s.scale[k] = sd > 1e-12 ? sd : 1.0;
    }
    return s;
}

void FeatureScaling::apply(const double* x, double* out) const {
    for (std::size_t k = 0; k < offset.size(); ++k) out[k] = (x[k] - offset[k]) / scale[k];
}

std::vector<double> FeatureScaling::apply(const std::vector<double>& x) const {
    if (x.size() != offset.size())
        throw InputError(fmt::format("feature scaling: {} features given, expected {}", x.size(), offset.size()));
    std::vector<double> out(x.size());
    apply(x.data(), out.data());
    return out;
}

void FeatureScaling::save(const std::string& path) const {
    std::string text = "# exoguard feature scaling v1: x_scaled = (x - offset) / scale\nfeature,offset,scale\n";
    for (std::size_t k = 0; k < offset.size(); ++k)
        text += fmt::format("{},{:.17g},{:.17g}\n", k < names.size() ? names[k] : fmt::format("f{}", k), offset[k],
                            scale[k]);
    writeFileAtomically(path, text);
}

FeatureScaling FeatureScaling::load(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError(fmt::format("{}: cannot open the feature scaling file", path));
    std::string line;
    if (!std::getline(in, line) || line.rfind("# exoguard feature scaling v1", 0) != 0)
        throw InputError(fmt::format("{}: line 1: expected '# exoguard feature scaling v1'", path));
    if (!std::getline(in, line) || line != "feature,offset,scale")
        throw InputError(fmt::format("{}: line 2: expected 'feature,offset,scale'", path));
    FeatureScaling s;
    int lineNo = 2;
    while (std::getline(in, line)) {
        ++lineNo;
        if (line.empty()) continue;
        std::istringstream cells(line);
        std::string name, a, b;
        std::getline(cells, name, ',');
        std::getline(cells, a, ',');
        std::getline(cells, b, ',');
        char *ea = nullptr, *eb = nullptr;
        const double off = std::strtod(a.c_str(), &ea), sc = std::strtod(b.c_str(), &eb);
        if (a.empty() || b.empty() || *ea || *eb || !std::isfinite(off) || !(sc > 0 && std::isfinite(sc)))
            throw InputError(fmt::format("{}: line {}: '{}': expected name,offset,scale with a finite offset and a "
                                         "positive scale", path, lineNo, line));
        s.names.push_back(name);
        s.offset.push_back(off);
        s.scale.push_back(sc);
    }
    if (s.offset.empty()) throw InputError(fmt::format("{}: no features", path));
    return s;
}

}  // namespace exoguard::learning
