#include "controllers/trajectory_files.h"

#include <cstdio>
#include <fstream>

#include <fmt/format.h>

#include "config/input_error.h"

namespace exoguard::controllers {

namespace {

std::ofstream openTemp(const std::string& path) {
    std::ofstream out(path + ".tmp");
    if (!out) throw InputError(fmt::format("{}: cannot write", path));
    out.precision(9);
    return out;
}

void commit(std::ofstream& out, const std::string& path) {
    out.close();
    if (std::rename((path + ".tmp").c_str(), path.c_str()) != 0)
        throw InputError(fmt::format("{}: cannot move the finished file into place", path));
}

}  // namespace

void writeMotFile(const std::string& path, const model::HumanExoSystem& sys, const std::vector<RecordedStep>& steps,
                  const std::string& name) {
    std::ofstream out = openTemp(path);
    const auto& coords = sys.getCoordinates();
    out << name << "\nversion=1\nnRows=" << steps.size() << "\nnColumns=" << 7 + coords.size()
        << "\ninDegrees=yes\nendheader\n";
    out << "time\tpelvis_tilt\tpelvis_list\tpelvis_rotation\tpelvis_tx\tpelvis_ty\tpelvis_tz";
    for (const auto& c : coords) out << "\t" << c.name;
    out << "\n";
    const double deg = 180.0 / SimTK::Pi;
    for (const auto& r : steps) {
        const SimTK::Vec3 a = r.R_GP.convertThreeAxesRotationToThreeAngles(SimTK::BodyRotationSequence, SimTK::ZAxis,
                                                                          SimTK::XAxis, SimTK::YAxis);
        out << r.t << "\t" << a[0] * deg << "\t" << a[1] * deg << "\t" << a[2] * deg << "\t" << r.p_GP[0] << "\t"
            << r.p_GP[1] << "\t" << r.p_GP[2];
        for (double q : r.q) out << "\t" << q * deg;
        out << "\n";
    }
    commit(out, path);
}

void writeTrajectoryCsv(const std::string& path, const model::HumanExoSystem& sys, const std::vector<RecordedStep>& steps) {
    std::ofstream out = openTemp(path);
    const auto& coords = sys.getCoordinates();
    out << "time_s";
    for (const auto& c : coords) out << "," << c.name << "_rad";
    for (const auto& c : coords) out << "," << c.name << "_torque_Nm";
    const int nExo = sys.numExoActuators();
    const char* exoNames[4] = {"exo_flexion_l_Nm", "exo_flexion_r_Nm", "exo_adduction_l_Nm", "exo_adduction_r_Nm"};
    for (int a = 0; a < nExo; ++a) out << "," << exoNames[a];
    auto vec = [&](const std::string& n) { out << "," << n << "_x," << n << "_y," << n << "_z"; };
    vec("pelvis_m"); vec("pelvis_velocity_mps"); vec("com_m"); vec("com_velocity_mps");
    vec("grf_l_N"); vec("grf_r_N"); vec("heel_l_m"); vec("heel_r_m"); vec("toe_l_m"); vec("toe_r_m");
    out << ",constraint_violation_m\n";
    for (const auto& r : steps) {
        out << r.t;
        for (double q : r.q) out << "," << q;
        for (double t : r.tau) out << "," << t;
        for (int a = 0; a < nExo; ++a) out << "," << (a < static_cast<int>(r.exo_tau.size()) ? r.exo_tau[a] : 0.0);
        auto put = [&](const SimTK::Vec3& v) { out << "," << v[0] << "," << v[1] << "," << v[2]; };
        put(r.p_GP); put(r.v_GP); put(r.p_GCom); put(r.v_GCom);
        put(r.F_foot[0]); put(r.F_foot[1]); put(r.p_heel[0]); put(r.p_heel[1]); put(r.p_toe[0]); put(r.p_toe[1]);
        out << "," << r.constraint_violation << "\n";
    }
    commit(out, path);
}

}  // namespace exoguard::controllers
