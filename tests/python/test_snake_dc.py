"""snake_dc from Python (pytest, run by ctest): the module against the C++ programs.

Run with PYTHONPATH at the built package and SNAKE_DC_BIN at the built executables (ctest sets
both)."""
import csv
import os
import subprocess
import threading

import numpy as np
import pytest

import snake_dc

BIN = os.environ.get("SNAKE_DC_BIN", "")
EXPERIMENT = "experiments/peg_array.yaml"
OPTIONS = {"poses": 1, "trials": 1, "strategies": "ds", "duration": 3.0}


def test_bad_parameters_raise_value_error_with_the_cpp_message():
    with pytest.raises(ValueError) as e:
        snake_dc.Controller(parameters={"lateral.mass": -1.0})
    assert str(e.value) == "parameter 'lateral.mass': expected a finite number > 0, got -1"
    with pytest.raises(ValueError) as e:
        snake_dc.Controller(parameters={"strategy": "fast"})
    assert "parameter 'strategy'" in str(e.value) and "fast" in str(e.value)
    with pytest.raises(ValueError) as e:
        snake_dc.Simulator(parameters={"world_file": "worlds/no_such_world.yaml"})
    assert str(e.value) == "parameter 'world_file': no such file 'worlds/no_such_world.yaml'"
    controller = snake_dc.Controller(parameters={"friction_calibration": "none"})
    with pytest.raises(ValueError) as e:
        controller.step(0.0, np.zeros(15), np.zeros(16))
    assert str(e.value) == "q: expected 16 values, got shape (15)"
    with pytest.raises(ValueError):
        controller.step(0.0, np.full(16, np.nan), np.zeros(16))
    with pytest.raises(ValueError) as e:
        controller.strategy = "fast"
    assert "fast" in str(e.value)


def test_the_controller_steps_and_shows_its_windows_and_live_changes():
    controller = snake_dc.Controller(parameters={"friction_calibration": "none", "strategy": "pdc"})
    q, tau = np.zeros(16), np.zeros(16)
    for k in range(400):
        setpoints = controller.step(0.005 * k, q, tau)
    assert setpoints.shape == (16,) and np.all(np.isfinite(setpoints)) and np.max(np.abs(setpoints)) > 0.1
    windows = controller.windows("lateral")
    assert len(windows["amplitude"]) >= 2 and set(windows) >= {"s_left", "s_right", "absition", "mode"}
    assert controller.strategy == "pdc"
    controller.strategy = "nc"
    assert controller.strategy == "nc"
    assert controller.teleop(0.5) is True  # teleop_twist_keyboard's 0.5 m/s, clamped to max_linear


def closed_loop_in_python(experiment, index):
    """The trial built from the experiment's own node parameters, stepped by a loop in Python."""
    _, sim_files, sim_overrides = experiment.node_parameters(index, "snake_sim")
    _, hal_files, hal_overrides = experiment.node_parameters(index, "snake_hal")
    _, ctl_files, ctl_overrides = experiment.node_parameters(index, "snake_controller")
    simulator = snake_dc.Simulator(files=sim_files, overrides=sim_overrides, hal_files=hal_files,
                                   hal_overrides=hal_overrides)
    controller = snake_dc.Controller(files=ctl_files, overrides=ctl_overrides)
    return np.array(snake_dc.closed_loop(simulator, controller, experiment.duration, experiment.sample_period))


def test_a_loop_in_python_and_a_python_trial_equal_snake_experiments_trial(tmp_path):
    folder = tmp_path / "study"
    subprocess.run([os.path.join(BIN, "snake_experiment"), EXPERIMENT, "--poses", "1", "--trials", "1",
                    "--strategies", "ds", "--duration", "3", "--jobs", "1", "--no-plots", "--dir", str(folder)],
                   check=True, capture_output=True)
    with open(folder / "trajectories" / "ds_p0_t0.csv") as f:
        rows = list(csv.reader(f))[1:]
    recorded = np.array([[float(v) for v in r[:4]] for r in rows])
    experiment = snake_dc.Experiment(EXPERIMENT, calibration_dir=str(tmp_path), options=OPTIONS)
    assert experiment.plan()[0]["strategy"] == "ds"
    trial = experiment.run_trial(0)
    assert trial["error"] == ""
    np.testing.assert_array_equal(trial["trajectory"], recorded)  # bit for bit
    np.testing.assert_array_equal(closed_loop_in_python(experiment, 0), recorded)


def test_a_trial_releases_the_gil(tmp_path):
    experiment = snake_dc.Experiment(EXPERIMENT, calibration_dir=str(tmp_path), options=OPTIONS)
    ticks = 0
    done = threading.Event()
    worker = threading.Thread(target=lambda: (experiment.run_trial(0), done.set()))
    worker.start()
    while not done.is_set():
        ticks += 1
        done.wait(0.001)
    worker.join()
    assert ticks > 20  # the main thread ran while the trial did


def test_a_study_runs_in_worker_processes_as_snake_experiments(tmp_path):
    folder = tmp_path / "study"
    code = snake_dc.run_study(EXPERIMENT, str(folder), jobs=2,
                              options={"poses": 2, "trials": 1, "strategies": "nc,ds", "duration": 2.0})
    assert code == 0
    with open(folder / "trials.csv") as f:
        rows = list(csv.DictReader(f))
    assert [r["strategy"] for r in rows] == ["nc", "nc", "ds", "ds"]
    assert all(float(r["displacement"]) > 0 for r in rows)
