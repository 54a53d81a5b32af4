// The stiff velocity-dependent forces of a system, linearized about a state, and the implicit
// velocity update they allow (IntegratorKind::ImplicitDampingEuler).
//
// Why: at sub-steps of 1 ms or more, semi-explicit Euler goes wrong on two damping terms of this
// model, not on its springs (bench/README.md, "Implicit damping"): the friction of
// the contact spheres, viscous below the 0.1 m/s transition velocity, and the joints' damping
// against small inertias (the foot about its long axis). MuJoCo's Euler and DART take joint damping
// implicitly for the same reason. Here each such term is written f(u) ~ f(u0) - K (u - u0) with
// K = sum G^T Gamma G positive semi-definite, and the velocity update solves with M + h K.
#pragma once

#include <vector>

#include <Eigen/Dense>
#include <Simbody.h>

namespace exoguard::model {

/// Linearized damping: f(u) ~ f(u0) - K (u - u0), K = sum over stations of J_S^T Gamma J_S plus
/// the diagonal of the mobilities' d.
struct VelocityDamping {
    /// A point of a body, damped in G by a 3x3 block (contact friction and dissipation).
    struct Station {
        SimTK::MobilizedBodyIndex body;
        SimTK::Vec3 p_BS;       ///< the station in the body frame [m]
        Eigen::Matrix3d Gamma;  ///< [N s/m], in G, symmetric positive semi-definite
    };
    /// One generalized speed, damped by a scalar (joint damping, servo rate gain).
    struct Mobility {
        int u_index = 0;        ///< slot in the State's u
        double d = 0;           ///< [N m s/rad] >= 0
    };
    std::vector<Station> stations;
    std::vector<Mobility> mobilities;
    void clear() { stations.clear(); mobilities.clear(); }
    bool empty() const { return stations.empty() && mobilities.empty(); }
};

/// A system that can linearize its velocity-dependent forces (State realized to Velocity).
class VelocityDampingSource {
public:
    virtual ~VelocityDampingSource() = default;
    virtual void linearizeDamping(const SimTK::State& s, VelocityDamping& out) const = 0;
};

/// The mobilities' hinge columns S (6 x nu: angular, then linear at the ground origin, in G) with
/// each u's body, each body's parent and u slots: what both matrices below are built from, so a
/// step computes them once. Needs Stage::Position.
struct TreeHinges {
    Eigen::Matrix<double, 6, Eigen::Dynamic> S;
    std::vector<int> bodyOfU;        ///< MobilizedBodyIndex of each u
    std::vector<int> parent;         ///< per body; Simbody numbers a parent before its children
    std::vector<int> firstU, numU;   ///< per body: its u are firstU .. firstU + numU - 1
};
void calcTreeHinges(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s, TreeHinges& tree);

/// The tree's mass matrix M(q) by the composite-rigid-body algorithm, with every spatial quantity
/// about the ground origin in G (so composite inertias add without shifts): M_jk = S_j^T Ic_b S_k
/// for mobility j of body b and k of b or an ancestor. O(n d) for depth d, where Simbody's calcM
/// makes n O(n) passes. Rows and columns in the State's u order.
void calcMassMatrix(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s, const TreeHinges& tree,
                    Eigen::MatrixXd& M);

/// K = sum J_S^T Gamma_S J_S + diag(d) of `damping` (nu x nu, symmetric positive semi-definite).
/// Each body's station blocks are summed into one 6x6 block on the body's spatial velocity about
/// the ground origin (the same J^T Gamma J, since v_S = v_O + w x p_GS), then spread over the
/// mobilities of the body and its ancestors.
void calcDampingMatrix(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s, const TreeHinges& tree,
                       const VelocityDamping& damping, Eigen::MatrixXd& K);

/// Solves (M + h K) du = M dv for du, the linearly implicit velocity change of a step h from the
/// explicit one dv = h udot0 (udot0 from the full model, constraints included):
///   du = dv - (M + h K)^-1 h K dv,
/// by a dense Cholesky factorization of M + h K (n = 31 here: microseconds).
/// The constraints are not in M + h K: the caller projects u1 onto them afterwards, as after any
/// step. Needs Stage::Position.
class ImplicitDampingSolver {
public:
    void apply(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s, double h,
               const VelocityDamping& damping, SimTK::Vector& dv);

private:
    TreeHinges m_tree;
    Eigen::MatrixXd m_M, m_K;
    Eigen::LLT<Eigen::MatrixXd> m_llt;
};

}  // namespace exoguard::model
