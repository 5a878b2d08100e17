// MJCF files: made ready for MuJoCo without their asset files (mjcf_text.hpp), compiled from
// memory by MuJoCo, and the compiled bodies and joints put in urdfdom's tree form for the chain
// builder that URDF files use (tree_chain.hpp).

#include "armcap/io/mjcf_file.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <set>

#include "armcap/core/error.hpp"
#include "armcap/core/number_text.hpp"
#include "io/mjcf_numbers.hpp"
#include "io/mjcf_text.hpp"
#include "io/tree_chain.hpp"

namespace armcap {

namespace {

// MuJoCo reports through two process-wide handlers; by default a warning is printed and
// appended to MUJOCO_LOG.TXT in the working folder, and an error ends the process. While a file
// is compiled, the handlers keep warnings and turn errors into exceptions instead, one compile
// at a time.
class MujocoHandlers {
 public:
  MujocoHandlers() : error_(mju_user_error), warning_(mju_user_warning) {
    kept_ = &kept;
    mju_user_error = [](const char* message) {
      throw InputError("", "", std::string("MuJoCo: ") + message);
    };
    mju_user_warning = [](const char* message) {
      if (kept_) kept_->push_back(message);
    };
  }
  ~MujocoHandlers() {
    mju_user_error = error_;
    mju_user_warning = warning_;
    kept_ = nullptr;
  }
  MujocoHandlers(const MujocoHandlers&) = delete;
  MujocoHandlers& operator=(const MujocoHandlers&) = delete;

  std::vector<std::string> kept;  // the warnings, in order

 private:
  static inline std::vector<std::string>* kept_ = nullptr;
  void (*error_)(const char*);
  void (*warning_)(const char*);
};

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
using CompiledModel = std::unique_ptr<mjModel, ModelDeleter>;

// MuJoCo's message on one line: it ends its parts with blank lines.
std::string one_line(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  std::string out;
  for (const char c : text)
    if (!(c == ' ' && (out.empty() || out.back() == ' '))) out += c;
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

std::string replaced_all(std::string text, const std::string& token, const std::string& by) {
  for (std::size_t at = text.find(token); at != std::string::npos; at = text.find(token, at))
    text.replace(at, token.size(), by), at += by.size();
  return text;
}

// The sources compiled from MuJoCo's virtual file system, every replaced mesh a tetrahedron of
// edge `edge` (m); nothing is read from disk.
CompiledModel compiled(const std::string& path, const detail::MjcfSources& sources, double edge,
                       std::vector<std::string>* warnings) {
  const auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  struct Release {
    mjVFS* vfs;
    ~Release() { mj_deleteVFS(vfs); }
  } release{vfs.get()};
  const std::string edge_text = fixed(edge, 3);
  for (const detail::MjcfSource& file : sources.files) {
    const std::string text = replaced_all(file.text, detail::kMeshEdgeToken, edge_text);
    if (file.vfs_name.size() >= mjMAXVFSNAME)
      throw InputError(file.path, "", "a file name longer than MuJoCo takes");
    if (mj_makeEmptyFileVFS(vfs.get(), file.vfs_name.c_str(), static_cast<int>(text.size())) != 0)
      throw InputError(file.path, "", "MuJoCo's virtual file system refused it");
    const int slot = mj_findFileVFS(vfs.get(), file.vfs_name.c_str());
    std::memcpy(vfs->filedata[slot], text.data(), text.size());
  }
  char error[1024] = "";
  static std::mutex one_at_a_time;  // MuJoCo's handlers are the process's
  const std::lock_guard<std::mutex> lock(one_at_a_time);
  MujocoHandlers handlers;
  mjModel* m = nullptr;
  try {
    m = mj_loadXML(sources.files.front().vfs_name.c_str(), vfs.get(), error, sizeof error);
  } catch (const InputError& e) {
    throw InputError(path, "", e.message());
  }
  if (warnings) {
    if (m && error[0]) handlers.kept.push_back(error);  // a model with a warning
    for (const std::string& w : handlers.kept)
      warnings->push_back(path + ": MuJoCo: " + one_line(w));
  }
  if (!m) {
    std::string why = one_line(error);
    if (sources.files.size() > 1 && why.find(", line 0") != std::string::npos)
      why += " (MuJoCo 2.2 gives no line inside an included file)";
    throw InputError(path, "", "MuJoCo does not compile it: " + why);
  }
  return CompiledModel(m);
}

template <class Names>
std::string comma_list(const Names& names) {
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  return list;
}

std::string name_of(const mjModel& m, mjtObj type, int id, const char* unnamed) {
  const char* name = mj_id2name(&m, type, id);
  return name && *name ? name : unnamed + std::to_string(id);
}

Eigen::Isometry3d frame_of(const mjtNum* pos, const mjtNum* quat) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  if (!(quat[1] == 0.0 && quat[2] == 0.0 && quat[3] == 0.0))
    t.linear() =
        Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]).normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(pos[0], pos[1], pos[2]);
  return t;
}

