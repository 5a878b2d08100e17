#include "kdl_peer.hpp"

#include <stdexcept>

#include "armcap/dynamics/crba.hpp"
#include "armcap/dynamics/rnea.hpp"
#include "dynamics/detail.hpp"

#ifdef ARMCAP_HAVE_KDL
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <memory>
#endif

namespace armcap::bench {

#ifdef ARMCAP_HAVE_KDL

namespace {

KDL::Vector kdl(const Eigen::Vector3d& v) {
  return KDL::Vector(v.x(), v.y(), v.z());
}

// armcap's body frames as KDL segments: the joint sits at the fixed placement F_i (origin and
// z axis), the segment's tip is the body frame F_i · motion(q), and the inertia is given in it.
KDL::Chain to_chain(const DynamicsModel& model) {
  KDL::Chain chain;
  for (int i = 0; i < model.dof(); ++i) {
    const detail::Body& b = detail::constants(model).body(i);
    const Eigen::Vector3d axis = b.fixed_rotation.col(2);
    const KDL::Joint joint(kdl(b.fixed_translation), kdl(axis),
                           b.revolute ? KDL::Joint::RotAxis : KDL::Joint::TransAxis, 1.0, b.offset);
    Eigen::Isometry3d tip = Eigen::Isometry3d::Identity();
    tip.linear() = b.fixed_rotation;
    tip.translation() = b.fixed_translation;
    if (b.revolute)
      tip.rotate(Eigen::AngleAxisd(b.offset, Eigen::Vector3d::UnitZ()));
    else
      tip.translate(Eigen::Vector3d(0, 0, b.offset));
    const Eigen::Matrix3d R = tip.linear();
    const KDL::Frame f_tip(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2),
                                         R(2, 0), R(2, 1), R(2, 2)),
                           kdl(tip.translation()));
    const Eigen::Matrix3d& I = b.inertia;
    const KDL::RigidBodyInertia inertia(
        b.mass, kdl(b.com),
        KDL::RotationalInertia(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)));
    chain.addSegment(KDL::Segment(joint, f_tip, inertia));
  }
  return chain;
}

KDL::JntArray to_kdl(const JointVector& v) {
  KDL::JntArray a(static_cast<unsigned>(v.size()));
  for (int i = 0; i < v.size(); ++i) a(static_cast<unsigned>(i)) = v(i);
  return a;
}

}  // namespace

bool have_kdl() {
  return true;
}

Runner kdl_runner(const std::string& kernel, const Robot& robot, double* max_difference) {
  auto model = std::make_shared<DynamicsModel>(robot);
  auto chain = std::make_shared<KDL::Chain>(to_chain(*model));
  const unsigned n = static_cast<unsigned>(robot.dof());
  DynamicsData data;
  *max_difference = 0.0;
  if (kernel == "rnea") {
    const auto states = random_states(robot, 3 * kStates, kSeed);
    auto q = std::make_shared<std::vector<KDL::JntArray>>();
    for (const auto& s : states) q->push_back(to_kdl(s));
    auto solver = std::make_shared<KDL::ChainIdSolver_RNE>(*chain, kdl(robot.gravity()));
    auto tau = std::make_shared<KDL::JntArray>(n);
    auto wrenches = std::make_shared<KDL::Wrenches>(chain->getNrOfSegments(), KDL::Wrench::Zero());
    for (std::size_t k = 0; k < kStates; ++k) {
      solver->CartToJnt((*q)[3 * k], (*q)[3 * k + 1], (*q)[3 * k + 2], *wrenches, *tau);
      const JointVector ours = rnea(*model, data, states[3 * k], states[3 * k + 1],
                                    states[3 * k + 2], nullptr, kRigidBody);
      for (unsigned i = 0; i < n; ++i)
        *max_difference = std::max(*max_difference, std::abs(ours(i) - (*tau)(i)));
    }
    return [chain, q, solver, tau, wrenches](long long calls) {
      double sum = 0.0;
      for (long long c = 0; c < calls; ++c) {
        const std::size_t k = 3 * (static_cast<std::size_t>(c) % kStates);
        solver->CartToJnt((*q)[k], (*q)[k + 1], (*q)[k + 2], *wrenches, *tau);
        sum += (*tau)(0);
      }
      return sum;
    };
  }
  if (kernel == "mass_matrix") {
    const auto states = random_states(robot, kStates, kSeed);
    auto q = std::make_shared<std::vector<KDL::JntArray>>();
    for (const auto& s : states) q->push_back(to_kdl(s));
    auto solver = std::make_shared<KDL::ChainDynParam>(*chain, kdl(robot.gravity()));
    auto M = std::make_shared<KDL::JntSpaceInertiaMatrix>(n);
    JointMatrix ours;
    for (std::size_t k = 0; k < kStates; ++k) {
      solver->JntToMass((*q)[k], *M);
      crba(*model, data, states[k], ours, nullptr, kRigidBody);
      for (unsigned r = 0; r < n; ++r)
        for (unsigned c = 0; c < n; ++c)
          *max_difference = std::max(*max_difference, std::abs(ours(r, c) - (*M)(r, c)));
    }
    return [chain, q, solver, M](long long calls) {
      double sum = 0.0;
      for (long long c = 0; c < calls; ++c) {
        solver->JntToMass((*q)[static_cast<std::size_t>(c) % kStates], *M);
        sum += (*M)(0, 0);
      }
      return sum;
    };
  }
  throw std::runtime_error("--peer kdl covers the rnea and mass_matrix kernels, not \"" + kernel +
                           "\"");
}

#else

bool have_kdl() {
  return false;
}

Runner kdl_runner(const std::string&, const Robot&, double*) {
  throw std::runtime_error(
      "this armcap-bench was built without Orocos KDL (install liborocos-kdl-dev and reconfigure)");
}

#endif

}  // namespace armcap::bench
