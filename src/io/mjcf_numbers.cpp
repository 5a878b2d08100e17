#include "io/mjcf_numbers.hpp"

#include <cstdio>

#include "armcap/core/error.hpp"
#include "armcap/core/units.hpp"
#include "io/json_reader.hpp"
#include "io/value_checks.hpp"

namespace armcap::detail {

namespace {

class CompiledNumbers {
 public:
  CompiledNumbers(const std::string& path, const MjcfSources& sources, const mjModel& m)
      : path_(path), sources_(sources), m_(m) {}

  void check() {
    vector(mjOBJ_BODY, "body", 0, "gravity (option)", m_.opt.gravity,
           Dimension::LinearAcceleration);
    for (int b = 1; b < m_.nbody; ++b) body(b);
    for (int j = 0; j < m_.njnt; ++j) joint(j);
    for (int s = 0; s < m_.nsite; ++s) {
      name(mjOBJ_SITE, "site", s);
      vector(mjOBJ_SITE, "site", s, "pos", m_.site_pos + 3 * s, Dimension::Length);
    }
    for (int u = 0; u < m_.nu; ++u) actuator(u);
  }

 private:
  [[noreturn]] void fail(mjtObj type, const char* kind, int id, const std::string& what,
                         const std::string& why) const {
    const char* name = mj_id2name(&m_, type, id);
    std::string file = path_, where;
    if (name && *name) {
      const auto place = sources_.places.find(std::string(kind) + " " + name);
      if (place != sources_.places.end()) {
        file = place->second.file;
        where = place->second.where;
      } else {
        where = std::string("<") + kind + " name=" + quoted_value(name) + ">";
      }
    } else {
      where = type == mjOBJ_BODY && id == 0
                  ? "<option>"
                  : std::string("<") + kind + "> number " +
                        std::to_string(id + (type == mjOBJ_BODY ? 0 : 1)) + " (unnamed)";
    }
    throw InputError(file, where + ", " + what,
                     why +
                         " (as MuJoCo compiled it: the element's own value, its default class's "
                         "or its compiler's)");
  }

  static std::string shown(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
  }

  void value(mjtObj type, const char* kind, int id, const std::string& what, double v, Dimension d,
             Sign sign = Sign::Any) const {
    if (const std::string problem = value_problem(v, d, sign, shown(v)); !problem.empty())
      fail(type, kind, id, what, problem);
  }

  void vector(mjtObj type, const char* kind, int id, const std::string& what, const mjtNum* v,
              Dimension d, Sign sign = Sign::Any) const {
    for (int k = 0; k < 3; ++k) value(type, kind, id, what, v[k], d, sign);
  }

  void name(mjtObj type, const char* kind, int id) const {
    const char* n = mj_id2name(&m_, type, id);
    if (!n) return;
    if (const std::string problem = name_problem(n); !problem.empty())
      fail(type, kind, id, "name", problem);
  }

  void body(int b) {
    name(mjOBJ_BODY, "body", b);
    vector(mjOBJ_BODY, "body", b, "pos", m_.body_pos + 3 * b, Dimension::Length);
    value(mjOBJ_BODY, "body", b, "mass", m_.body_mass[b], Dimension::Mass, Sign::NonNegative);
    vector(mjOBJ_BODY, "body", b, "inertia", m_.body_inertia + 3 * b, Dimension::Inertia,
           Sign::NonNegative);
    vector(mjOBJ_BODY, "body", b, "center of mass (inertial pos)", m_.body_ipos + 3 * b,
           Dimension::Length);
  }

  void joint(int j) {
    name(mjOBJ_JOINT, "joint", j);
    const int type = m_.jnt_type[j];
    if (type != mjJNT_HINGE && type != mjJNT_SLIDE) return;
    const bool slide = type == mjJNT_SLIDE;
    const auto check = [&](const char* what, double v, Dimension d, Sign sign = Sign::Any) {
      value(mjOBJ_JOINT, "joint", j, what, v, d, sign);
    };
    vector(mjOBJ_JOINT, "joint", j, "pos", m_.jnt_pos + 3 * j, Dimension::Length);
    const Dimension position = slide ? Dimension::Length : Dimension::Angle;
    if (m_.jnt_limited[j]) {
      check("range", m_.jnt_range[2 * j], position);
      check("range", m_.jnt_range[2 * j + 1], position);
    }
    check("ref", m_.qpos0[m_.jnt_qposadr[j]], position);
    check("stiffness", m_.jnt_stiffness[j], Dimension::RotaryStiffness, Sign::NonNegative);
    const int dof = m_.jnt_dofadr[j];
    check("damping", m_.dof_damping[dof],
          slide ? Dimension::LinearDamping : Dimension::RotaryDamping, Sign::NonNegative);
    check("frictionloss", m_.dof_frictionloss[dof], slide ? Dimension::Force : Dimension::Torque,
          Sign::NonNegative);
    check("armature", m_.dof_armature[dof], slide ? Dimension::Mass : Dimension::Inertia,
          Sign::NonNegative);
  }

  void actuator(int u) {
    name(mjOBJ_ACTUATOR, "actuator", u);
    const auto check = [&](const char* what, double v, Dimension d) {
      value(mjOBJ_ACTUATOR, "actuator", u, what, v, d);
    };
    for (int k = 0; k < 6; ++k)
      check("gear", m_.actuator_gear[6 * u + k], Dimension::Dimensionless);
    // The force on a joint: a torque on a hinge, a force otherwise.
    const bool hinge =
        (m_.actuator_trntype[u] == mjTRN_JOINT || m_.actuator_trntype[u] == mjTRN_JOINTINPARENT) &&
        m_.jnt_type[m_.actuator_trnid[2 * u]] == mjJNT_HINGE;
    if (m_.actuator_forcelimited[u])
      for (int k = 0; k < 2; ++k)
        check("forcerange", m_.actuator_forcerange[2 * u + k],
              hinge ? Dimension::Torque : Dimension::Force);
    if (m_.actuator_ctrllimited[u])
      for (int k = 0; k < 2; ++k)
        check("ctrlrange", m_.actuator_ctrlrange[2 * u + k], Dimension::Dimensionless);
    check("gain", m_.actuator_gainprm[mjNGAIN * u], Dimension::Dimensionless);
  }

  const std::string& path_;
  const MjcfSources& sources_;
  const mjModel& m_;
};

}  // namespace

void check_mjcf_numbers(const std::string& path, const MjcfSources& sources, const mjModel& m) {
  CompiledNumbers(path, sources, m).check();
}

}  // namespace armcap::detail
