// Robot's kernels from Python: forward kinematics, the Jacobian, inverse dynamics, the mass
// matrix, gravity and the servos' motor torques, for one state or a batch of N states. Inputs
// are read in place where they are C-ordered doubles (NumPy converts anything else once),
// results are written straight into the NumPy array returned, and a batch runs without the GIL.

#include <pybind11/numpy.h>

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "armcap/core/error.hpp"
#include "armcap/dynamics/crba.hpp"
#include "armcap/dynamics/gearbox_balance.hpp"
#include "armcap/dynamics/rnea.hpp"
#include "armcap/kinematics/kinematics.hpp"
#include "models.hpp"

namespace armcap::python {

namespace {

using InputArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// One argument's states: one of shape (n,), or N of shape (N, n).
struct States {
  InputArray array;
  py::ssize_t count = 1;
  bool batch = false;
  const double* row(py::ssize_t k, int n) const { return array.data() + k * n; }
};

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i)
    s += (i ? ", " : "") + std::to_string(a.shape(i)) + (a.ndim() == 1 ? "," : "");
  return s + ")";
}

States states(const py::handle& value, const char* name, int n) {
  States s{InputArray::ensure(value)};
  if (!s.array) {
    PyErr_Clear();
    throw InputError("", name, "takes an array of numbers (a list, a tuple or a NumPy array)");
  }
  const bool one = s.array.ndim() == 1 && s.array.shape(0) == n;
  const bool many = s.array.ndim() == 2 && s.array.shape(1) == n;
  if (!one && !many)
    throw InputError("", name,
                     "has shape " + shape_text(s.array) + ": needs (" + std::to_string(n) +
                         ",) or (N, " + std::to_string(n) + "), one value per joint");
  s.batch = many;
  s.count = many ? s.array.shape(0) : 1;
  return s;
}

// Every argument's states, of one shape.
std::vector<States> matching_states(std::initializer_list<std::pair<py::handle, const char*>> args,
                                    int n) {
  std::vector<States> all;
  for (const auto& [value, name] : args) {
    all.push_back(states(value, name, n));
    const States& first = all.front();
    const States& s = all.back();
    if (s.batch != first.batch || s.count != first.count)
      throw InputError("", name,
                       "has shape " + shape_text(s.array) + ", and " + args.begin()->second +
                           " has shape " + shape_text(first.array) + ": they must match");
  }
  return all;
}

std::optional<Payload> payload_argument(const py::handle& value) {
  if (value.is_none()) return std::nullopt;
  Payload p;
  py::handle mass = value;
  if (py::isinstance<py::tuple>(value) || py::isinstance<py::list>(value)) {
    const py::sequence seq = py::reinterpret_borrow<py::sequence>(value);
    if (seq.size() != 2)
      throw InputError("", "payload", "takes a mass (kg) or a pair (mass kg, center of mass m)");
    mass = seq[0];
    const InputArray com = InputArray::ensure(seq[1]);
    if (!com || com.ndim() != 1 || com.shape(0) != 3) {
      PyErr_Clear();
      throw InputError("", "payload", "center of mass: takes 3 numbers (m, the last link frame)");
    }
    p.com = Eigen::Map<const Eigen::Vector3d>(com.data());
  }
  if (!PyNumber_Check(mass.ptr()) || py::isinstance<py::str>(mass))
    throw InputError("", "payload", "takes a mass (kg) or a pair (mass kg, center of mass m)");
  p.mass = mass.cast<double>();
  if (!(p.mass >= 0.0 && p.mass <= 1e4) || !p.com.allFinite())
    throw InputError("", "payload", "must be a mass from 0 to 10^4 kg at a finite point");
  return p;
}

// The buffers of one evaluation, one set a thread (DynamicsData allocates once).
DynamicsData& thread_data() {
  thread_local DynamicsData data;
  return data;
}

// Runs `kernel(inputs, out)` on every state, writing `size` doubles a state into a new array of
// shape `shape` (one state) or (N, shape...) (a batch), without the GIL for a batch.
template <class Kernel>
py::array evaluate(const std::vector<States>& inputs, std::vector<py::ssize_t> shape,
                   const Kernel& kernel) {
  py::ssize_t size = 1;
  for (const py::ssize_t d : shape) size *= d;
  const States& first = inputs.front();
  if (first.batch) shape.insert(shape.begin(), first.count);
  py::array_t<double> result(shape);
  double* out = result.mutable_data();
  const int n = static_cast<int>(first.array.shape(first.array.ndim() - 1));
  const auto run = [&] {
    std::vector<const double*> rows(inputs.size());
    for (py::ssize_t k = 0; k < first.count; ++k) {
      for (std::size_t a = 0; a < inputs.size(); ++a) rows[a] = inputs[a].row(k, n);
      kernel(rows, out + k * size);
    }
  };
  if (first.batch) {
    py::gil_scoped_release unlocked;
    run();
  } else {
    run();
  }
  return result;
}

JointVector joint_vector(const double* data, int n) {
  return Eigen::Map<const Eigen::VectorXd>(data, n);
}

void write(const JointVector& v, double* out) {
  Eigen::Map<Eigen::VectorXd>(out, v.size()) = v;
}

}  // namespace

