// aiauv._core.Scenario and aiauv._core.run: a scenario loaded with overrides and run in-process
// (docs/python.md, "Running scenarios"), by the functions `aiauv-sim run` calls (loadScenario,
// runScenario), so that the file a run writes from Python holds the CLI's datasets to the bit.
// The GIL is released while the scenario loads and while it integrates; a Python velocity law
// takes it for each of its calls. While a run integrates, the thread checks for Python's
// signals (Ctrl-C in the main thread) after every output sample and ends the run as
// interrupted, as `aiauv-sim run` ends on SIGINT.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <csignal>
#include <memory>
#include <string>
#include <vector>

#include "aiauv/app/scenario_loader.hpp"
#include "aiauv/app/scenario_runner.hpp"
#include "aiauv/model/robot_model.hpp"
#include "app/plugin_library.hpp"
#include "python_velocity_law.hpp"

namespace py = pybind11;

namespace {

/// A loaded scenario (the C++ Scenario, immutable once loaded).
struct LoadedScenario {
  std::shared_ptr<const aiauv::Scenario> scenario;
  std::vector<std::string> overrides;  ///< as given, "key.path=value"
  int num_velocities = 0;              ///< N = 6 + n of the controller's robot
};

LoadedScenario load(const std::string& path, const std::vector<std::string>& overrides) {
  LoadedScenario out;
  out.overrides = overrides;
  {
    py::gil_scoped_release release;
    std::vector<aiauv::ScenarioOverride> parsed;
    for (const std::string& o : overrides) parsed.push_back(aiauv::parseOverride(o));
    auto sc = std::make_shared<aiauv::Scenario>(aiauv::loadScenario(path, parsed));
    out.num_velocities = aiauv::RobotModel(sc->controller_robot).numVelocities();
    out.scenario = std::move(sc);
  }
  return out;
}

const char* controllerKind(aiauv::ControllerType t) {
  switch (t) {
    case aiauv::ControllerType::kOpenLoop:
      return "open_loop";
    case aiauv::ControllerType::kKinematicOnly:
      return "kinematic_only";
    case aiauv::ControllerType::kDynamic:
      return "dynamic";
  }
  return "unknown";
}

/// The gains of a `type: python` controller: a float per scalar, a list per list.
py::dict pythonGains(const aiauv::Scenario& sc) {
  py::dict out;
  for (const aiauv::PythonLawParameter& p : sc.python_law_gains) {
    if (p.scalar)
      out[py::str(p.name)] = py::float_(p.values.front());
    else
      out[py::str(p.name)] = py::cast(p.values);
  }
  return out;
}

std::string fileHash(const std::string& path) {
  return path.empty() ? "" : aiauv::app::fnv1a64File(path);
}

/// The stop a Python signal handler or the progress callback asked for.
struct PendingStop {
  std::atomic<bool> requested{false};
  std::atomic<int> signal{0};
  std::unique_ptr<py::error_already_set> error;  ///< touched with the GIL only
};

py::dict statsDict(const aiauv::ScenarioRunResult& r) {
  py::dict d;
  d["status"] = aiauv::toString(r.run.status);
  d["message"] = r.run.message;
  d["end_time_s"] = r.run.end_time_s;
  d["samples"] = r.run.samples;
  d["wall_time_s"] = r.run.wall_time_s;
  d["cpu_time_s"] = r.run.cpu_time_s;
  d["integrator"] = r.integrator;
  d["steps"] = r.stats.steps;
  d["rhs_evaluations"] = r.stats.rhs_evaluations;
  d["error_test_failures"] = r.stats.error_test_failures;
  d["nonlinear_iterations"] = r.stats.nonlinear_iterations;
  d["output_path"] = r.output_path;
  return d;
}

/// Runs `loaded` into `output`, with `law` (None: the scenario's own) as its velocity law.
py::dict run(const LoadedScenario& loaded, py::object law, const std::string& output,
             const std::string& label, py::object progress, const std::string& command_line) {
  aiauv::Scenario sc = *loaded.scenario;
  std::shared_ptr<aiauv::python::PythonVelocityLaw> python_law;
  if (!law.is_none()) {
    if (sc.controller != aiauv::ControllerType::kDynamic)
      throw py::value_error("velocity_law: the scenario's controller is " +
                            sc.controller_name +
                            ", which has no velocity law; a Python law needs a dynamic "
                            "controller (controller.type python, or a built-in law it replaces)");
    python_law = std::make_shared<aiauv::python::PythonVelocityLaw>(law, loaded.num_velocities);
    sc.dynamic_control.law = python_law;
    sc.controller_name = "python";
    aiauv::VelocityLawPluginRecord record;
    record.kind = "python";
    record.reference = python_law->qualifiedName();
    record.library = python_law->sourceFile();
    record.fnv1a64 = fileHash(record.library);
    record.name = python_law->name();
    record.interface_version = aiauv::python::kPythonVelocityLawInterfaceVersion;
    record.compiler = "CPython " + py::module_::import("platform")
                                       .attr("python_version")()
                                       .cast<std::string>();
    sc.velocity_law_plugin = std::move(record);
  } else if (sc.controller == aiauv::ControllerType::kDynamic && !sc.dynamic_control.law) {
    throw py::value_error(
        "the scenario's controller is type python: give its law, aiauv.run(scenario, "
        "velocity_law=...) (docs/python.md)");
  }

  PendingStop stop;
  std::vector<aiauv::ScenarioOverride> parsed;
  for (const std::string& o : loaded.overrides) parsed.push_back(aiauv::parseOverride(o));
  aiauv::RunOptions ro;
  ro.output_path = output;
  ro.command_line = command_line;
  ro.overrides = loaded.overrides;
  ro.run_name = !label.empty() ? label
                               : aiauv::nameWithControllerOverride(sc.name, parsed,
                                                                   sc.controller_name);
  ro.interrupt = &stop.requested;
  ro.interrupt_signal = &stop.signal;
  ro.progress = [&stop, &progress](double t, double t_end) {
    py::gil_scoped_acquire gil;
    if (stop.error) return;
    // Python's own signal handlers (KeyboardInterrupt for Ctrl-C) run in the main thread only.
    if (PyErr_CheckSignals() != 0) {
      stop.error = std::make_unique<py::error_already_set>();
      stop.signal.store(stop.error->matches(PyExc_KeyboardInterrupt) ? SIGINT : 0);
      stop.requested.store(true);
      return;
    }
    if (progress.is_none()) return;
    try {
      progress(t, t_end);
    } catch (py::error_already_set& e) {
      stop.signal.store(e.matches(PyExc_KeyboardInterrupt) ? SIGINT : 0);
      stop.error = std::make_unique<py::error_already_set>(std::move(e));
      stop.requested.store(true);
    }
  };
  aiauv::ScenarioRunResult result;
  {
    py::gil_scoped_release release;
    result = aiauv::runScenario(sc, ro);
  }
  ro.progress = nullptr;
  if (stop.error) {
    // The run ended as interrupted and its file is complete: raise what stopped it.
    py::error_already_set e = std::move(*stop.error);
    stop.error.reset();
    e.restore();
    throw py::error_already_set();
  }
  if (python_law && python_law->failure()) {
    std::shared_ptr<py::error_already_set> failure = python_law->failure();
    py::dict stats = statsDict(result);
    failure->restore();
    PyObject *type = nullptr, *value = nullptr, *trace = nullptr;
    PyErr_Fetch(&type, &value, &trace);
    PyErr_NormalizeException(&type, &value, &trace);
    py::object exc = py::reinterpret_steal<py::object>(value);
    if (trace) PyException_SetTraceback(exc.ptr(), trace);
    Py_XDECREF(trace);
    // The file is written (status failed): say where, on the law's own exception.
    if (py::hasattr(exc, "add_note"))
      exc.attr("add_note")("aiauv.run: the run stopped as failed at t = " +
                           std::to_string(result.run.end_time_s) + " s; its file: " +
                           result.output_path);
    exc.attr("aiauv_run_stats") = stats;
    PyErr_Restore(type, exc.release().ptr(), nullptr);
    throw py::error_already_set();
  }
  return statsDict(result);
}

}  // namespace

