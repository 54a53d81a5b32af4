// DART 6.12: the same human as a dart::dynamics::Skeleton built in code from the description.
// dart/dart.hpp does not compile on Debian (a removed ikfast header): specific headers only.
#include <cmath>
#include <stdexcept>

#include <dart/collision/dart/DARTCollisionDetector.hpp>
#include <dart/collision/fcl/FCLCollisionDetector.hpp>
#include <dart/constraint/BallJointConstraint.hpp>
#include <dart/constraint/ConstraintSolver.hpp>
#include <dart/constraint/WeldJointConstraint.hpp>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/BoxShape.hpp>
#include <dart/dynamics/EulerJoint.hpp>
#include <dart/dynamics/FreeJoint.hpp>
#include <dart/dynamics/Inertia.hpp>
#include <dart/dynamics/RevoluteJoint.hpp>
#include <dart/dynamics/ShapeNode.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/dynamics/SphereShape.hpp>
#include <dart/dynamics/UniversalJoint.hpp>
#include <dart/dynamics/WeldJoint.hpp>
#include <dart/simulation/World.hpp>
#include <fmt/format.h>

#include "bench/engines.h"

namespace exoguard::bench {

std::string g_dartCollisionDetector = "dart";  // set by --dart-collision

namespace {

using namespace dart;
using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;

Vector3d toEigen(const model::Vec3d& v) { return Vector3d(v[0], v[1], v[2]); }

// Rotation whose columns are the joint's axes in the parent (as HumanExoSystem's mobilizer frame).
Matrix3d axesFrame(const model::BodyDescription& b) {
    Matrix3d R = Matrix3d::Identity();
    if (b.coordinates.size() >= 2) {
        const Vector3d a1 = toEigen(b.coordinates[0].axis), a2 = toEigen(b.coordinates[1].axis);
        R.col(0) = a1;
        R.col(1) = a2;
        R.col(2) = a1.cross(a2);
    }
    return R;
}

dynamics::Inertia boxInertiaAboutCom(double mass, const Vector3d& com, const model::Vec3d& box) {
    const model::Vec3d I = model::boxInertia(mass, box);
    return dynamics::Inertia(mass, com, Vector3d(I[0], I[1], I[2]).asDiagonal());
}

class DartEngine : public Engine {
public:
    DartEngine(const BenchSetup& setup, bool withExo) : m_setup(setup), m_withExo(withExo) {
        m_world = simulation::World::create("peer_bench");
        m_world->setGravity(Vector3d(0, -9.81, 0));  // ExoGuard's ground frame: y up
        m_world->setTimeStep(setup.motion.control_interval);
        if (g_dartCollisionDetector == "dart")
            m_world->getConstraintSolver()->setCollisionDetector(collision::DARTCollisionDetector::create());
        else if (g_dartCollisionDetector == "fcl")
            m_world->getConstraintSolver()->setCollisionDetector(collision::FCLCollisionDetector::create());
        else
            throw std::invalid_argument("--dart-collision = '" + g_dartCollisionDetector + "': expected dart or fcl");
        buildGround();
        buildHuman();
        if (withExo) buildExo();
        reset();
        if (withExo) attachExo();  // the constraints keep the relative poses of the start pose
    }
    std::string name() const override { return "dart"; }

    void reset() override {
        m_world->reset();  // time 0
        Eigen::VectorXd q = Eigen::VectorXd::Zero(m_human->getNumDofs());
        Isometry3d X_GP = toIsometry(m_setup.X_GP0);
        q.head<6>() = dynamics::FreeJoint::convertToPositions(X_GP);
        for (int i = 0; i < kNumActuated; ++i) q[m_dof[i]] = m_setup.q0[i];
        m_human->setPositions(q);
        m_human->setVelocities(Eigen::VectorXd::Zero(m_human->getNumDofs()));
        m_human->clearConstraintImpulses();
        if (m_exo) {
            Eigen::VectorXd qe = Eigen::VectorXd::Zero(m_exo->getNumDofs());
            qe.head<6>() = dynamics::FreeJoint::convertToPositions(X_GP);
            m_exo->setPositions(qe);  // links at zero: the hips are at zero in the start pose
            m_exo->setVelocities(Eigen::VectorXd::Zero(m_exo->getNumDofs()));
        }
        calcTilt(upAxis(), m_pitch0, m_roll0);
        m_forces = Eigen::VectorXd::Zero(m_human->getNumDofs());
        m_ok = true;
    }

