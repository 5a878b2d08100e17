// armcap against MuJoCo on MJCF and URDF robots: MuJoCo compiles the same file by itself and
// computes the bodies' poses (mj_kinematics), the rigid-body inverse dynamics (mj_rne, after
// mj_comPos and mj_comVel) and the joint-space inertia with the armature (mj_crb) by its own
// algorithms. Joints off the chain are held at 0 in both (their velocities and accelerations
// zero), so the chain's rows must agree.
//
//   armcap-mujoco-check FILE TIP   exit 0 when everything agrees to 1e-9
//
// mj_rne is the like-for-like call: mj_inverse would also subtract the passive forces (damping,
// springs) and add joint-limit constraint forces. The armature's torque is dof_armature·q̈ in
// MuJoCo (its mass matrix carries it, mj_rne does not), compared with armcap's separately.
//
// MuJoCo reads the file as it is, except for what it cannot read without armcap's help, done
// here by text: the mesh assets and the geoms that use them are removed (the bodies that move
// must then have <inertial>s, which the compared files do), and the attributes of MuJoCo
// releases after 2.2 that armcap also ignores (a position servo's dampratio, kv and inheritrange,
// a camera's resolution, the implicitfast integrator) are dropped, with autolimits on as those
// releases have it. A URDF loses its <visual> and <collision> elements and gets MuJoCo's
// compiler extension keeping fixed links as bodies.

#include <mujoco/mujoco.h>

#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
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