urdf::Pose urdf_pose(const Eigen::Isometry3d& t) {
  urdf::Pose p;
  p.position = urdf::Vector3(t.translation().x(), t.translation().y(), t.translation().z());
  if (!t.linear().isIdentity(0.0)) {
    const Eigen::Quaterniond q(t.linear());
    p.rotation = urdf::Rotation(q.x(), q.y(), q.z(), q.w());
  }
  return p;
}

Eigen::Isometry3d translation(const Eigen::Vector3d& v) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = v;
  return t;
}

// The compiled model as urdfdom's tree: a link per body (and one per joint before a body's last
// when a body has several), a joint per MuJoCo joint, a fixed joint where a body has none, and
// a massless link per named site so that a site can be the tip.
class MujocoTree {
 public:
  MujocoTree(const std::string& path, const mjModel& m) : m_(m) {
    tree_.name_ = m.names;  // the model's name comes first in MuJoCo's name table
    if (tree_.name_.empty()) tree_.name_ = std::filesystem::path(path).stem().string();
    link_of_body_.assign(static_cast<std::size_t>(m.nbody), "");
    joint_names_.assign(static_cast<std::size_t>(m.njnt), "");
    anchor_.assign(static_cast<std::size_t>(m.nbody), Eigen::Vector3d::Zero());
    add_link(name_of(m, mjOBJ_BODY, 0, "body"), nullptr);
    link_of_body_[0] = tree_.links_.begin()->first;
    for (int b = 1; b < m.nbody; ++b) add_body(b);
    for (int s = 0; s < m.nsite; ++s) add_site(s);
    add_mimics();
    std::map<std::string, std::string> parents;
    try {
      tree_.initTree(parents);
      tree_.initRoot(parents);
    } catch (const std::exception& e) {  // a name clash no MJCF file should be able to make
      throw InputError(path, "", std::string("its bodies do not form one tree: ") + e.what());
    }
  }

  const urdf::ModelInterface& tree() const { return tree_; }
  const std::map<std::string, std::string>& joint_kinds() const { return kinds_; }
  /// MuJoCo's joint id of each joint by its name in the tree.
  const std::map<std::string, int>& joint_ids() const { return joint_ids_; }
  /// Whether a link is one of a body's frames before its last joint (not a body of the file).
  bool is_inner_link(const std::string& link) const { return inner_links_.count(link) > 0; }

 private:
  // A name no link (or joint, MuJoCo's own joints' names included) has yet.
  std::string unique(std::string name, bool link) const {
    while (link ? tree_.links_.count(name) > 0
                : tree_.joints_.count(name) > 0 || mj_name2id(&m_, mjOBJ_JOINT, name.c_str()) >= 0)
      name += "'";
    return name;
  }

  void add_link(const std::string& name, urdf::InertialSharedPtr inertial) {
    auto l = std::make_shared<urdf::Link>();
    l->name = name;
    l->inertial = std::move(inertial);
    tree_.links_[name] = l;
  }

  urdf::JointSharedPtr add_joint(const std::string& name, const std::string& parent,
                                 const std::string& child, const Eigen::Isometry3d& origin) {
    auto j = std::make_shared<urdf::Joint>();
    j->name = name;
    j->type = urdf::Joint::FIXED;
    j->parent_link_name = parent;
    j->child_link_name = child;
    j->parent_to_joint_origin_transform = urdf_pose(origin);
    tree_.joints_[name] = j;
    return j;
  }