    bool step() override {
        if (!m_ok) return false;
        const Eigen::VectorXd& q = m_human->getPositions();
        Array23 qt, ut, ff{};
        calcTargets(m_setup, m_world->getTime(), qt, ut);
        const Vector3d w = m_pelvis->getAngularVelocity();
        addBalance(m_setup, upAxis(), SimTK::Vec3(w[0], w[1], w[2]), m_pitch0, m_roll0, ff);
        const auto& g = m_setup.gains;
        for (int i = 0; i < kNumActuated; ++i) {
            const int d = m_dof[i];
            // -kd u is in the joint damping (implicit); the rest of the PD is applied here.
            const double tau = g.kp[i] * (qt[i] - q[d]) + g.kd[i] * ut[i] + ff[i];
            m_forces[d] = std::clamp(tau, -g.tau_max[i], g.tau_max[i]);
        }
        m_human->setForces(m_forces);
        m_world->step();
        m_ok = m_human->getPositions().allFinite() && m_human->getVelocities().allFinite();
        return m_ok;
    }
    double pelvisHeight() const override { return m_pelvis->getWorldTransform().translation()[1]; }
    double time() const override { return m_world->getTime(); }
    double exoConstraintError() const override {
        if (!m_exo) return 0.0;
        // Weld: the frame's origin coincides with the pelvis origin; cuffs: the two cuff points.
        double e = (m_pelvis->getWorldTransform().translation() - m_exoFrame->getWorldTransform().translation()).norm();
        const Vector3d p_TCuff(0, -m_setup.exo.cuff_distance, 0);
        for (int side = 0; side < 2; ++side)
            e = std::max(e, (m_thighs[side]->getWorldTransform() * p_TCuff - m_exoLinks[side]->getWorldTransform() * p_TCuff).norm());
        return e;
    }
    std::string describe() const override {
        return fmt::format("DART 6.12 (Debian), {} collision, BoxedLcpConstraintSolver (Dantzig, PGS fallback), "
                           "semi-implicit Euler {} ms, hard joint limits (LCP), PD rate gain in the implicit joint damping{}",
                           g_dartCollisionDetector, m_setup.motion.control_interval * 1e3,
                           m_withExo ? ", exo: separate skeleton, WeldJointConstraint + 2 BallJointConstraint" : "");
    }

private:
    static Isometry3d toIsometry(const SimTK::Transform& X) {
        Isometry3d T = Isometry3d::Identity();
        for (int r = 0; r < 3; ++r) {
            for (int c = 0; c < 3; ++c) T.linear()(r, c) = X.R()[r][c];
            T.translation()[r] = X.p()[r];
        }
        return T;
    }
    SimTK::Vec3 upAxis() const {
        const Vector3d y = m_pelvis->getWorldTransform().linear().col(1);
        return SimTK::Vec3(y[0], y[1], y[2]);
    }

    void buildGround() {
        auto ground = dynamics::Skeleton::create("ground");
        auto [joint, body] = ground->createJointAndBodyNodePair<dynamics::WeldJoint>();
        (void)joint;
        auto shape = body->createShapeNodeWith<dynamics::CollisionAspect, dynamics::DynamicsAspect>(
            std::make_shared<dynamics::BoxShape>(Vector3d(20, 0.2, 20)));
        shape->setRelativeTranslation(Vector3d(0, -0.1, 0));  // top face at y = 0
        shape->getDynamicsAspect()->setFrictionCoeff(0.8);
        shape->getDynamicsAspect()->setRestitutionCoeff(0.0);
        ground->setMobile(false);
        m_world->addSkeleton(ground);
    }