void registerRun(py::module_& m) {
  py::register_exception<aiauv::OutputError>(m, "OutputError", PyExc_OSError);
  py::class_<LoadedScenario>(m, "Scenario", "A scenario loaded with overrides (docs/python.md)")
      .def(py::init(&load), py::arg("path"), py::arg("overrides") = std::vector<std::string>{})
      .def_property_readonly("name", [](const LoadedScenario& s) { return s.scenario->name; })
      .def_property_readonly("source_file",
                             [](const LoadedScenario& s) { return s.scenario->source_file; })
      .def_property_readonly("output_path",
                             [](const LoadedScenario& s) { return s.scenario->output.path; })
      .def_property_readonly("duration_s",
                             [](const LoadedScenario& s) { return s.scenario->duration_s; })
      .def_property_readonly("controller",
                             [](const LoadedScenario& s) { return s.scenario->controller_name; })
      .def_property_readonly(
          "controller_kind",
          [](const LoadedScenario& s) { return controllerKind(s.scenario->controller); })
      .def_property_readonly("num_velocities",
                             [](const LoadedScenario& s) { return s.num_velocities; })
      .def_property_readonly("python_gains",
                             [](const LoadedScenario& s) { return pythonGains(*s.scenario); })
      .def_property_readonly("resolved_yaml",
                             [](const LoadedScenario& s) { return s.scenario->resolved_yaml; })
      .def_readonly("overrides", &LoadedScenario::overrides);
  m.def("run", &run, py::arg("scenario"), py::arg("velocity_law"), py::arg("output"),
        py::arg("label"), py::arg("progress"), py::arg("command_line"));
}
