"""snake_dc from Python: the C++ controller, simulator and experiment harness (pybind11).

    import snake_dc
    sim = snake_dc.Simulator(parameters={"world_file": "worlds/peg_array.yaml"})
    ctl = snake_dc.Controller(parameters={"strategy": "ds", "friction_calibration": "none"})
    for _ in range(200):
        t, q, tau = sim.joint_state()
        sim.command(ctl.step(t, q, tau))
        sim.advance()

Parameters are the components' own (names, defaults, ranges, messages: `snake_controller
--print-parameters`); files are found as the nodes find them (a path, or one under config/).
"""
import os as _os

from . import _snake_dc
from ._snake_dc import Controller, Experiment, Simulator, run_study

# The programs and config files beside this package: <prefix>/lib/python3.X/site-packages/snake_dc
# -> <prefix>/bin when installed; <build>/python/snake_dc -> <build>/bin in the build tree.
_here = _os.path.dirname(_os.path.abspath(__file__))
for _bin in (_os.path.join(_here, "..", "..", "..", "..", "bin"), _os.path.join(_here, "..", "..", "bin")):
    if _os.path.exists(_os.path.join(_bin, "snake_sim")):
        _snake_dc._set_executable_dir(_os.path.normpath(_bin))
        break

__all__ = ["Controller", "Experiment", "Simulator", "run_study"]


def closed_loop(simulator, controller, duration, sample_period=None):
    """Runs `controller` on `simulator` for `duration` s of sim time, in the order the lockstep
    components (and snake_experiment's in-process trials) run: the geometric centre sampled every
    `sample_period` s first, then the HAL's joint state, the controller's step, the command, one
    control period of physics. Returns a list of (t, x, y, z)."""
    samples = []
    next_sample = 0.0
    while True:
        if sample_period and simulator.time + 1e-12 >= next_sample:
            body = simulator.body()
            samples.append((body["time"], *body["centre"]))
            next_sample += sample_period
        if simulator.time >= duration - 1e-9:
            break
        t, q, tau = simulator.joint_state()
        simulator.command(controller.step(t, q, tau))
        simulator.advance()
    return samples