  // Joint j's frame follows its anchor: a body's frame after its joints is the last joint's
  // frame moved back by that joint's anchor (MuJoCo turns a body about each joint's anchor in
  // turn). A joint's reference position (qpos0, from `ref`) is turned into its origin, so that
  // armcap's joint value is MuJoCo's qpos.
  void add_body(int b) {
    const std::size_t bi = static_cast<std::size_t>(b);
    const int parent = m_.body_parentid[b];
    const std::string body = name_of(m_, mjOBJ_BODY, b, "body");
    std::string link = link_of_body_[static_cast<std::size_t>(parent)];
    Eigen::Isometry3d before = translation(-anchor_[static_cast<std::size_t>(parent)]) *
                               frame_of(m_.body_pos + 3 * b, m_.body_quat + 4 * b);
    Eigen::Vector3d anchor = Eigen::Vector3d::Zero();
    const int first = m_.body_jntadr[b], count = m_.body_jntnum[b];
    if (count == 0) {
      link_of_body_[bi] = unique(body, true);
      add_link(link_of_body_[bi], inertial(b, anchor));
      add_joint(unique(body + " fixed", false), link, link_of_body_[bi], before);
      return;
    }
    for (int j = first; j < first + count; ++j) {
      // A joint MuJoCo leaves unnamed gets a name no other joint has.
      const char* named = mj_id2name(&m_, mjOBJ_JOINT, j);
      const std::string joint =
          named && *named ? std::string(named) : unique("joint" + std::to_string(j), false);
      joint_names_[static_cast<std::size_t>(j)] = joint;
      const bool last = j == first + count - 1;
      const std::string child = unique(last ? body : body + "/" + joint, true);
      if (!last) inner_links_.insert(child);
      anchor = Eigen::Vector3d(m_.jnt_pos[3 * j], m_.jnt_pos[3 * j + 1], m_.jnt_pos[3 * j + 2]);
      const Eigen::Vector3d axis(m_.jnt_axis[3 * j], m_.jnt_axis[3 * j + 1],
                                 m_.jnt_axis[3 * j + 2]);
      Eigen::Isometry3d origin = before * translation(anchor);
      const int type = m_.jnt_type[j];
      const double ref = m_.qpos0[m_.jnt_qposadr[j]];
      if (type == mjJNT_HINGE && ref != 0.0) origin.rotate(Eigen::AngleAxisd(-ref, axis));
      if (type == mjJNT_SLIDE && ref != 0.0) origin.translate(-ref * axis);
      add_link(child, last ? inertial(b, anchor) : nullptr);
      const urdf::JointSharedPtr u = add_joint(joint, link, child, origin);
      joint_ids_[joint] = j;
      u->axis = urdf::Vector3(axis.x(), axis.y(), axis.z());
      if (type == mjJNT_HINGE || type == mjJNT_SLIDE) {
        const bool limited = m_.jnt_limited[j] != 0;
        u->type = type == mjJNT_SLIDE ? urdf::Joint::PRISMATIC
                  : limited           ? urdf::Joint::REVOLUTE
                                      : urdf::Joint::CONTINUOUS;
        // A slide without a range gets no limits, which the chain builder refuses.
        if (limited || type == mjJNT_HINGE) {
          u->limits = std::make_shared<urdf::JointLimits>();
          u->limits->lower = m_.jnt_range[2 * j];
          u->limits->upper = m_.jnt_range[2 * j + 1];
        }
        const int dof = m_.jnt_dofadr[j];
        u->dynamics = std::make_shared<urdf::JointDynamics>();
        u->dynamics->damping = m_.dof_damping[dof];
        u->dynamics->friction = m_.dof_frictionloss[dof];
      } else {
        u->type = urdf::Joint::FLOATING;
        kinds_[joint] = type == mjJNT_BALL ? "ball" : "free";
      }
      before = translation(-anchor);
      link = child;
    }
    link_of_body_[bi] = link;
    anchor_[bi] = anchor;
  }

