// armcap against DART on URDF robots: DART reads the same URDF file with its own parser
// (dart::utils::DartLoader) and computes inverse dynamics, the mass matrix and the tip's pose
// by its own algorithms. Joints off the chain are held at 0 in both (their velocities and
// accelerations zero), so the rows of the chain's joints must agree.
//
//   armcap-dart-check URDF TIP [PAYLOAD_KG]   exit 0 when everything agrees to 1e-9
//
// A payload (a point mass with a small inertia, 3 cm along the tip's x axis) is welded to the
// tip in DART through its API and given to armcap as a Payload.

// Only the headers needed: Debian's dart/dart.hpp includes an IkFast header the package lacks.
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/DegreeOfFreedom.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/dynamics/WeldJoint.hpp>
#include <dart/utils/urdf/DartLoader.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <regex>
#include <sstream>

#include "../engine_agreement.hpp"
#include "armcap/armcap.hpp"

namespace {

using armcap::engine_check::file_text;
using armcap::engine_check::kStates;
using armcap::engine_check::kTolerance;
using armcap::engine_check::relative;
using armcap::engine_check::without_geometry;

struct Worst {
  double torque = 0.0, mass_matrix = 0.0, pose = 0.0;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: armcap-dart-check URDF TIP [PAYLOAD_KG]\n";
    return 2;
  }
  const std::string file = argv[1], tip = argv[2];
  const double payload_mass = argc > 3 ? std::stod(argv[3]) : 0.0;
  try {
    const armcap::Robot robot = armcap::load_robot(file, nullptr, nullptr, {tip, "", {}});
    const armcap::DynamicsModel model(robot);
    armcap::DynamicsData data;
    const int n = robot.dof();

    // Links without <inertial> are massless in URDF; DART's default would be 1 kg and 1 kg·m².
    // DART refuses a zero moment of inertia (it keeps the unit one), so 1e-20 kg·m² stands for
    // none: far below the agreement's tolerance.
    const dart::dynamics::Inertia nothing(0.0, Eigen::Vector3d::Zero(),
                                          1e-20 * Eigen::Matrix3d::Identity());
    dart::utils::DartLoader::Options options(nullptr, dart::utils::DartLoader::RootJointType::FIXED,
                                             nothing);
    dart::utils::DartLoader loader(options);
    const dart::dynamics::SkeletonPtr skeleton = loader.parseSkeletonString(
        without_geometry(file_text(file)), std::filesystem::absolute(file).string());
    if (!skeleton) {
      std::cerr << "DART could not read " << file << '\n';
      return 2;
    }
    // DART 6.12 takes only the mass from that default and leaves its unit moment on links
    // without <inertial>.
    for (std::size_t b = 0; b < skeleton->getNumBodyNodes(); ++b) {
      dart::dynamics::BodyNode* body = skeleton->getBodyNode(b);
      if (body->getMass() == 0.0 && body->getInertia().getMoment().isIdentity(0.0))
        body->setInertia(nothing);
    }
    skeleton->setGravity(Eigen::Vector3d(0, 0, -9.81));
    std::vector<std::size_t> dofs;
    for (int i = 0; i < n; ++i)
      dofs.push_back(skeleton->getDof(robot.joint(i).name)->getIndexInSkeleton());
    dart::dynamics::BodyNode* tip_node = skeleton->getBodyNode(tip);

    armcap::Payload payload;
    payload.mass = payload_mass;
    payload.com = Eigen::Vector3d(0.03, 0.0, 0.0);
    payload.inertia = Eigen::Vector3d(2e-5, 3e-5, 4e-5).asDiagonal();
    if (payload_mass > 0.0) {
      auto [joint, body] =
          skeleton->createJointAndBodyNodePair<dart::dynamics::WeldJoint>(tip_node);
      Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
      at.translation() = payload.com;
      joint->setTransformFromParentBodyNode(at);
      body->setInertia(
          dart::dynamics::Inertia(payload.mass, Eigen::Vector3d::Zero(), payload.inertia));
    }

    // What both read from the file for each chain joint: limits, damping, friction, effort.
    double worst_parameter = 0.0;
    for (int i = 0; i < n; ++i) {
      const dart::dynamics::DegreeOfFreedom* dof =
          skeleton->getDof(dofs[static_cast<std::size_t>(i)]);
      const armcap::JointDescription& j = robot.joint(i);
      const auto differ = [&](double ours, double theirs) {
        worst_parameter = std::max(worst_parameter, relative(ours, theirs));
      };
      differ(j.friction.viscous, dof->getDampingCoefficient());
      differ(j.friction.coulomb, dof->getCoulombFriction());
      if (!j.limits.continuous) {
        differ(j.limits.lower, dof->getPositionLowerLimit());
        differ(j.limits.upper, dof->getPositionUpperLimit());
      }
      if (j.limits.velocity) differ(*j.limits.velocity, dof->getVelocityUpperLimit());
      if (j.effort_limit) differ(*j.effort_limit, dof->getForceUpperLimit());
    }

    std::mt19937_64 rng(20261216);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    Worst worst;
    for (int s = 0; s < kStates; ++s) {
      armcap::JointVector q(n), qd(n), qdd(n);
      for (int i = 0; i < n; ++i) {
        const auto& l = robot.joint(i).limits;
        q(i) = l.lower + (l.upper - l.lower) * 0.5 * (1.0 + unit(rng));
        qd(i) = 2.0 * unit(rng);
        qdd(i) = 5.0 * unit(rng);
      }
      skeleton->resetPositions();
      skeleton->resetVelocities();
      skeleton->resetAccelerations();
      for (int i = 0; i < n; ++i) {
        const std::size_t k = dofs[static_cast<std::size_t>(i)];
        skeleton->setPosition(k, q(i));
        skeleton->setVelocity(k, qd(i));
        skeleton->setAcceleration(k, qdd(i));
      }
      // Rigid-body terms only: DART's damping in inverse dynamics is implicit (c·(q̇ + h·q̈) for
      // its time step h) and its Coulomb friction lives in the constraint solver; the
      // coefficients themselves are compared below.
      skeleton->computeInverseDynamics(false, false, false);
      armcap::DynamicsTerms terms;
      terms.friction = false;
      const armcap::JointVector tau =
          armcap::rnea(model, data, q, qd, qdd, payload_mass > 0.0 ? &payload : nullptr, terms);
      armcap::JointMatrix M(n, n);
      armcap::crba(model, data, q, M, payload_mass > 0.0 ? &payload : nullptr, terms);
      const Eigen::MatrixXd& Md = skeleton->getMassMatrix();

      for (int i = 0; i < n; ++i) {
        const std::size_t ki = dofs[static_cast<std::size_t>(i)];
        worst.torque = std::max(worst.torque, relative(tau(i), skeleton->getForce(ki)));
        for (int j = 0; j < n; ++j)
          worst.mass_matrix = std::max(
              worst.mass_matrix,
              std::abs(M(i, j) - Md(static_cast<Eigen::Index>(ki),
                                    static_cast<Eigen::Index>(dofs[static_cast<std::size_t>(j)]))));
      }
      const Eigen::Isometry3d ours = armcap::fkine(robot, q);
      const Eigen::Isometry3d theirs = tip_node->getWorldTransform();
      worst.pose = std::max(worst.pose, (ours.matrix() - theirs.matrix()).cwiseAbs().maxCoeff());
    }
    const bool ok = worst.torque < kTolerance && worst.mass_matrix < kTolerance &&
                    worst.pose < kTolerance && worst_parameter < kTolerance;
    std::cout << file << " (tip " << tip << ", payload " << payload_mass << " kg), " << kStates
              << " random states: largest difference from DART: torque " << worst.torque
              << " (relative), mass matrix " << worst.mass_matrix << ", tip pose " << worst.pose
              << ", joint parameters " << worst_parameter << (ok ? " — agree" : " — DISAGREE")
              << '\n';
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  }
}
