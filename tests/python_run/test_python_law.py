"""Velocity laws written in Python in the closed loop (docs/python.md, "Velocity laws in
Python"): the Python SMC reproduces the built-in SMC on the Fig. 2 schedule, a law's states and
signals are integrated and recorded, sampled control calls it at the control rate, a law gets
the model stages it declares, and every mistake in a law gives a clear error."""
import os
import subprocess

import numpy as np
import pytest

import aiauv
from conftest import EXAMPLE, SIM, ROOT, scenario
from smc_law import PythonSmc

SMC_GAINS = {"k": [50.0] * 6 + [75.0] * 8, "k_d": [30.0] * 6 + [45.0] * 8, "phi": 0.07}
PYTHON_SCENARIO = os.path.join(EXAMPLE, "fig2_python_smc.yaml")


def task_error_difference(a, b):
    return max(float(np.max(np.abs(a[f"/tasks/{t}/error"].data - b[f"/tasks/{t}/error"].data)))
               for t in b.tasks)


def test_python_smc_reproduces_the_builtin_under_rk4_over_a_few_seconds():
    sets = {"duration_s": 3, "output.rate_hz": 100}
    builtin = aiauv.run(scenario("paper", "fig2_smc.yaml"), set=sets)
    python = aiauv.run(scenario("paper", "fig2_smc.yaml"), set=sets,
                       velocity_law=PythonSmc(14, SMC_GAINS))
    assert python.status == "completed"
    assert task_error_difference(python, builtin) <= 1e-9
    assert np.max(np.abs(python["/control/tau_command"].data -
                         builtin["/control/tau_command"].data)) <= 1e-9


def test_python_smc_reproduces_the_builtin_over_the_whole_fig2_run():
    builtin = aiauv.run(scenario("paper", "fig2_smc_fast.yaml"))
    python = aiauv.run(PYTHON_SCENARIO, velocity_law=PythonSmc)
    assert python.status == "completed" and python.time[-1] == 160.0
    assert task_error_difference(python, builtin) <= 1e-6
    assert python.attrs["controller"] == "python"
    assert python.attrs["plugin_kind"] == "python"
    assert python.attrs["plugin_name"] == "python_smc"
    assert python.attrs["plugin_library"].endswith(os.path.join("python_law", "smc_law.py"))
    assert len(python.attrs["plugin_library_fnv1a64"]) == 16
    assert python.attrs["plugin_interface_version"] == aiauv.INTERFACE_VERSION
    assert python.attrs["plugin_compiler"].startswith("CPython ")


class IntegralLaw(aiauv.VelocityLaw):
    """tau = -k_p s - k_i z with z' = s: one state per component, recorded as a signal."""

    name = "py_pi"
    signals = (aiauv.Signal("/control/py_integral", 14, "m, rad", "the integral of s"),)

    def __init__(self, dim, gains):
        self.num_states = dim
        self.k_p, self.k_i = gains.get("k_p", 40.0), gains.get("k_i", 5.0)
        self.calls = 0

    def initial_state(self):
        return np.full(self.num_states, 1e-3)

    def evaluate(self, inputs, state, tau, state_dot):
        self.calls += 1
        tau[:] = -self.k_p * inputs.s - self.k_i * state
        state_dot[:] = inputs.s

    def signal_value(self, index, state):
        return state


def test_a_laws_states_are_integrated_and_recorded():
    run = aiauv.run(scenario("paper", "fig2_smc.yaml"),
                    set={"duration_s": 2, "output.rate_hz": 100,
                         "integrator": {"method": "rk4", "step_s": 0.001}},
                    velocity_law=IntegralLaw)
    z = run["/control/py_integral"].data
    s = run["/control/s"].data
    assert z.shape == s.shape == (201, 14)
    assert np.all(z[0] == 1e-3)
    # z' = s: the recorded state against the trapezoidal integral of the recorded s.
    integral = 1e-3 + np.concatenate([np.zeros((1, 14)),
                                      np.cumsum(0.5 * (s[1:] + s[:-1]) * 0.01, axis=0)])
    assert np.max(np.abs(z - integral)) < 1e-5 * max(1.0, np.max(np.abs(z)))
    assert run["/control/py_integral"].attrs["units"] == "m, rad"


def test_sampled_control_calls_the_law_at_the_control_rate():
    law = IntegralLaw(14, {"k_p": 5.0, "k_i": 1.0})
    run = aiauv.run(scenario("paper", "fig2_smc_fast.yaml"),
                    set={"duration_s": 2, "control_timing": {"mode": "sampled", "rate_hz": 200}},
                    velocity_law=law)
    assert run.status == "completed" and run.attrs["control_timing"] == "sampled"
    assert law.calls == 401  # t = 0, 5 ms, ..., 2 s: once per control sample