  // Body b's inertial in the frame of its last link: MuJoCo keeps the principal moments and the
  // frame they are about (ipos, iquat).
  urdf::InertialSharedPtr inertial(int b, const Eigen::Vector3d& anchor) const {
    const double mass = m_.body_mass[b];
    const mjtNum* I = m_.body_inertia + 3 * b;
    if (mass == 0.0 && I[0] == 0.0 && I[1] == 0.0 && I[2] == 0.0) return nullptr;
    auto in = std::make_shared<urdf::Inertial>();
    in->mass = mass;
    in->ixx = I[0];
    in->iyy = I[1];
    in->izz = I[2];
    in->origin =
        urdf_pose(translation(-anchor) * frame_of(m_.body_ipos + 3 * b, m_.body_iquat + 4 * b));
    return in;
  }

  void add_site(int s) {
    const char* name = mj_id2name(&m_, mjOBJ_SITE, s);
    if (!name || !*name || tree_.links_.count(name)) return;  // a body of that name comes first
    const int b = m_.site_bodyid[s];
    add_link(name, nullptr);
    add_joint(unique(std::string(name) + " site", false),
              link_of_body_[static_cast<std::size_t>(b)], name,
              translation(-anchor_[static_cast<std::size_t>(b)]) *
                  frame_of(m_.site_pos + 3 * s, m_.site_quat + 4 * s));
  }

  // A joint equality q1 = q1₀ + c₀ + c₁·(q2 − q2₀) of degree one is a URDF mimic joint: held
  // joints off the chain follow it, and the default tip skips it (a gripper's second finger).
  // Equalities that touch the chain are refused after the chain is known (mjcf_description).
  void add_mimics() {
    for (int e = 0; e < m_.neq; ++e) {
      const mjtNum* c = m_.eq_data + mjNEQDATA * e;
      const int follower = m_.eq_obj1id[e], master = m_.eq_obj2id[e];
      if (m_.eq_type[e] != mjEQ_JOINT || !m_.eq_active[e] || master < 0 || c[2] != 0.0 ||
          c[3] != 0.0 || c[4] != 0.0)
        continue;
      const auto j = tree_.joints_.find(joint_names_[static_cast<std::size_t>(follower)]);
      if (j == tree_.joints_.end()) continue;
      j->second->mimic = std::make_shared<urdf::JointMimic>();
      j->second->mimic->joint_name = joint_names_[static_cast<std::size_t>(master)];
      j->second->mimic->multiplier = c[1];
      j->second->mimic->offset =
          m_.qpos0[m_.jnt_qposadr[follower]] + c[0] - c[1] * m_.qpos0[m_.jnt_qposadr[master]];
    }
  }

  const mjModel& m_;
  urdf::ModelInterface tree_;
  std::vector<std::string> link_of_body_;
  std::vector<Eigen::Vector3d> anchor_;
  std::set<std::string> inner_links_;
  std::map<std::string, std::string> kinds_;
  std::map<std::string, int> joint_ids_;
  std::vector<std::string> joint_names_;  // by MuJoCo's joint id
};

// The bodies whose inertia MuJoCo computed from mesh geoms, found by compiling the file twice
// with replaced meshes of different sizes: only those bodies' masses or inertias change. Bodies
// fixed to the world move with nothing and are left out.
std::vector<std::string> bodies_inertia_from_meshes(const mjModel& a, const mjModel& b) {
  std::vector<std::string> found;
  std::vector<bool> moving(static_cast<std::size_t>(a.nbody), false);
  for (int i = 1; i < a.nbody; ++i) {
    moving[static_cast<std::size_t>(i)] =
        a.body_jntnum[i] > 0 || moving[static_cast<std::size_t>(a.body_parentid[i])];
    const bool changed =
        a.body_mass[i] != b.body_mass[i] ||
        !std::equal(a.body_inertia + 3 * i, a.body_inertia + 3 * i + 3, b.body_inertia + 3 * i) ||
        !std::equal(a.body_ipos + 3 * i, a.body_ipos + 3 * i + 3, b.body_ipos + 3 * i);
    if (changed && moving[static_cast<std::size_t>(i)])
      found.push_back(name_of(a, mjOBJ_BODY, i, "body"));
  }
  return found;
}

