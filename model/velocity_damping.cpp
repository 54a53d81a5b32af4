#include "model/velocity_damping.h"

#include <stdexcept>

namespace exoguard::model {

namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

Eigen::Matrix3d cross(const SimTK::Vec3& p) {
    Eigen::Matrix3d c;
    c << 0, -p[2], p[1], p[2], 0, -p[0], -p[1], p[0], 0;
    return c;
}

// Spatial inertia (angular first) about the ground origin, in G, of a body whose COM is at c (G)
// with central inertia Ic (G): [[Ic - m [c]x[c]x, m [c]x], [-m [c]x, m 1]].
Mat6 inertiaAboutOrigin(double m, const SimTK::Vec3& c, const SimTK::Mat33& Ic_G) {
    const Eigen::Matrix3d cx = cross(c);
    Eigen::Matrix3d I;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) I(i, j) = Ic_G(i, j);
    Mat6 out;
    out.topLeftCorner<3, 3>() = I - m * cx * cx;
    out.topRightCorner<3, 3>() = m * cx;
    out.bottomLeftCorner<3, 3>() = -m * cx;
    out.bottomRightCorner<3, 3>() = m * Eigen::Matrix3d::Identity();
    return out;
}

// A mobility's hinge column (w, v at the body origin p, in G) moved to the ground origin.
Vec6 aboutOrigin(const SimTK::SpatialVec& H, const SimTK::Vec3& p) {
    const SimTK::Vec3 w = H[0], v = H[1] - w % p;  // v_O = v_p + w x (O - p)
    Vec6 out;
    out << w[0], w[1], w[2], v[0], v[1], v[2];
    return out;
}

}  // namespace

void calcTreeHinges(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s, TreeHinges& tree) {
    const int nu = s.getNU(), nb = matter.getNumBodies();
    tree.S.resize(6, nu);
    tree.bodyOfU.assign(nu, 0);
    tree.parent.assign(nb, 0);
    tree.firstU.assign(nb, 0);
    tree.numU.assign(nb, 0);
    for (SimTK::MobilizedBodyIndex b(1); b < nb; ++b) {
        const SimTK::MobilizedBody& mb = matter.getMobilizedBody(b);
        tree.parent[b] = mb.getParentMobilizedBody().getMobilizedBodyIndex();
        if (tree.parent[b] >= b) throw std::logic_error("calcTreeHinges: a parent body numbered after its child");
        const int nub = mb.getNumU(s), u0 = mb.getFirstUIndex(s);
        tree.firstU[b] = u0;
        tree.numU[b] = nub;
        const SimTK::Vec3& p = mb.getBodyOriginLocation(s);
        for (int j = 0; j < nub; ++j) {
            tree.S.col(u0 + j) = aboutOrigin(mb.getHCol(s, SimTK::MobilizerUIndex(j)), p);
            tree.bodyOfU[u0 + j] = b;
        }
    }
}

void calcMassMatrix(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s, const TreeHinges& tree,
                    Eigen::MatrixXd& M) {
    const int nu = s.getNU(), nb = matter.getNumBodies();
    // Composite inertias, children first: Simbody numbers a parent before its children.
    std::vector<Mat6> Ic(nb, Mat6::Zero());
    for (SimTK::MobilizedBodyIndex b(1); b < nb; ++b) {
        const SimTK::MobilizedBody& mb = matter.getMobilizedBody(b);
        const SimTK::MassProperties& mp = mb.getBodyMassProperties(s);
        const SimTK::Rotation& R_GB = mb.getBodyRotation(s);
        const SimTK::Vec3 c_G = mb.getBodyOriginLocation(s) + R_GB * mp.getMassCenter();
        const SimTK::Mat33 Ic_G = R_GB * mp.calcCentralInertia().toMat33() * ~R_GB;
        Ic[b] = inertiaAboutOrigin(mp.getMass(), c_G, Ic_G);
    }
    for (int b = nb - 1; b >= 1; --b)
        if (tree.parent[b] > 0) Ic[tree.parent[b]] += Ic[b];
    M.setZero(nu, nu);
    for (int j = 0; j < nu; ++j) {
        const Vec6 F = Ic[tree.bodyOfU[j]] * tree.S.col(j);
        // j's own body's mobilities, then every ancestor's: the u of a body are contiguous.
        for (int a = tree.bodyOfU[j]; a > 0; a = tree.parent[a])
            for (int k = tree.firstU[a]; k < tree.firstU[a] + tree.numU[a]; ++k) {
                const double mjk = tree.S.col(k).dot(F);
                M(j, k) = mjk;
                M(k, j) = mjk;
            }
    }
}