    void buildHuman() {
        m_human = dynamics::Skeleton::create("kima_human");
        const auto& H = m_setup.human;
        std::vector<dynamics::BodyNode*> bodies;
        for (const auto& b : H.bodies) {
            dynamics::BodyNode* parent = b.parent == "ground" ? nullptr : bodies[H.findBody(b.parent)];
            dynamics::BodyNode::Properties bp;
            bp.mName = b.name;
            bp.mInertia = boxInertiaAboutCom(b.mass, toEigen(b.p_BCom), b.inertia_box);
            Isometry3d X_PF = Isometry3d::Identity(), X_BM = Isometry3d::Identity();
            X_PF.translation() = toEigen(b.p_PJ);
            dynamics::Joint* joint = nullptr;
            dynamics::BodyNode* body = nullptr;
            switch (b.joint) {
                case model::JointType::Free: {
                    dynamics::FreeJoint::Properties jp;
                    jp.mName = b.name + "_root";
                    std::tie(joint, body) = m_human->createJointAndBodyNodePair<dynamics::FreeJoint>(parent, jp, bp);
                    break;
                }
                case model::JointType::Gimbal: {
                    // Body-fixed x-y-z Euler angles about the columns of R_PF: the three
                    // coordinates in the order listed, as Simbody's Gimbal.
                    dynamics::EulerJoint::Properties jp;
                    jp.mName = b.name + "_joint";
                    X_PF.linear() = X_BM.linear() = axesFrame(b);
                    jp.mT_ParentBodyToJoint = X_PF;
                    jp.mT_ChildBodyToJoint = X_BM;
                    jp.mAxisOrder = dynamics::EulerJoint::AxisOrder::XYZ;
                    std::tie(joint, body) = m_human->createJointAndBodyNodePair<dynamics::EulerJoint>(parent, jp, bp);
                    break;
                }
                case model::JointType::Universal: {
                    dynamics::UniversalJoint::Properties jp;
                    jp.mName = b.name + "_joint";
                    jp.mT_ParentBodyToJoint = X_PF;
                    jp.mAxis[0] = toEigen(b.coordinates[0].axis);
                    jp.mAxis[1] = toEigen(b.coordinates[1].axis);
                    std::tie(joint, body) = m_human->createJointAndBodyNodePair<dynamics::UniversalJoint>(parent, jp, bp);
                    break;
                }
                case model::JointType::Pin: {
                    dynamics::RevoluteJoint::Properties jp;
                    jp.mName = b.name + "_joint";
                    jp.mT_ParentBodyToJoint = X_PF;
                    jp.mAxis = toEigen(b.coordinates[0].axis);
                    std::tie(joint, body) = m_human->createJointAndBodyNodePair<dynamics::RevoluteJoint>(parent, jp, bp);
                    break;
                }
                case model::JointType::Weld: {
                    dynamics::WeldJoint::Properties jp;
                    jp.mName = b.name + "_joint";
                    jp.mT_ParentBodyToJoint = X_PF;
                    std::tie(joint, body) = m_human->createJointAndBodyNodePair<dynamics::WeldJoint>(parent, jp, bp);
                    break;
                }
            }
            for (std::size_t k = 0; k < b.coordinates.size(); ++k) {
                const auto& c = b.coordinates[k];
                // The PD's rate gain joins the joint damping, which DART integrates implicitly.
                joint->setDampingCoefficient(k, c.damping + m_setup.gains.kd[m_dof.size()]);
                if (c.stiffness > 0) {
                    joint->setSpringStiffness(k, c.stiffness);
                    joint->setRestPosition(k, 0.0);
                }
                joint->setPositionLowerLimit(k, c.range_low);
                joint->setPositionUpperLimit(k, c.range_high);
                m_dof.push_back(static_cast<int>(joint->getDof(k)->getIndexInSkeleton()));
            }
            if (!b.coordinates.empty()) joint->setLimitEnforcement(true);
            bodies.push_back(body);
        }
        if (static_cast<int>(m_dof.size()) != kNumActuated)
            throw std::runtime_error(fmt::format("DART human: {} coordinates, expected {}", m_dof.size(), kNumActuated));
        for (const auto& sd : H.contact_spheres) {
            auto shape = bodies[H.findBody(sd.body)]->createShapeNodeWith<dynamics::CollisionAspect, dynamics::DynamicsAspect>(
                std::make_shared<dynamics::SphereShape>(0.03));
            shape->setRelativeTranslation(toEigen(sd.p_BS));
            shape->getDynamicsAspect()->setFrictionCoeff(0.8);
            shape->getDynamicsAspect()->setRestitutionCoeff(0.0);
        }
        m_bodies = bodies;
        m_pelvis = bodies.front();
        m_world->addSkeleton(m_human);
    }