// The effort limit of each joint from the actuators that drive it through a joint transmission:
// |gear| times the smaller end of the force range, or for a motor (fixed gain, no bias) without
// one |gear·gain| times the smaller end of the control range; several actuators add up.
std::vector<std::optional<std::pair<double, std::string>>> actuator_limits(const mjModel& m) {
  std::vector<std::optional<std::pair<double, std::string>>> out(static_cast<std::size_t>(m.njnt));
  for (int u = 0; u < m.nu; ++u) {
    if (m.actuator_trntype[u] != mjTRN_JOINT && m.actuator_trntype[u] != mjTRN_JOINTINPARENT)
      continue;
    const mjtNum gear = std::abs(m.actuator_gear[6 * u]);
    const mjtNum* force = m.actuator_forcerange + 2 * u;
    const mjtNum* ctrl = m.actuator_ctrlrange + 2 * u;
    std::optional<std::pair<double, std::string>> limit;
    if (m.actuator_forcelimited[u])
      limit = {gear * std::min(std::abs(force[0]), std::abs(force[1])), "mjcf forcerange"};
    else if (m.actuator_ctrllimited[u] && m.actuator_gaintype[u] == mjGAIN_FIXED &&
             m.actuator_biastype[u] == mjBIAS_NONE)
      limit = {gear * std::abs(m.actuator_gainprm[mjNGAIN * u]) *
                   std::min(std::abs(ctrl[0]), std::abs(ctrl[1])),
               "mjcf ctrlrange"};
    if (!limit) continue;
    auto& joint = out[static_cast<std::size_t>(m.actuator_trnid[2 * u])];
    joint = joint ? std::pair{joint->first + limit->first, joint->second} : *limit;
  }
  return out;
}

// What couples the chain's joints beyond the tree: equality constraints on them or on bodies
// they move, and tendons through them that act (limited, sprung, damped, driven or
// constrained). `chain` holds MuJoCo's ids of the chain's joints.
void check_couplings(const std::string& path, const mjModel& m, const std::set<int>& chain,
                     std::vector<std::string>* warnings) {
  std::vector<bool> moved(static_cast<std::size_t>(m.nbody), false);
  for (int b = 1; b < m.nbody; ++b) {
    bool own = false;
    for (int j = m.body_jntadr[b]; j < m.body_jntadr[b] + m.body_jntnum[b]; ++j)
      own = own || chain.count(j) > 0;
    moved[static_cast<std::size_t>(b)] = own || moved[static_cast<std::size_t>(m.body_parentid[b])];
  }
  const auto moves = [&](int body) { return body > 0 && moved[static_cast<std::size_t>(body)]; };
  std::set<int> acting_tendons;
  for (int e = 0; e < m.neq; ++e) {
    if (!m.eq_active[e]) continue;
    const int a = m.eq_obj1id[e], b = m.eq_obj2id[e];
    const std::string who = "equality " + name_of(m, mjOBJ_EQUALITY, e, "");
    switch (m.eq_type[e]) {
      case mjEQ_JOINT:
        if (chain.count(a) || (b >= 0 && chain.count(b)))
          throw InputError(path, who,
                           "couples chain joint " +
                               name_of(m, mjOBJ_JOINT, chain.count(a) ? a : b, "joint") +
                               " to another joint; armcap's chain joints move freely");
        break;
      case mjEQ_CONNECT:
      case mjEQ_WELD:
        if (moves(a) || moves(b))
          throw InputError(path, who,
                           "closes a loop through body " +
                               name_of(m, mjOBJ_BODY, moves(a) ? a : b, "body") +
                               ", which the chain moves; armcap models serial chains");
        break;
      case mjEQ_DISTANCE:
        if (moves(m.geom_bodyid[a]) || (b >= 0 && moves(m.geom_bodyid[b])))
          throw InputError(path, who, "ties geoms the chain moves; armcap models serial chains");
        break;
      case mjEQ_TENDON:
        acting_tendons.insert(a);
        if (b >= 0) acting_tendons.insert(b);
        break;
      default:
        break;
    }
  }
  for (int u = 0; u < m.nu; ++u)
    if (m.actuator_trntype[u] == mjTRN_TENDON) acting_tendons.insert(m.actuator_trnid[2 * u]);
  for (int t = 0; t < m.ntendon; ++t) {
    const bool acts = m.tendon_limited[t] || m.tendon_stiffness[t] > 0.0 ||
                      m.tendon_damping[t] > 0.0 || acting_tendons.count(t);
    // Dry friction on a tendon only resists its motion: the arm holds and moves as armcap
    // computes it, less that friction, which is said.
    const bool rubs = m.tendon_frictionloss[t] > 0.0;
    if (!acts && !rubs) continue;
    for (int w = m.tendon_adr[t]; w < m.tendon_adr[t] + m.tendon_num[t]; ++w) {
      const int id = m.wrap_objid[w];
      const int type = m.wrap_type[w];
      const bool touches = type == mjWRAP_JOINT  ? chain.count(id) > 0
                           : type == mjWRAP_SITE ? moves(m.site_bodyid[id])
                           : type == mjWRAP_SPHERE || type == mjWRAP_CYLINDER
                               ? moves(m.geom_bodyid[id])
                               : false;  // a pulley divides the path, touching nothing
      if (touches && acts)
        throw InputError(path, "tendon " + name_of(m, mjOBJ_TENDON, t, "tendon"),
                         "acts on the chain's joints; armcap models no tendons");
      if (touches) {
        if (warnings)
          warnings->push_back(path + ": tendon " + name_of(m, mjOBJ_TENDON, t, "tendon") +
                              ": its frictionloss " + fixed(m.tendon_frictionloss[t], 4) +
                              " resists the chain's joints; armcap models no tendons, so it is "
                              "ignored");
        break;
      }
    }
  }
}