void calcDampingMatrix(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s, const TreeHinges& tree,
                       const VelocityDamping& damping, Eigen::MatrixXd& K) {
    const int nu = s.getNU();
    std::vector<SimTK::MobilizedBodyIndex> bodies;
    std::vector<Mat6, Eigen::aligned_allocator<Mat6>> gammaO;
    K.setZero(nu, nu);
    // Stations: each body's blocks on its spatial velocity about the ground origin, summed
    // (v_S = v_O + w x p_GS = v_O - [p_GS]x w), then K += S_chain^T Gamma_O S_chain over the
    // body's and its ancestors' mobilities.
    for (const auto& st : damping.stations) {
        std::size_t b = 0;
        while (b < bodies.size() && bodies[b] != st.body) ++b;
        if (b == bodies.size()) {
            bodies.push_back(st.body);
            gammaO.push_back(Mat6::Zero());
        }
        const SimTK::Vec3 p_GS = matter.getMobilizedBody(st.body).findStationLocationInGround(s, st.p_BS);
        Eigen::Matrix<double, 3, 6> T;
        T.leftCols<3>() = -cross(p_GS);
        T.rightCols<3>() = Eigen::Matrix3d::Identity();
        gammaO[b].noalias() += T.transpose() * st.Gamma * T;
    }
    std::vector<int> chain;
    for (std::size_t b = 0; b < bodies.size(); ++b) {
        chain.clear();
        for (int a = bodies[b]; a > 0; a = tree.parent[a])
            for (int k = tree.firstU[a]; k < tree.firstU[a] + tree.numU[a]; ++k) chain.push_back(k);
        Eigen::Matrix<double, 6, Eigen::Dynamic> Sc(6, chain.size());
        for (std::size_t c = 0; c < chain.size(); ++c) Sc.col(c) = tree.S.col(chain[c]);
        const Eigen::MatrixXd Kc = Sc.transpose() * gammaO[b] * Sc;
        for (std::size_t i = 0; i < chain.size(); ++i)
            for (std::size_t j = 0; j < chain.size(); ++j) K(chain[i], chain[j]) += Kc(i, j);
    }
    for (const auto& m : damping.mobilities) K(m.u_index, m.u_index) += m.d;
}

void ImplicitDampingSolver::apply(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s, double h,
                                  const VelocityDamping& damping, SimTK::Vector& dv) {
    if (damping.empty()) return;
    const int nu = s.getNU();
    calcTreeHinges(matter, s, m_tree);  // once, for both matrices
    calcMassMatrix(matter, s, m_tree, m_M);
    calcDampingMatrix(matter, s, m_tree, damping, m_K);
    Eigen::VectorXd y(nu);
    for (int c = 0; c < nu; ++c) y[c] = dv[c];
    m_M.noalias() += h * m_K;  // M + h K, symmetric positive definite
    m_llt.compute(m_M);
    if (m_llt.info() != Eigen::Success) throw std::runtime_error("ImplicitDampingSolver: M + h K is not positive definite");
    const Eigen::VectorXd corr = m_llt.solve(h * (m_K * y));
    for (int c = 0; c < nu; ++c) dv[c] -= corr[c];
}

}  // namespace exoguard::model
