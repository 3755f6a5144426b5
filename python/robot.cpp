// aiauv._core.Robot: the robot model for model-based design (docs/python.md, "The robot
// model"). A robot file loaded by the project's loader (io/robot_loader.hpp) and the terms of
// eq. (1b) evaluated by the functions `aiauv-sim inspect` calls (dynamics/, actuation/), so
// that a value from Python is the value inspect prints, to the bit.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "aiauv/actuation/thruster_map.hpp"
#include "aiauv/dynamics/forward_dynamics.hpp"
#include "aiauv/dynamics/generalized_forces.hpp"
#include "aiauv/dynamics/jacobians.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/dynamics/mass_matrix.hpp"
#include "aiauv/io/input_error.hpp"
#include "aiauv/io/robot_loader.hpp"
#include "aiauv/io/state_loader.hpp"
#include "aiauv/math/rotation.hpp"

namespace py = pybind11;

namespace {

using aiauv::MatX;
using aiauv::VecX;

/// A vector argument of exactly `size` finite entries, else ValueError naming it.
VecX checkedVector(const std::optional<VecX>& v, Eigen::Index size, const char* name) {
  if (!v) return VecX::Zero(size);
  if (v->size() != size) {
    std::ostringstream m;
    m << name << ": expected " << size << " entries, got " << v->size();
    throw py::value_error(m.str());
  }
  if (!v->allFinite()) throw py::value_error(std::string(name) + ": not finite");
  return *v;
}

class Robot {
 public:
  explicit Robot(const std::string& path)
      : path_(path),
        model_(std::make_unique<aiauv::RobotModel>(aiauv::loadRobotModel(path))),
        ws_(*model_) {}

  const aiauv::RobotModel& model() const { return *model_; }
  const std::string& path() const { return path_; }

  /// A state from its parts as a state file gives them (docs/robot-format.md, "State files"),
  /// in SI units: absent parts are zero, the identity orientation.
  aiauv::PlantState state(const std::optional<VecX>& joint_angles_rad,
                          const std::optional<VecX>& position_m,
                          const std::optional<VecX>& quaternion_wxyz,
                          const std::optional<VecX>& euler_rad,
                          const std::optional<VecX>& velocity) const {
    aiauv::PlantState s = aiauv::PlantState::zero(*model_);
    s.config.joint_angles_rad = checkedVector(joint_angles_rad, model_->numJoints(), "joint_angles");
    s.config.p_world_base_m = checkedVector(position_m, 3, "position");
    if (quaternion_wxyz && euler_rad)
      throw py::value_error("give the orientation as either quaternion or euler, not both");
    if (quaternion_wxyz) {
      const VecX q = checkedVector(quaternion_wxyz, 4, "quaternion");
      // The state loader's tolerance: rounding in typed values, not a wrong quaternion.
      if (!(std::abs(q.norm() - 1.0) <= 1e-3)) {
        std::ostringstream m;
        m << "quaternion: must have unit norm (within 1e-3), its norm is " << q.norm();
        throw py::value_error(m.str());
      }
      s.config.q_world_base = aiauv::Quat(q[0], q[1], q[2], q[3]).normalized();
    }
    if (euler_rad) {
      const aiauv::Vec3 rpy = checkedVector(euler_rad, 3, "euler");
      s.config.q_world_base = aiauv::Quat(aiauv::rotationFromEulerZYX(rpy)).normalized();
    }
    s.zeta = checkedVector(velocity, model_->numVelocities(), "velocity");
    return s;
  }

  aiauv::PlantState loadState(const std::string& path) const {
    return aiauv::loadPlantState(path, *model_);
  }