def test_a_law_may_use_the_model_inverse_dynamics():
    class Fl(aiauv.VelocityLaw):
        """Feedback linearisation, tau = M_hat (zeta_r_dot - K s) + n_hat (eq. 37)."""
        needs = ("zeta_r_dot", "model_dynamics")
        default_restoring_scale = 1.0

        def evaluate(self, inputs, state, tau, state_dot):
            inputs.inverse_dynamics(inputs.zeta_r_dot - 10.0 * inputs.s, out=tau)

    builtin = aiauv.run(scenario("paper", "fig6_fl_ideal.yaml"),
                        set={"duration_s": 1, "controller.gains.k_p": 10})
    python = aiauv.run(scenario("paper", "fig6_fl_ideal.yaml"),
                       set={"duration_s": 1, "controller.gains.k_p": 10}, velocity_law=Fl())
    assert task_error_difference(python, builtin) <= 1e-9


# The C++ plug-in that reads the same two stages (tests/plugins/stage_law_plugin.cpp), built
# beside the simulator; ctest names it.
STAGE_LAW_PLUGIN = os.environ.get("AIAUV_TEST_STAGE_LAW_PLUGIN", os.path.join(
    os.path.dirname(os.path.abspath(SIM)), "tests", "plugins",
    "libaiauv_test_stage_law_plugin.so"))
STAGE_LAW_GAINS = {"k": 2.0, "k_d": 1.5, "phi": 0.07, "d": 3.0}
STAGE_LAW_SETS = {"duration_s": 1, "output.rate_hz": 100,
                  "integrator": {"method": "rk4", "step_s": 1e-3}}
ALLOCATION = {"mode": "damped", "damping": 0.02}


class MassWeightedSmc(aiauv.VelocityLaw):
    """The law of tests/plugins/stage_law_plugin.cpp: tau = g_hat - M_hat (K_d s + K sat(s /
    phi)), the base components less d times the first link's twist relative to the water,
    M_hat and the twist from the model stages it declares."""

    needs = ("restoring_term",)
    model_stages = ("mass_matrix", "velocities")
    default_restoring_scale = 1.0

    def __init__(self, dim, gains):
        self.k, self.k_d, self.phi, self.d = (gains[g] for g in ("k", "k_d", "phi", "d"))
        self.seen = []

    def evaluate(self, inputs, state, tau, state_dot):
        if not self.seen:  # what the first call sees, checked below
            self.seen = [inputs.mass_matrix.copy(), inputs.link_twist.shape,
                         inputs.mass_matrix.flags.writeable,
                         [getattr(inputs, a) for a in ("link_rotation", "link_position",
                                                       "restoring_force", "bias_link_wrench",
                                                       "actuation_matrix")]]
        s = inputs.s
        v = self.k_d * s + self.k * np.clip(s / self.phi, -1.0, 1.0)
        tau[:] = inputs.g_hat - inputs.mass_matrix @ v
        tau[:6] -= self.d * inputs.link_twist_relative[0]


def test_a_law_declaring_model_stages_gets_them_computed():
    builtin = aiauv.run(scenario("paper", "fig2_smc.yaml"), set={
        **STAGE_LAW_SETS, "controller": {"type": "plugin", "library": STAGE_LAW_PLUGIN,
                                         "gains": STAGE_LAW_GAINS, "allocation": ALLOCATION}})
    laws = []

    def make(dim, gains):
        laws.append(MassWeightedSmc(dim, gains))
        return laws[-1]

    python = aiauv.run(scenario("paper", "fig2_smc.yaml"), set={
        **STAGE_LAW_SETS, "controller": {"type": "python", "gains": STAGE_LAW_GAINS,
                                         "allocation": ALLOCATION}}, velocity_law=make)
    assert builtin.status == python.status == "completed"
    assert task_error_difference(python, builtin) <= 1e-9
    assert np.max(np.abs(python["/control/tau_command"].data -
                         builtin["/control/tau_command"].data)) <= 1e-9
    m_hat, twist_shape, writeable, undeclared = laws[0].seen
    # M_hat of the Table 1 model (the scenario's controller model) at the first state.
    assert m_hat.shape == (14, 14) and np.array_equal(m_hat, m_hat.T)
    assert np.linalg.eigvalsh(m_hat).min() > 0.0
    assert twist_shape == (9, 6) and not writeable
    assert undeclared == [None] * 5  # the stages it does not declare


