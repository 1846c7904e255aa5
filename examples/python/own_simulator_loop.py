#!/usr/bin/python3
"""The shape of an integration with someone else's simulator: the control loop written in
Python, the controller stepped once per joint state with the state's stamp, its set points sent
back. Here the "other simulator" is snake_dc's own (behind its HAL); swap in yours where the
three marked calls are: it must give joint angles (rad), the series-elastic efforts (N·m,
external torque = -effort) and take position set points (rad), head to tail.

    source install/setup.bash
    python3 examples/python/own_simulator_loop.py --duration 20
"""
import argparse

import numpy as np

import snake_dc


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--world", default="worlds/peg_array.yaml")
    parser.add_argument("--strategy", default="ds")
    parser.add_argument("--duration", type=float, default=20.0, help="s of sim time")
    args = parser.parse_args()
    simulator = snake_dc.Simulator(parameters={"world_file": args.world})
    controller = snake_dc.Controller(parameters={"strategy": args.strategy, "friction_calibration": "none"})
    start = simulator.body()["centre"]
    modes = np.zeros(3)
    steps = 0
    while simulator.time < args.duration:
        t, q, tau = simulator.joint_state()  # 1. your simulator's joint state
        setpoints = controller.step(t, q, tau)  # the controller (C++), one step
        simulator.command(setpoints)  # 2. your simulator takes the set points
        simulator.advance()  # 3. and advances one control period
        windows = controller.windows("lateral")
        for m, p in zip(windows["mode"], windows["presence"]):
            modes[m] += p
        steps += 1
        if steps % int(5.0 / simulator.control_period) == 0:
            centre = simulator.body()["centre"]
            print(f"t = {simulator.time:5.1f} s  moved {np.hypot(*(centre - start)[:2]):.3f} m  "
                  f"strategy {controller.strategy}")
    share = modes / max(modes.sum(), 1e-9)
    print(f"window time in NC / PDC / NDC: {share[0]:.0%} / {share[1]:.0%} / {share[2]:.0%}")


if __name__ == "__main__":
    main()