  MatX massMatrix(const aiauv::PlantState& s) {
    aiauv::updateKinematics(*model_, ws_, s.config);
    aiauv::computeMassMatrix(*model_, ws_);
    return ws_.mass_matrix;
  }
  VecX bias(const aiauv::PlantState& s) {
    atState(s);
    aiauv::computeBiasForce(*model_, ws_);
    return ws_.bias_force;
  }
  VecX drag(const aiauv::PlantState& s) {
    atState(s);
    aiauv::computeDragForce(*model_, ws_);
    return ws_.drag_force;
  }
  VecX restoring(const aiauv::PlantState& s) {
    aiauv::updateKinematics(*model_, ws_, s.config);
    aiauv::computeRestoringForce(*model_, ws_);
    return ws_.restoring_force;
  }
  VecX nonlinear(const aiauv::PlantState& s) {
    atState(s);
    aiauv::computeNonlinearForce(*model_, ws_);
    return ws_.nonlinear_force;
  }
  MatX actuationMatrix(const aiauv::PlantState& s) {
    aiauv::updateKinematics(*model_, ws_, s.config);
    aiauv::computeActuationMatrix(*model_, ws_);
    return ws_.actuation_matrix;
  }

  /// zeta_dot for inputs u = [thrusts; joint torques]: tau = B u, then the plant's
  /// articulated-body algorithm (forward_dynamics.hpp).
  VecX forwardDynamics(const aiauv::PlantState& s, const std::optional<VecX>& u) {
    const VecX inputs = checkedVector(u, model_->numInputs(), "u");
    aiauv::updateKinematics(*model_, ws_, s.config);
    aiauv::computeActuationMatrix(*model_, ws_);
    VecX tau = VecX::Zero(model_->numVelocities());
    aiauv::applyActuationMatrix(ws_.actuation_matrix, model_->numThrusters(), inputs, tau);
    VecX zeta_dot = VecX::Zero(model_->numVelocities());
    aiauv::forwardDynamicsAfterKinematics(*model_, ws_, s.zeta, tau, zeta_dot);
    return zeta_dot;
  }

  /// zeta_dot for a generalized force tau (dim nv) directly.
  VecX forwardDynamicsTau(const aiauv::PlantState& s, const std::optional<VecX>& tau_in) {
    const VecX tau = checkedVector(tau_in, model_->numVelocities(), "tau");
    VecX zeta_dot = VecX::Zero(model_->numVelocities());
    aiauv::forwardDynamics(*model_, ws_, s, tau, zeta_dot);
    return zeta_dot;
  }

  /// [(position (3), rotation (3 x 3))] of every link frame in the inertial frame.
  std::vector<std::pair<VecX, MatX>> linkPoses(const aiauv::PlantState& s) {
    aiauv::updateKinematics(*model_, ws_, s.config);
    std::vector<std::pair<VecX, MatX>> out;
    for (const aiauv::Transform& T : ws_.T_world_link)
      out.emplace_back(T.p, T.R);
    return out;
  }

  MatX linkJacobian(const aiauv::PlantState& s, int link, const std::optional<VecX>& point) {
    if (link < 0 || link >= model_->numLinks())
      throw py::index_error("link index " + std::to_string(link) + " out of range (" +
                            std::to_string(model_->numLinks()) + " links)");
    aiauv::updateKinematics(*model_, ws_, s.config);
    MatX J = MatX::Zero(6, model_->numVelocities());
    if (point)
      aiauv::pointJacobian(*model_, ws_, link, checkedVector(point, 3, "point"), J);
    else
      aiauv::linkJacobian(*model_, ws_, link, J);
    return J;
  }

  int linkIndex(const py::object& link) const {
    if (py::isinstance<py::int_>(link)) return link.cast<int>();
    const std::string name = link.cast<std::string>();
    const int i = model_->findLink(name);
    if (i < 0) throw py::key_error(path_ + ": no link '" + name + "'");
    return i;
  }

 private:
  void atState(const aiauv::PlantState& s) {
    aiauv::updateKinematics(*model_, ws_, s.config);
    aiauv::updateVelocities(*model_, ws_, s.zeta);
  }

  std::string path_;
  std::unique_ptr<aiauv::RobotModel> model_;  // ws_ refers to it: a stable address
  aiauv::DynamicsWorkspace ws_;
};

std::vector<std::string> linkNames(const aiauv::RobotModel& m) {
  std::vector<std::string> out;
  for (int i = 0; i < m.numLinks(); ++i)
    out.push_back(m.link(i).name);
  return out;
}

std::vector<std::string> jointNames(const aiauv::RobotModel& m) {
  std::vector<std::string> out;
  for (const aiauv::JointModel& j : m.joints())
    out.push_back(j.name);
  return out;
}

}  // namespace

