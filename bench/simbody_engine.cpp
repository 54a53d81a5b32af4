// Simbody: ExoGuard's own HumanExoSystem and Simulation, commands as JointCommands (the servo
// force evaluates them at every integrator stage), exactly as the rest of ExoGuard runs.
#include <fmt/format.h>

#include "bench/engines.h"
#include "controllers/control_step.h"
#include "model/simulation.h"

namespace exoguard::bench {

namespace {

/// The bench's squat as a human controller: the setup's targets, gains and pelvis balance.
class SquatController : public controllers::HumanController {
public:
    explicit SquatController(const BenchSetup& setup) : m_setup(setup) {}
    void reset(const model::HumanExoSystem& sys, const SimTK::State& s) override {
        calcTilt(sys.getPelvis().getBodyRotation(s).y(), m_pitch0, m_roll0);
    }
    void compute(const model::HumanExoSystem& sys, const SimTK::State& s,
                 std::vector<model::JointCommand>& commands) override {
        Array23 q, u, ff{};
        calcTargets(m_setup, s.getTime(), q, u);
        const SimTK::MobilizedBody& pelvis = sys.getPelvis();
        addBalance(m_setup, pelvis.getBodyRotation(s).y(), pelvis.getBodyAngularVelocity(s), m_pitch0, m_roll0, ff);
        const auto& g = m_setup.gains;
        commands.resize(kNumActuated);
        for (int i = 0; i < kNumActuated; ++i) commands[i] = {q[i], u[i], g.kp[i], g.kd[i], ff[i], g.tau_max[i]};
    }

private:
    const BenchSetup& m_setup;
    double m_pitch0 = 0, m_roll0 = 0;
};

class SimbodyEngine : public Engine {
public:
    SimbodyEngine(const BenchSetup& setup, const SimbodyOptions& opt) : m_setup(setup), m_opt(opt) {
        model::ModelConfig cfg;
        cfg.exo = setup.exo;
        cfg.exo.variant = opt.variant;
        cfg.exo.anchor = opt.anchor;
        cfg.integrator = opt.integrator;
        m_sys = std::make_unique<model::HumanExoSystem>(setup.human, cfg);
        m_s0 = m_sys->makeDefaultState();
        m_sim = std::make_unique<model::Simulation>(*m_sys);
        m_step = std::make_unique<controllers::ControlStep>(*m_sim, m_squat);
        reset();
    }
    std::string name() const override { return "exoguard"; }
    void reset() override {
        m_sim->initialize(m_s0);
        m_step->reset();
        m_ok = true;
    }
    bool step() override {
        if (!m_ok) return false;
        // The squat is judged by the bench (pelvis height), not by the fall check.
        m_ok = !m_step->advance().diverged;
        return m_ok;
    }
    double pelvisHeight() const override { return m_sys->getPelvis().getBodyOriginLocation(m_sim->getState())[1]; }
    double time() const override { return m_sim->getTime(); }
    double exoConstraintError() const override { return m_sys->calcConstraintViolation(m_sim->getState()); }
    std::string describe() const override {
        const auto& ic = m_opt.integrator;
        return fmt::format("Simbody 3.7 (Debian), exo {} ({}), {} sub-step {} ms, {} constraint equations",
                           model::toString(m_opt.variant),
                           model::toString(m_opt.anchor),
                           model::toString(ic.kind), ic.substep * 1e3, m_sys->numConstraintEquations());
    }
    const model::HumanExoSystem& system() const { return *m_sys; }

private:
    const BenchSetup& m_setup;
    SimbodyOptions m_opt;
    std::unique_ptr<model::HumanExoSystem> m_sys;
    std::unique_ptr<model::Simulation> m_sim;
    SimTK::State m_s0;
    SquatController m_squat{m_setup};
    std::unique_ptr<controllers::ControlStep> m_step;
    bool m_ok = true;
};

}  // namespace

std::unique_ptr<Engine> makeSimbodyEngine(const BenchSetup& setup, const SimbodyOptions& options) {
    return std::make_unique<SimbodyEngine>(setup, options);
}

}  // namespace exoguard::bench
