"""Running scenarios in-process, and velocity laws written in Python (docs/python.md).

    run = aiauv.run("scenarios/paper/fig2_smc_fast.yaml", set={"duration_s": 20})
    run.status, run.dataset("task_error", "centre_pose").data[-1]

    class MySmc(aiauv.VelocityLaw):
        needs = ("restoring_term",)
        default_restoring_scale = 1.0
        def __init__(self, dim, gains):
            self.k, self.k_d, self.phi = gains["k"], gains["k_d"], gains["phi"]
        def evaluate(self, inputs, state, tau, state_dot):
            tau[:] = inputs.g_hat - self.k_d * inputs.s - self.k * np.clip(inputs.s / self.phi, -1, 1)

    run = aiauv.run("scenarios/paper/fig2_smc_fast.yaml", velocity_law=MySmc)

A run is loaded and integrated by the code of `aiauv-sim run` (the extension aiauv._core links
the simulator's libraries): its file holds the datasets the command line writes for the same
scenario, to the bit. The GIL is released while it integrates, so runs in threads
(`run_many`) use as many cores as there are threads, unless their laws are Python's.
"""
import math
import os
import shutil
import tempfile
from collections import namedtuple
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from . import _core

OutputError = _core.OutputError
LawInputs = _core.LawInputs

Signal = namedtuple("Signal", ["path", "size", "units", "description"], defaults=("", ""))
Signal.__doc__ = """A dataset a Python law records from its states: path under /control/, size
(values per sample), units and description (docs/output.md)."""

#: The version of the Python law interface, recorded as plugin_interface_version (2: laws may
#: declare model_stages; a law written for 1 runs unchanged).
INTERFACE_VERSION = 2


class VelocityLaw:
    """The base of a velocity law written in Python (docs/python.md, "Velocity laws in Python").

    The closed loop calls evaluate(inputs, state, tau, state_dot) at every right-hand side
    (continuous control under RK4 or CVODE) or at every control sample (control_timing
    mode sampled), exactly where it calls a built-in or plug-in law. What the law says of itself is
    read once, before the run:

    name                     the name recorded as plugin_name (default: the class name)
    needs                    any of "zeta_r_dot", "restoring_term", "model_dynamics": the
                             inputs it reads (the others are None and not computed)
    model_stages             any of "kinematics", "velocities", "restoring_wrenches",
                             "bias_wrenches", "mass_matrix", "actuation_matrix": stages of the
                             controller's model at the evaluated state, computed (or reused)
                             before each evaluate and given as the inputs' arrays of that stage
    num_states               its own integrated states (as the GSTA's z and adaptive gains)
    initial_state()          their initial values, num_states floats (default zeros)
    default_restoring_scale  the restoring_scale used when the scenario leaves
                             controller.restoring_compensation unset (0: no g_hat term)
    signals                  Signal(path, size, units, description) entries it records
    signal_value(i, state)   the values of signals[i] for a state, at every output sample
    dim                      None, or the N = 6 + n it was built for (checked)

    evaluate writes tau (N,) and state_dot (num_states,) in place; inputs.s, inputs.zeta_r_dot,
    inputs.g_hat are read-only arrays of N floats, inputs.restoring_on a bool and
    inputs.inverse_dynamics(v, out=None) gives M_hat v + n_hat of the controller's model (needs
    model_dynamics). The declared model stages give read-only arrays (None otherwise):
    kinematics link_rotation (links, 3, 3) and link_position (links, 3); velocities link_twist
    and link_twist_relative (links, 6); restoring_wrenches restoring_force (N,); bias_wrenches
    bias_link_wrench (links, 6); mass_matrix mass_matrix (N, N); actuation_matrix
    actuation_matrix (N, thrusters + joints). The arrays are the adapter's buffers: copy what
    you keep between calls.
    An exception raised here ends the run as failed, and aiauv.run raises it again.
    """

    name = None
    needs = ()
    model_stages = ()
    num_states = 0
    default_restoring_scale = 0.0
    signals = ()
    dim = None

    def initial_state(self):
        return np.zeros(self.num_states)

    def evaluate(self, inputs, state, tau, state_dot):
        raise NotImplementedError(f"{type(self).__name__}.evaluate")

    def signal_value(self, index, state):
        raise NotImplementedError(f"{type(self).__name__}.signal_value")


