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


def body_pose(simulator):
    """(t, x, y, heading) of the body from the simulator's truth: the links' mean, heading from
    the tail half to the head half (motion capture, as the experiments' pose_source: truth)."""
    body = simulator.body()
    links = body["links"][:, :2]
    half = len(links) // 2
    d = links[:half].mean(axis=0) - links[half:].mean(axis=0)
    return (body["time"], *body["centre"][:2], float(np.arctan2(d[1], d[0])))


def test_a_traverse_goal_from_python_is_reached_on_open_ground():
    simulator = snake_dc.Simulator(parameters={"world_file": "worlds/flat.yaml"})
    controller = snake_dc.Controller(parameters={"friction_calibration": "none", "gait": "paper_undulation"})
    assert controller.goal() is None
    controller.traverse(0.3, 0.0, relative=True, tolerance=0.1, pose=body_pose(simulator))
    start = simulator.body()["centre"][:2]
    while simulator.time < 60.0 and controller.goal()["outcome"] == "running":
        t, q, tau = simulator.joint_state()
        simulator.command(controller.step(t, q, tau, pose=body_pose(simulator)))
        simulator.advance()
    goal = controller.goal()
    assert goal["outcome"] == "reached", goal
    assert goal["distance_remaining"] <= 0.1
    target = np.array(goal["target"])
    assert abs(np.linalg.norm(target - start) - 0.3) < 0.05  # 0.3 m from where the body was
    assert np.linalg.norm(simulator.body()["centre"][:2] - target) < 0.15
    with pytest.raises(ValueError) as e:
        controller.traverse(1.0, 0.0, tolerance=0.0, pose=body_pose(simulator))
    assert "tolerance" in str(e.value)


def run_for(simulator, controller, seconds):
    trajectory = []
    while simulator.time < seconds - 1e-9:
        t, q, tau = simulator.joint_state()
        simulator.command(controller.step(t, q, tau))
        simulator.advance()
        trajectory.append(simulator.body()["centre"].copy())
    return np.array(trajectory)


def test_a_reset_with_a_seed_gives_the_same_run_as_a_new_simulator_with_it():
    parameters = {"friction_calibration": "none", "strategy": "ds"}
    first = snake_dc.Simulator(parameters={"angle_noise": 0.002, "torque_noise": 0.05})
    run_for(first, snake_dc.Controller(parameters=parameters), 1.0)
    first.reset(start_seed=7, noise_seed=11)
    assert first.time == 0.0
    a = run_for(first, snake_dc.Controller(parameters=parameters), 2.0)
    second = snake_dc.Simulator(parameters={"angle_noise": 0.002, "torque_noise": 0.05})
    second.reset(start_seed=7, noise_seed=11)
    b = run_for(second, snake_dc.Controller(parameters=parameters), 2.0)
    np.testing.assert_array_equal(a, b)
    second.reset(start_seed=8, noise_seed=11)
    c = run_for(second, snake_dc.Controller(parameters=parameters), 2.0)
    assert np.abs(a - c).max() > 1e-3  # another start