// A body's pose in MuJoCo's world with the joints above it held as armcap holds joints off the
// chain: at their `frozen` values, else at 0 (MuJoCo's qpos; ball and free joints at their
// reference). Along the bodies from the world, each turned about its joints' anchors in turn,
// as mj_kinematics does.
Eigen::Isometry3d body_in_world(const mjModel& m, int body, const UrdfChain& chain) {
  std::vector<int> path;
  for (int b = body; b > 0; b = m.body_parentid[b]) path.push_back(b);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (auto b = path.rbegin(); b != path.rend(); ++b) {
    t = t * frame_of(m.body_pos + 3 * *b, m.body_quat + 4 * *b);
    for (int j = m.body_jntadr[*b]; j < m.body_jntadr[*b] + m.body_jntnum[*b]; ++j) {
      if (m.jnt_type[j] != mjJNT_HINGE && m.jnt_type[j] != mjJNT_SLIDE) continue;
      const auto held = chain.frozen.find(name_of(m, mjOBJ_JOINT, j, "joint"));
      const double turn =
          (held == chain.frozen.end() ? 0.0 : held->second) - m.qpos0[m.jnt_qposadr[j]];
      const Eigen::Vector3d anchor(m.jnt_pos[3 * j], m.jnt_pos[3 * j + 1], m.jnt_pos[3 * j + 2]);
      const Eigen::Vector3d axis(m.jnt_axis[3 * j], m.jnt_axis[3 * j + 1], m.jnt_axis[3 * j + 2]);
      if (m.jnt_type[j] == mjJNT_SLIDE)
        t.translate(turn * axis);
      else
        t = t * translation(anchor) * Eigen::AngleAxisd(turn, axis) * translation(-anchor);
    }
  }
  return t;
}

// Where the chain's base is in MuJoCo's world: armcap's frames are then MuJoCo's.
PoseDescription base_in_world(const mjModel& m, const UrdfChain& chain) {
  if (chain.base.empty()) return {};
  if (const int b = mj_name2id(&m, mjOBJ_BODY, chain.base.c_str()); b >= 0)
    return transform_pose(body_in_world(m, b, chain));
  const int s = mj_name2id(&m, mjOBJ_SITE, chain.base.c_str());
  return transform_pose(body_in_world(m, m.site_bodyid[s], chain) *
                        frame_of(m.site_pos + 3 * s, m.site_quat + 4 * s));
}

std::string count_text(int n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// What armcap left out of the file, for validate.
std::string unread_note(const detail::MjcfSources& s) {
  std::vector<std::string> parts;
  if (s.mesh_files) parts.push_back(count_text(s.mesh_files, "mesh file", "mesh files"));
  if (s.texture_files) parts.push_back(count_text(s.texture_files, "texture", "textures"));
  if (s.height_field_files)
    parts.push_back(count_text(s.height_field_files, "height field", "height fields"));
  if (s.skins) parts.push_back(count_text(s.skins, "skin", "skins"));
  if (parts.empty()) return "";
  return "not read: " + comma_list(parts) +
         " (shapes and pictures; the bodies' inertias are the file's own or its primitive geoms')";
}

}  // namespace