void add_kernels(py::class_<RobotObject, std::shared_ptr<RobotObject>>& robot) {
  robot.def(
      "fk",
      [](const RobotObject& r, const py::object& q) {
        const int n = r.robot.dof();
        return evaluate(matching_states({{q, "q"}}, n), {4, 4},
                        [&](const std::vector<const double*>& in, double* out) {
                          Eigen::Map<RowMajor>(out, 4, 4) =
                              fkine(r.robot, joint_vector(in[0], n)).matrix();
                        });
      },
      py::arg("q"),
      "Forward kinematics: the tool point's pose in the base frame, a 4×4 homogeneous transform\n"
      "(m), or (N, 4, 4) for N states. q: joint values, rad (m for a prismatic joint), shape (n,)\n"
      "or (N, n). Corke: fkine.");
  robot.def(
      "jacobian",
      [](const RobotObject& r, const py::object& q) {
        const int n = r.robot.dof();
        return evaluate(matching_states({{q, "q"}}, n), {6, n},
                        [&](const std::vector<const double*>& in, double* out) {
                          Eigen::Map<RowMajor>(out, 6, n) = jacob0(r.robot, joint_vector(in[0], n));
                        });
      },
      py::arg("q"),
      "The geometric Jacobian of the tool point in the base frame, shape (6, n): rows vx, vy, vz\n"
      "(m/s) and ωx, ωy, ωz (rad/s) per unit joint rate; (N, 6, n) for N states. Corke: jacob0.");
  robot.def(
      "rnea",
      [](const RobotObject& r, const py::object& q, const py::object& qd, const py::object& qdd,
         const py::object& payload) {
        const int n = r.robot.dof();
        const std::optional<Payload> p = payload_argument(payload);
        const Payload* body = p ? &*p : nullptr;
        return evaluate(matching_states({{q, "q"}, {qd, "qd"}, {qdd, "qdd"}}, n), {n},
                        [&](const std::vector<const double*>& in, double* out) {
                          write(rnea(r.model, thread_data(), joint_vector(in[0], n),
                                     joint_vector(in[1], n), joint_vector(in[2], n), body),
                                out);
                        });
      },
      py::arg("q"), py::arg("qd"), py::arg("qdd"), py::arg("payload") = py::none(),
      "Inverse dynamics by the recursive Newton-Euler algorithm: the joint torques (N·m; N for a\n"
      "prismatic joint) τ = M(q) q̈ + C(q, q̇) q̇ + g(q) + friction + rotor inertia, shape (n,), or\n"
      "(N, n) for N states. q (rad, m), qd (rad/s), qdd (rad/s²), each (n,) or (N, n).\n"
      "payload: a mass in kg at the last link frame's origin, or (kg, [x, y, z] m in that frame),\n"
      "as armcap dynamics --payload and --payload-com. Corke: rne.");
  robot.def(
      "mass_matrix",
      [](const RobotObject& r, const py::object& q, const py::object& payload) {
        const int n = r.robot.dof();
        const std::optional<Payload> p = payload_argument(payload);
        return evaluate(matching_states({{q, "q"}}, n), {n, n},
                        [&](const std::vector<const double*>& in, double* out) {
                          thread_local JointMatrix M;
                          crba(r.model, thread_data(), joint_vector(in[0], n), M,
                               p ? &*p : nullptr);
                          Eigen::Map<RowMajor>(out, n, n) = M;
                        });
      },
      py::arg("q"), py::arg("payload") = py::none(),
      "The joint-space mass matrix M(q) by the composite-rigid-body algorithm, with the servos'\n"
      "reflected rotor inertias, shape (n, n) (kg·m²), or (N, n, n). Corke: inertia.");
  robot.def(
      "gravity",
      [](const RobotObject& r, const py::object& q, const py::object& payload) {
        const int n = r.robot.dof();
        const std::optional<Payload> p = payload_argument(payload);
        return evaluate(matching_states({{q, "q"}}, n), {n},
                        [&](const std::vector<const double*>& in, double* out) {
                          write(gravity_torque(r.model, thread_data(), joint_vector(in[0], n),
                                               p ? &*p : nullptr),
                                out);
                        });
      },
      py::arg("q"), py::arg("payload") = py::none(),
      "The gravity torques g(q) (N·m; N for a prismatic joint), shape (n,), or (N, n). Corke:\n"
      "gravload.");
  robot.def(
      "motor_torque",
      [](const RobotObject& r, const py::object& q, const py::object& qd, const py::object& qdd,
         const py::object& payload) {
        const int n = r.robot.dof();
        const std::optional<Payload> p = payload_argument(payload);
        const Payload* body = p ? &*p : nullptr;
        return evaluate(matching_states({{q, "q"}, {qd, "qd"}, {qdd, "qdd"}}, n), {n},
                        [&](const std::vector<const double*>& in, double* out) {
                          const JointVector v = joint_vector(in[1], n), a = joint_vector(in[2], n);
                          const JointVector tau =
                              rnea(r.model, thread_data(), joint_vector(in[0], n), v, a, body);
                          write(motor_torques(r.model, v, a, tau), out);
                        });
      },
      py::arg("q"), py::arg("qd"), py::arg("qdd"), py::arg("payload") = py::none(),
      "The servos' motor torques τm (N·m): rnea's joint torques through each servo's gearbox\n"
      "friction (BAM's balance), as armcap dynamics prints them; the joint torque itself where a\n"
      "servo gives no gearbox friction. Shapes and payload as rnea.");
}

}  // namespace armcap::python