void registerRobot(py::module_& m) {
  // aiauv.InputError (python/aiauv/__init__.py) carries file, key_path, line and message: the
  // translator builds it from the C++ InputError. Leaked on purpose: it lives as long as the
  // interpreter.
  static auto* input_error = new py::exception<aiauv::InputError>(m, "InputError",
                                                                   PyExc_ValueError);
  static auto* numerical_error =
      new py::exception<aiauv::NumericalError>(m, "NumericalError", PyExc_ArithmeticError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const aiauv::InputError& e) {
      py::object error = py::handle(input_error->ptr())(e.what());
      error.attr("file") = e.file();
      error.attr("key_path") = e.keyPath();
      error.attr("line") = e.line();
      error.attr("reason") = e.message();
      PyErr_SetObject(input_error->ptr(), error.ptr());
    } catch (const aiauv::NumericalError& e) {
      PyErr_SetString(numerical_error->ptr(), e.what());
    }
  });

  py::class_<aiauv::PlantState>(m, "PlantState")
      .def_property_readonly("joint_angles",
                             [](const aiauv::PlantState& s) -> VecX { return s.config.joint_angles_rad; })
      .def_property_readonly("position",
                             [](const aiauv::PlantState& s) -> VecX { return s.config.p_world_base_m; })
      .def_property_readonly("quaternion",
                             [](const aiauv::PlantState& s) -> VecX {
                               const aiauv::Quat& q = s.config.q_world_base;
                               return aiauv::Vec4(q.w(), q.x(), q.y(), q.z());
                             })
      .def_property_readonly("velocity", [](const aiauv::PlantState& s) -> VecX { return s.zeta; });

  py::class_<Robot>(m, "Robot")
      .def(py::init<const std::string&>(), py::arg("path"))
      .def_property_readonly("path", &Robot::path)
      .def_property_readonly("name", [](const Robot& r) { return r.model().name(); })
      .def_property_readonly("num_links", [](const Robot& r) { return r.model().numLinks(); })
      .def_property_readonly("num_joints", [](const Robot& r) { return r.model().numJoints(); })
      .def_property_readonly("num_thrusters",
                             [](const Robot& r) { return r.model().numThrusters(); })
      .def_property_readonly("num_velocities",
                             [](const Robot& r) { return r.model().numVelocities(); })
      .def_property_readonly("num_inputs", [](const Robot& r) { return r.model().numInputs(); })
      .def_property_readonly("base_link",
                             [](const Robot& r) { return r.model().link(r.model().baseLink()).name; })
      .def_property_readonly("link_names", [](const Robot& r) { return linkNames(r.model()); })
      .def_property_readonly("joint_names", [](const Robot& r) { return jointNames(r.model()); })
      .def("state", &Robot::state, py::arg("joint_angles") = py::none(),
           py::arg("position") = py::none(), py::arg("quaternion") = py::none(),
           py::arg("euler") = py::none(), py::arg("velocity") = py::none())
      .def("load_state", &Robot::loadState, py::arg("path"))
      .def("mass_matrix", &Robot::massMatrix)
      .def("bias", &Robot::bias)
      .def("drag", &Robot::drag)
      .def("restoring", &Robot::restoring)
      .def("nonlinear", &Robot::nonlinear)
      .def("actuation_matrix", &Robot::actuationMatrix)
      .def("forward_dynamics", &Robot::forwardDynamics)
      .def("forward_dynamics_tau", &Robot::forwardDynamicsTau)
      .def("link_poses", &Robot::linkPoses)
      .def("link_jacobian", &Robot::linkJacobian)
      .def("link_index", &Robot::linkIndex)
      .def_static("euler_from_rotation",
                  [](const aiauv::Mat3& R) -> VecX { return aiauv::eulerZYXFromRotation(R); });
}