bool is_mjcf_text(const std::string& text) {
  return detail::has_mujoco_root(text);
}

std::optional<std::string> mjcf_armcap_overlay(const std::string& text) {
  for (std::size_t at = text.find("<!--"); at != std::string::npos; at = text.find("<!--", at)) {
    const std::size_t end = text.find("-->", at + 4);
    if (end == std::string::npos) return std::nullopt;
    const std::size_t words = text.find_first_not_of(" \t\r\n", at + 4);
    if (words < end && text.compare(words, std::strlen(kMjcfOverlayMark), kMjcfOverlayMark) == 0) {
      const std::size_t json = text.find('{', words);
      return json < end ? text.substr(json, end - json) : std::string();
    }
    at = end + 3;
  }
  return std::nullopt;
}

bool is_xml_path(const std::string& path) {
  return std::filesystem::path(path).extension() == ".xml";
}

RobotDescription mjcf_description(const std::string& path, const std::string& text,
                                  const UrdfChain& chain, std::vector<std::string>* warnings) {
  const detail::MjcfSources sources = detail::mjcf_sources(path, text);
  const CompiledModel model = compiled(path, sources, 0.01, warnings);
  const mjModel& m = *model;
  detail::check_mjcf_numbers(path, sources, m);
  if (sources.mesh_files > 0) {
    const std::vector<std::string> from_meshes =
        bodies_inertia_from_meshes(m, *compiled(path, sources, 0.02, nullptr));
    if (!from_meshes.empty())
      throw InputError(path, "body " + from_meshes.front(),
                       "MuJoCo would compute the inertia of " + comma_list(from_meshes) +
                           " from mesh files, which armcap does not read; give each an "
                           "<inertial> (mass, pos and diaginertia or fullinertia)");
  }
  const MujocoTree tree(path, m);
  if (tree.is_inner_link(chain.base))
    throw InputError(path, "base",
                     quoted_value(chain.base) +
                         " is a joint's frame inside a body; the base is a "
                         "body or a site");
  detail::TreeFormat format;
  format.name = "MJCF";
  format.link = "body";
  format.no_limit = "is a slide joint without a range; give it limited=\"true\" range=\"...\"";
  format.warn_zero_effort = false;
  format.joint_kinds = tree.joint_kinds();
  RobotDescription d = detail::tree_chain(path, tree.tree(), chain, format, warnings);

  const auto limits = actuator_limits(m);
  std::set<int> chain_ids;
  for (JointDescription& j : d.joints) {
    const int id = tree.joint_ids().at(j.name);
    chain_ids.insert(id);
    j.armature = m.dof_armature[m.jnt_dofadr[id]];
    if (const auto& l = limits[static_cast<std::size_t>(id)]) {
      j.effort_limit = l->first;
      j.effort_source = l->second;
    }
    if (m.jnt_stiffness[id] > 0.0 && warnings)
      warnings->push_back(path + ": joint " + j.name + ": stiffness " +
                          fixed(m.jnt_stiffness[id], 4) +
                          (j.type == JointType::Revolute ? " N·m/rad" : " N/m") +
                          " is a spring armcap does not model; ignored");
  }
  check_couplings(path, m, chain_ids, warnings);
  d.gravity = (m.opt.disableflags & mjDSBL_GRAVITY)
                  ? Eigen::Vector3d::Zero()
                  : Eigen::Vector3d(m.opt.gravity[0], m.opt.gravity[1], m.opt.gravity[2]);
  d.base = base_in_world(m, chain);
  if (const std::string note = unread_note(sources); !note.empty()) d.notes.push_back(note);
  if (sources.autolimits)
    d.notes.push_back("a joint's range limits it (autolimits, MuJoCo's default since 2.3)");
  if (!sources.dropped.empty())
    d.notes.push_back("ignored, newer than MuJoCo 2.2 and not read by armcap: " +
                      comma_list(sources.dropped));
  return d;
}

}  // namespace armcap
