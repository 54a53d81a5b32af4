// MuJoCo 2.2: the same human as an MJCF text generated from the description (hinge joints per
// coordinate, in the listed order, which MuJoCo composes body-fixed as Simbody's Gimbal and
// Universal do), loaded with mj_loadXML from a temporary file.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include "bench/engines.h"

namespace exoguard::bench {

namespace {

std::string v3(const model::Vec3d& v) { return fmt::format("{:.9g} {:.9g} {:.9g}", v[0], v[1], v[2]); }

// kd: the PD's rate gain of each coordinate (docs/notation.md order), folded into the joint's
// damping, which MuJoCo's Euler integrates implicitly.
void writeBody(std::ostringstream& x, const model::HumanDescription& H, const Array23& kd, int bi,
               const model::Vec3d& p, int depth) {
    const auto& b = H.bodies[bi];
    const auto names = H.coordinateNames();
    const std::string pad(2 * depth, ' ');
    x << pad << fmt::format("<body name=\"{}\" pos=\"{}\">\n", b.name, v3(p));
    if (b.joint == model::JointType::Free) x << pad << "  <freejoint name=\"pelvis_root\"/>\n";
    for (const auto& c : b.coordinates) {
        const int i = static_cast<int>(std::find(names.begin(), names.end(), c.name) - names.begin());
        x << pad << fmt::format("  <joint name=\"{}\" type=\"hinge\" axis=\"{}\" limited=\"true\" range=\"{:.9g} {:.9g}\" "
                                "damping=\"{:.9g}\" stiffness=\"{:.9g}\" springref=\"0\"/>\n",
                                c.name, v3(c.axis), c.range_low, c.range_high, c.damping + kd[i], c.stiffness);
    }
    const model::Vec3d I = model::boxInertia(b.mass, b.inertia_box);
    x << pad << fmt::format("  <inertial pos=\"{}\" mass=\"{:.9g}\" diaginertia=\"{}\"/>\n", v3(b.p_BCom), b.mass, v3(I));
    for (const auto& s : H.contact_spheres)
        if (s.body == b.name)
            x << pad << fmt::format("  <geom name=\"{}\" type=\"sphere\" size=\"0.03\" pos=\"{}\" contype=\"1\" "
                                    "conaffinity=\"0\" friction=\"0.8 0.005 0.0001\"/>\n", s.name, v3(s.p_BS));
    for (int ci = 0; ci < static_cast<int>(H.bodies.size()); ++ci)
        if (H.bodies[ci].parent == b.name) writeBody(x, H, kd, ci, H.bodies[ci].p_PJ, depth + 1);
    x << pad << "</body>\n";
}

}  // namespace

std::string makeMjcf(const BenchSetup& setup, bool withExo) {
    const auto& H = setup.human;
    const model::ExoConfig& e = setup.exo;
    std::ostringstream x;
    const SimTK::Vec3& p0 = setup.X_GP0.p();
    const model::Vec3d pelvisPos{p0[0], p0[1], p0[2]};
    x << "<mujoco model=\"kima_human_peer_bench\">\n"
      << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
      << fmt::format("  <option timestep=\"{:.9g}\" integrator=\"Euler\" gravity=\"0 -9.81 0\"/>\n",
                     setup.motion.control_interval)
      << "  <worldbody>\n"
      << "    <geom name=\"ground\" type=\"plane\" size=\"0 0 1\" zaxis=\"0 1 0\" contype=\"0\" conaffinity=\"1\" "
         "friction=\"0.8 0.005 0.0001\"/>\n";
    Array23 kd;
    std::copy(setup.gains.kd.begin(), setup.gains.kd.end(), kd.begin());
    writeBody(x, H, kd, 0, pelvisPos, 2);
    if (withExo) {
        // The exo frame: a free body at the pelvis pose, welded to it (relative pose from qpos0);
        // links on two hinges at the hip centres (flexion, then a passive adduction) whose cuff
        // points are `connect`ed to the thighs (3 equations a side; no point-in-plane in 2.2).
        const model::Vec3d If = model::boxInertia(e.frame_mass, e.frame_box);
        x << fmt::format("    <body name=\"exo_frame\" pos=\"{}\">\n      <freejoint name=\"exo_root\"/>\n", v3(pelvisPos))
          << fmt::format("      <inertial pos=\"{}\" mass=\"{:.9g}\" diaginertia=\"{}\"/>\n", v3(e.p_PFrameCom),
                         e.frame_mass, v3(If));
        for (int side = 0; side < 2; ++side) {
            const char* sfx = side == 0 ? "l" : "r";
            const double lateral = side == 0 ? -1.0 : 1.0;
            const auto& thigh = H.bodies[H.findBody(std::string("thigh_") + sfx)];
            const model::Vec3d Il = model::boxInertia(e.link_mass, {0.04, 2 * e.cuff_distance, 0.04});
            x << fmt::format("      <body name=\"exo_link_{}\" pos=\"{}\">\n", sfx, v3(thigh.p_PJ))
              << fmt::format("        <joint name=\"exo_flexion_{}\" type=\"hinge\" axis=\"0 0 1\"/>\n", sfx)
              << fmt::format("        <joint name=\"exo_adduction_{}\" type=\"hinge\" axis=\"{} 0 0\"/>\n", sfx, lateral)
              << fmt::format("        <inertial pos=\"0 {:.9g} {:.9g}\" mass=\"{:.9g}\" diaginertia=\"{}\"/>\n",
                             -e.cuff_distance, lateral * e.link_lateral_offset, e.link_mass, v3(Il))
              << "      </body>\n";
        }
        x << "    </body>\n";
    }
    x << "  </worldbody>\n";
    if (withExo)
        x << "  <equality>\n    <weld body1=\"pelvis\" body2=\"exo_frame\"/>\n"
          << fmt::format("    <connect body1=\"exo_link_l\" body2=\"thigh_l\" anchor=\"0 {:.9g} 0\"/>\n", -e.cuff_distance)
          << fmt::format("    <connect body1=\"exo_link_r\" body2=\"thigh_r\" anchor=\"0 {:.9g} 0\"/>\n", -e.cuff_distance)
          << "  </equality>\n";
    x << "</mujoco>\n";
    return x.str();
}

namespace {

class MujocoEngine : public Engine {
public:
    MujocoEngine(const BenchSetup& setup, bool withExo) : m_setup(setup), m_withExo(withExo) {
        const std::string xml = makeMjcf(setup, withExo);
        char path[] = "/tmp/exoguard_peer_bench_XXXXXX.xml";
        const int fd = mkstemps(path, 4);
        if (fd < 0) throw std::runtime_error("MuJoCo: cannot create a temporary MJCF file in /tmp");
        FILE* f = fdopen(fd, "w");
        std::fwrite(xml.data(), 1, xml.size(), f);
        std::fclose(f);
        char err[1000] = "";
        m_m = mj_loadXML(path, nullptr, err, sizeof err);
        std::remove(path);
        if (!m_m) throw std::runtime_error(std::string("MuJoCo: mj_loadXML failed: ") + err);
        m_d = mj_makeData(m_m);
        m_pelvis = mj_name2id(m_m, mjOBJ_BODY, "pelvis");
        m_pelvisQ = m_m->jnt_qposadr[mj_name2id(m_m, mjOBJ_JOINT, "pelvis_root")];
        m_pelvisV = m_m->jnt_dofadr[mj_name2id(m_m, mjOBJ_JOINT, "pelvis_root")];
        const auto names = setup.human.coordinateNames();
        for (int i = 0; i < kNumActuated; ++i) {
            const int j = mj_name2id(m_m, mjOBJ_JOINT, names[i].c_str());
            if (j < 0) throw std::runtime_error("MuJoCo: no joint " + names[i]);
            m_qadr[i] = m_m->jnt_qposadr[j];
            m_vadr[i] = m_m->jnt_dofadr[j];
        }
        if (withExo) {
            const int j = mj_name2id(m_m, mjOBJ_JOINT, "exo_root");
            m_exoQ = m_m->jnt_qposadr[j];
        }
        reset();
    }
    ~MujocoEngine() override {
        mj_deleteData(m_d);
        mj_deleteModel(m_m);
    }
    std::string name() const override { return "mujoco"; }
    void reset() override {
        mj_resetData(m_m, m_d);
        const SimTK::Quaternion quat = m_setup.X_GP0.R().convertRotationToQuaternion();  // (w, x, y, z)
        for (int k = 0; k < 3; ++k) m_d->qpos[m_pelvisQ + k] = m_setup.X_GP0.p()[k];
        for (int k = 0; k < 4; ++k) m_d->qpos[m_pelvisQ + 3 + k] = quat[k];
        if (m_withExo)
            for (int k = 0; k < 7; ++k) m_d->qpos[m_exoQ + k] = m_d->qpos[m_pelvisQ + k];
        for (int i = 0; i < kNumActuated; ++i) m_d->qpos[m_qadr[i]] = m_setup.q0[i];
        mj_forward(m_m, m_d);
        calcTilt(upAxis(), m_pitch0, m_roll0);
        m_ok = true;
    }
    bool step() override {
        if (!m_ok) return false;
        Array23 qt, ut, ff{};
        calcTargets(m_setup, m_d->time, qt, ut);
        addBalance(m_setup, upAxis(), angularVelocity(), m_pitch0, m_roll0, ff);
        const auto& g = m_setup.gains;
        for (int i = 0; i < kNumActuated; ++i) {
            // -kd u is in the joint damping (implicit); the rest of the PD is applied here.
            const double tau = g.kp[i] * (qt[i] - m_d->qpos[m_qadr[i]]) + g.kd[i] * ut[i] + ff[i];
            m_d->qfrc_applied[m_vadr[i]] = std::clamp(tau, -g.tau_max[i], g.tau_max[i]);
        }
        mj_step(m_m, m_d);
        for (int k = 0; k < m_m->nq; ++k)
            if (!std::isfinite(m_d->qpos[k])) return m_ok = false;
        return m_ok = m_d->warning[mjWARN_BADQACC].number == 0;
    }
    double pelvisHeight() const override { return m_d->xpos[3 * m_pelvis + 1]; }
    double time() const override { return m_d->time; }
    double exoConstraintError() const override {
        double e = 0;  // equality constraint rows of the last step
        for (int r = 0; r < m_d->nefc; ++r)
            if (m_d->efc_type[r] == mjCNSTR_EQUALITY) e = std::max(e, std::abs(m_d->efc_pos[r]));
        return e;
    }
    std::string describe() const override {
        return fmt::format("MuJoCo {} (Debian), Euler {} ms, Newton solver, pyramidal cone, soft limits, PD rate gain in the implicit joint damping{}",
                           mj_versionString(), m_m->opt.timestep * 1e3,
                           m_withExo ? ", exo: free body + weld equality, 2 connect equalities" : "");
    }

private:
    SimTK::Vec3 upAxis() const {
        const mjtNum* R = m_d->xmat + 9 * m_pelvis;  // row-major R_GP
        return SimTK::Vec3(R[1], R[4], R[7]);
    }
    SimTK::Vec3 angularVelocity() const {  // free joint: angular velocity in the body frame
        const mjtNum* R = m_d->xmat + 9 * m_pelvis;
        const mjtNum* w = m_d->qvel + m_pelvisV + 3;
        return SimTK::Vec3(R[0] * w[0] + R[1] * w[1] + R[2] * w[2], R[3] * w[0] + R[4] * w[1] + R[5] * w[2],
                           R[6] * w[0] + R[7] * w[1] + R[8] * w[2]);
    }

    const BenchSetup& m_setup;
    bool m_withExo;
    mjModel* m_m = nullptr;
    mjData* m_d = nullptr;
    int m_pelvis = -1, m_pelvisQ = 0, m_pelvisV = 0, m_exoQ = 0;
    std::array<int, kNumActuated> m_qadr{}, m_vadr{};
    double m_pitch0 = 0, m_roll0 = 0;
    bool m_ok = true;
};

}  // namespace

std::unique_ptr<Engine> makeMujocoEngine(const BenchSetup& setup, bool withExo) {
    return std::make_unique<MujocoEngine>(setup, withExo);
}

}  // namespace exoguard::bench