def test_a_law_without_model_stages_sees_none():
    seen = []

    class Plain(aiauv.VelocityLaw):
        def evaluate(self, inputs, state, tau, state_dot):
            seen.append((inputs.mass_matrix, inputs.link_twist, inputs.actuation_matrix))

    aiauv.run(scenario("paper", "fig2_smc_fast.yaml"), set={"duration_s": 0.01},
              velocity_law=Plain())
    assert seen and all(arrays == (None, None, None) for arrays in seen)


def test_an_exception_in_the_law_is_raised_and_the_file_says_failed(tmp_path):
    class Failing(aiauv.VelocityLaw):
        def evaluate(self, inputs, state, tau, state_dot):
            if np.abs(inputs.s).max() > 0.0 and self.started:
                raise ZeroDivisionError("planted")
            self.started = True
        started = False

    out = tmp_path / "failed.h5"
    with pytest.raises(ZeroDivisionError, match="planted") as e:
        aiauv.run(scenario("paper", "fig2_smc_fast.yaml"), output=out, velocity_law=Failing())
    assert str(out) in "".join(getattr(e.value, "__notes__", []))
    failed = aiauv.read_run(out)
    assert failed.status == "failed"
    assert "planted" in failed.status_message and "Python" in failed.status_message
    assert not [p for p in os.listdir(tmp_path) if ".tmp-" in p]


@pytest.mark.parametrize("law, error, text", [
    (object(), TypeError, "VelocityLaw"),
    (type("NoEvaluate", (), {"evaluate": None})(), TypeError, "evaluate"),
    (type("NoNeed", (aiauv.VelocityLaw,), {"needs": ("mass",)})(), ValueError, "unknown need"),
    (type("NoStage", (aiauv.VelocityLaw,), {"model_stages": ("mass",)})(), ValueError,
     "unknown model stage 'mass' .expected kinematics, velocities, restoring_wrenches, "
     "bias_wrenches, mass_matrix, actuation_matrix"),
    (type("StageText", (aiauv.VelocityLaw,), {"model_stages": "mass_matrix"})(), TypeError,
     "not a str"),
    (type("Wide", (aiauv.VelocityLaw,), {"dim": 20})(), ValueError, "dim = 20"),
    (type("BadSignal", (aiauv.VelocityLaw,),
          {"signals": (aiauv.Signal("/tasks/x", 1),)})(), ValueError, "/control/"),
    (type("BadStates", (aiauv.VelocityLaw,),
          {"num_states": 2, "initial_state": lambda self: [0.0]})(), ValueError, "2"),
])
def test_a_law_that_breaks_the_interface_is_refused_before_the_run(law, error, text, tmp_path):
    out = tmp_path / "never.h5"
    with pytest.raises(error, match=text):
        aiauv.run(scenario("paper", "fig2_smc_fast.yaml"), output=out, velocity_law=law)
    assert not out.exists()


def test_a_signal_of_the_wrong_size_fails_the_run(tmp_path):
    class Short(aiauv.VelocityLaw):
        signals = (aiauv.Signal("/control/short", 3),)

        def evaluate(self, inputs, state, tau, state_dot):
            pass

        def signal_value(self, index, state):
            return [1.0, 2.0]

    run = aiauv.run(scenario("paper", "fig2_smc_fast.yaml"), set={"duration_s": 1},
                    velocity_law=Short())
    assert run.status == "failed" and "expected 3" in run.status_message


def test_a_python_controller_needs_its_law_and_the_cli_refuses_it(tmp_path):
    sc = aiauv.load_scenario(PYTHON_SCENARIO, set={"controller.gains.phi": 0.05})
    assert sc.controller == "python"
    assert sc.python_gains["phi"] == 0.05 and len(sc.python_gains["k"]) == 14
    with pytest.raises(ValueError, match="velocity_law"):
        aiauv.run(sc)
    with pytest.raises(ValueError, match="no velocity law"):
        aiauv.run(scenario("paper", "fig2_smc_fast.yaml"),
                  set={"controller": {"type": "kinematic_only"}}, velocity_law=PythonSmc)
    out = tmp_path / "cli.h5"
    done = subprocess.run([SIM, "run", PYTHON_SCENARIO, "-q", "-o", str(out)], cwd=ROOT,
                          capture_output=True, text=True)
    assert done.returncode == 3, done.stderr
    assert "controller type python" in done.stderr and "aiauv.run" in done.stderr
    assert not out.exists()
    bad = subprocess.run([SIM, "validate", PYTHON_SCENARIO, "--set", "controller.gains.k=[1, x]"],
                         cwd=ROOT, capture_output=True, text=True)
    assert bad.returncode == 3 and "controller.gains.k" in bad.stderr