    // The exo as a separate skeleton: a free frame (welded to the pelvis by a constraint) and two
    // links on universal joints at the hip centres (flexion, then a passive adduction), whose
    // cuff points are held to the thighs by ball-joint constraints (3 equations each; DART has no
    // point-in-plane constraint).
    void buildExo() {
        const model::ExoConfig& e = m_setup.exo;
        m_exo = dynamics::Skeleton::create("exo");
        dynamics::BodyNode::Properties fp;
        fp.mName = "exo_frame";
        fp.mInertia = boxInertiaAboutCom(e.frame_mass, toEigen(e.p_PFrameCom), e.frame_box);
        auto [fj, frame] = m_exo->createJointAndBodyNodePair<dynamics::FreeJoint>(nullptr, dynamics::FreeJoint::Properties(), fp);
        (void)fj;
        m_exoFrame = frame;
        const auto& H = m_setup.human;
        for (int side = 0; side < 2; ++side) {
            const auto& thigh = H.bodies[H.findBody(side == 0 ? "thigh_l" : "thigh_r")];
            const double lateral = side == 0 ? -1.0 : 1.0;
            dynamics::BodyNode::Properties lp;
            lp.mName = side == 0 ? "exo_link_l" : "exo_link_r";
            lp.mInertia = boxInertiaAboutCom(e.link_mass, Vector3d(0, -e.cuff_distance, lateral * e.link_lateral_offset),
                                             {0.04, 2 * e.cuff_distance, 0.04});
            dynamics::UniversalJoint::Properties jp;
            jp.mName = lp.mName + "_joint";
            jp.mT_ParentBodyToJoint.translation() = toEigen(thigh.p_PJ);
            jp.mAxis[0] = Vector3d(0, 0, 1);
            jp.mAxis[1] = Vector3d(lateral, 0, 0);
            auto [lj, link] = m_exo->createJointAndBodyNodePair<dynamics::UniversalJoint>(frame, jp, lp);
            (void)lj;
            m_exoLinks[side] = link;
            m_thighs[side] = m_bodies[H.findBody(thigh.name)];
        }
        m_world->addSkeleton(m_exo);
    }

    void attachExo() {
        auto solver = m_world->getConstraintSolver();
        solver->addConstraint(std::make_shared<constraint::WeldJointConstraint>(m_pelvis, m_exoFrame));
        for (int side = 0; side < 2; ++side) {
            const Vector3d p_GCuff = m_thighs[side]->getWorldTransform() * Vector3d(0, -m_setup.exo.cuff_distance, 0);
            solver->addConstraint(std::make_shared<constraint::BallJointConstraint>(m_exoLinks[side], m_thighs[side], p_GCuff));
        }
    }

    const BenchSetup& m_setup;
    bool m_withExo;
    simulation::WorldPtr m_world;
    dynamics::SkeletonPtr m_human, m_exo;
    std::vector<dynamics::BodyNode*> m_bodies;
    dynamics::BodyNode* m_pelvis = nullptr;
    dynamics::BodyNode* m_exoFrame = nullptr;
    std::array<dynamics::BodyNode*, 2> m_exoLinks{}, m_thighs{};
    std::vector<int> m_dof;  // skeleton DoF index of each of the 23 coordinates
    Eigen::VectorXd m_forces;
    double m_pitch0 = 0, m_roll0 = 0;
    bool m_ok = true;
};

}  // namespace

std::unique_ptr<Engine> makeDartEngine(const BenchSetup& setup, bool withExo) {
    return std::make_unique<DartEngine>(setup, withExo);
}

}  // namespace exoguard::bench