def _yaml_value(value):
    """An override's value as the YAML text `--set` takes."""
    if isinstance(value, (bool, np.bool_)):
        return "true" if value else "false"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        v = float(value)
        if math.isnan(v):
            return ".nan"
        if math.isinf(v):
            return ".inf" if v > 0 else "-.inf"
        return repr(v)
    if isinstance(value, str):
        return value
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k}: {_yaml_value(v)}" for k, v in value.items()) + "}"
    if isinstance(value, (list, tuple, np.ndarray)):
        return "[" + ", ".join(_yaml_value(v) for v in value) + "]"
    raise TypeError(f"override value {value!r}: expected a number, bool, str, list or dict")


def _overrides(set):
    if set is None:
        return []
    if isinstance(set, dict):
        return [f"{key}={_yaml_value(value)}" for key, value in set.items()]
    if isinstance(set, str):
        raise TypeError("set: a dict {key: value} or a list of 'key=value' strings, not a str")
    return [str(item) for item in set]


def load_scenario(scenario, set=None):
    """A scenario file loaded and validated with overrides (a dict {key.path: value}, values
    as Python objects or YAML text, or a list of "key.path=value" strings, as `run --set`).
    Raises aiauv.InputError (file, key_path, line) as `aiauv-sim validate` reports it."""
    return _core.Scenario(os.fspath(scenario), _overrides(set))


def _law(velocity_law, scenario):
    if velocity_law is not None and scenario.controller_kind != "dynamic":
        raise ValueError(f"velocity_law: the scenario's controller is {scenario.controller}, "
                         "which has no velocity law; a Python law needs a dynamic controller "
                         "(controller.type python, or a built-in law it replaces)")
    if velocity_law is None or hasattr(velocity_law, "evaluate") and not isinstance(
            velocity_law, type):
        return velocity_law
    if not callable(velocity_law):
        raise TypeError("velocity_law: a VelocityLaw, or a callable (dim, gains) -> VelocityLaw")
    return velocity_law(scenario.num_velocities, scenario.python_gains)


def run(scenario, set=None, output=None, velocity_law=None, label=None, progress=None):
    """Runs a scenario in-process and returns the run (an aiauv.Run, with .stats).

    scenario      a path, or a Scenario from load_scenario (then `set` must be None)
    set           overrides, as for load_scenario
    output        the HDF5 file to write (None: a temporary file, removed once read)
    velocity_law  a VelocityLaw, or a callable (dim, gains) -> VelocityLaw called with
                  N = 6 + n and the scenario's controller gains when its type is python ({}
                  otherwise); it replaces the scenario's law. Needed for controller type python.
    label         the run's name (run_name), as `run --label`
    progress      a callable (t, t_end) called after every output sample

    The returned run's .stats holds the integrator's counters and times, .output_path the file
    (None when temporary). A failed run (divergence, a solver failure) is returned with
    status "failed", as `aiauv-sim run` writes it; an exception of a Python law is raised
    again once the file is written; Ctrl-C ends the run as interrupted and raises
    KeyboardInterrupt. Raises aiauv.InputError for a scenario the loader refuses and
    aiauv.OutputError for an output it cannot write.
    """
    from . import read_run

    if not isinstance(scenario, _core.Scenario):
        scenario = load_scenario(scenario, set)
    elif set is not None:
        raise TypeError("set: give the overrides to load_scenario")
    law = _law(velocity_law, scenario)
    command = f"aiauv.run({scenario.source_file!r}"
    if scenario.overrides:
        command += f", set={scenario.overrides!r}"
    if law is not None:
        command += f", velocity_law={type(law).__module__}.{type(law).__qualname__}"
    command += ")"
    temporary = None
    if output is None:
        temporary = tempfile.mkdtemp(prefix="aiauv-run-")
        path = os.path.join(temporary, "run.h5")
    else:
        path = os.fspath(output)
    try:
        try:
            stats = _core.run(scenario, law, path, label or "", progress, command)
        except BaseException as e:
            if temporary is not None and hasattr(e, "add_note"):
                e.add_note("aiauv.run: that file was temporary and is removed; give output= "
                           "to keep it")
            raise
        result = read_run(path)
    finally:
        if temporary is not None:
            shutil.rmtree(temporary, ignore_errors=True)
    result.stats = stats
    result.output_path = None if temporary is not None else path
    return result


def run_many(jobs, threads=None):
    """Runs each job, a dict of run()'s keyword arguments, in a pool of `threads` threads
    (default: os.cpu_count()); returns the runs in the order of `jobs`. The GIL is released
    while a run integrates, so runs with built-in or plug-in laws proceed in parallel; give
    each its own `output` (or none). The first exception of a job is raised once all ended."""
    jobs = list(jobs)
    with ThreadPoolExecutor(max_workers=threads or os.cpu_count() or 1) as pool:
        futures = [pool.submit(run, **job) for job in jobs]
        return [f.result() for f in futures]