std::string for_mujoco(const std::string& file) {
  std::string text = file_text(file);
  if (text.find("<robot") != std::string::npos && text.find("<mujoco") == std::string::npos) {
    return std::regex_replace(
        without_geometry(text), std::regex(R"((<robot[^>]*>))"),
        "$1<mujoco><compiler fusestatic=\"false\" discardvisual=\"false\"/></mujoco>");
  }
  text = std::regex_replace(text, std::regex(R"(<mesh\s[^>]*file=[^>]*/>)"), "");
  text = std::regex_replace(text, std::regex(R"(<geom\s[^>]*mesh=[^>]*/>)"), "");
  text = std::regex_replace(text, std::regex(R"(\s(dampratio|inheritrange|kv|resolution)="[^"]*")"),
                            "");
  text = std::regex_replace(text, std::regex(R"(\sintegrator="implicitfast")"), "");
  if (text.find("autolimits") == std::string::npos)
    text = std::regex_replace(text, std::regex(R"((<mujoco[^>]*>))"),
                              "$1<compiler autolimits=\"true\"/>");
  return text;
}

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

std::unique_ptr<mjModel, ModelDeleter> mujoco_model(const std::string& file) {
  const std::string text = for_mujoco(file);
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const std::string name = "model.xml";
  mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(text.size()));
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name.c_str())], text.data(), text.size());
  char error[1024] = "";
  mjModel* m = mj_loadXML(name.c_str(), vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!m) throw std::runtime_error("MuJoCo could not read " + file + ": " + error);
  return std::unique_ptr<mjModel, ModelDeleter>(m);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: armcap-mujoco-check FILE TIP\n";
    return 2;
  }
  const std::string file = argv[1], tip = argv[2];
  try {
    const armcap::Robot robot = armcap::load_robot(file, nullptr, nullptr, {tip, "", {}});
    const armcap::DynamicsModel model(robot);
    armcap::DynamicsData data;
    const int n = robot.dof();
    const auto m = mujoco_model(file);
    const std::unique_ptr<mjData, DataDeleter> d(mj_makeData(m.get()));

    std::vector<int> dof(static_cast<std::size_t>(n)), qpos(static_cast<std::size_t>(n));
    double worst_parameter = 0.0;
    const auto differ = [&](double ours, double theirs) {
      worst_parameter = std::max(worst_parameter, relative(ours, theirs));
    };
    for (int i = 0; i < n; ++i) {
      const armcap::JointDescription& j = robot.joint(i);
      const int id = mj_name2id(m.get(), mjOBJ_JOINT, j.name.c_str());
      if (id < 0) throw std::runtime_error("MuJoCo has no joint " + j.name);
      dof[static_cast<std::size_t>(i)] = m->jnt_dofadr[id];
      qpos[static_cast<std::size_t>(i)] = m->jnt_qposadr[id];
      differ(j.friction.viscous, m->dof_damping[m->jnt_dofadr[id]]);
      differ(j.friction.coulomb, m->dof_frictionloss[m->jnt_dofadr[id]]);
      differ(armcap::joint_armature(j.actuator ? &*j.actuator : nullptr, j.armature),
             m->dof_armature[m->jnt_dofadr[id]]);
      if (!j.limits.continuous) {
        differ(j.limits.lower, m->jnt_range[2 * id]);
        differ(j.limits.upper, m->jnt_range[2 * id + 1]);
      }
    }
    const int tip_body = mj_name2id(m.get(), mjOBJ_BODY, tip.c_str());
    const int tip_site = tip_body >= 0 ? -1 : mj_name2id(m.get(), mjOBJ_SITE, tip.c_str());
    if (tip_body < 0 && tip_site < 0) throw std::runtime_error("MuJoCo has no body or site " + tip);

    std::mt19937_64 rng(20261223);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    double worst_torque = 0.0, worst_armature = 0.0, worst_mass = 0.0, worst_pose = 0.0;
    std::vector<mjtNum> rne(static_cast<std::size_t>(m->nv)),
        full(static_cast<std::size_t>(m->nv * m->nv));
    for (int s = 0; s < kStates; ++s) {
      armcap::JointVector q(n), qd(n), qdd(n);
      for (int i = 0; i < n; ++i) {
        const auto& l = robot.joint(i).limits;
        q(i) = l.lower + (l.upper - l.lower) * 0.5 * (1.0 + unit(rng));
        qd(i) = 2.0 * unit(rng);
        qdd(i) = 5.0 * unit(rng);
      }
      mju_copy(d->qpos, m->qpos0, m->nq);
      for (int j = 0; j < m->njnt; ++j)
        if (m->jnt_type[j] == mjJNT_HINGE || m->jnt_type[j] == mjJNT_SLIDE)
          d->qpos[m->jnt_qposadr[j]] = 0.0;
      mju_zero(d->qvel, m->nv);
      mju_zero(d->qacc, m->nv);
      for (int i = 0; i < n; ++i) {
        const auto k = static_cast<std::size_t>(i);
        d->qpos[qpos[k]] = q(i);
        d->qvel[dof[k]] = qd(i);
        d->qacc[dof[k]] = qdd(i);
      }
      mj_kinematics(m.get(), d.get());
      mj_comPos(m.get(), d.get());
      mj_comVel(m.get(), d.get());
      mj_rne(m.get(), d.get(), 1, rne.data());
      mj_crb(m.get(), d.get());
      mj_fullM(m.get(), full.data(), d->qM);

      armcap::DynamicsTerms rigid;
      rigid.friction = false;
      rigid.rotor_inertia = false;
      const armcap::JointVector tau = armcap::rnea(model, data, q, qd, qdd, nullptr, rigid);
      armcap::DynamicsTerms with_armature = rigid;
      with_armature.rotor_inertia = true;
      const armcap::JointVector armature =
          armcap::rnea(model, data, q, qd, qdd, nullptr, with_armature) - tau;
      armcap::JointMatrix M(n, n);
      armcap::crba(model, data, q, M, nullptr, with_armature);
      for (int i = 0; i < n; ++i) {
        const int a = dof[static_cast<std::size_t>(i)];
        worst_torque = std::max(worst_torque, relative(tau(i), rne[static_cast<std::size_t>(a)]));
        worst_armature =
            std::max(worst_armature, relative(armature(i), m->dof_armature[a] * qdd(i)));
        for (int j = 0; j < n; ++j)
          worst_mass = std::max(
              worst_mass,
              std::abs(
                  M(i, j) -
                  full[static_cast<std::size_t>(a * m->nv + dof[static_cast<std::size_t>(j)])]));
      }
      const mjtNum* pos = tip_body >= 0 ? d->xpos + 3 * tip_body : d->site_xpos + 3 * tip_site;
      const mjtNum* mat = tip_body >= 0 ? d->xmat + 9 * tip_body : d->site_xmat + 9 * tip_site;
      Eigen::Matrix4d theirs = Eigen::Matrix4d::Identity();
      theirs.topLeftCorner<3, 3>() =
          Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(mat);
      theirs.topRightCorner<3, 1>() = Eigen::Vector3d(pos[0], pos[1], pos[2]);
      worst_pose =
          std::max(worst_pose, (armcap::fkine(robot, q).matrix() - theirs).cwiseAbs().maxCoeff());
    }
    const bool ok = worst_torque < kTolerance && worst_armature < kTolerance &&
                    worst_mass < kTolerance && worst_pose < kTolerance &&
                    worst_parameter < kTolerance;
    std::cout << file << " (tip " << tip << ", " << n << " joints), " << kStates
              << " random states: largest difference from MuJoCo " << mj_versionString()
              << ": torque " << worst_torque << " (relative), armature torque " << worst_armature
              << ", mass matrix " << worst_mass << ", tip pose " << worst_pose
              << ", joint parameters " << worst_parameter << (ok ? " — agree" : " — DISAGREE")
              << '\n';
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  }
}
