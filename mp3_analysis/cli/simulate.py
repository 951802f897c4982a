# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Sub-command `simulate`: integrate a vehicle from steady straight running under rider input.

The run starts at the straight-running trim at ``--speed``; the rider input of ``--input`` (a
manoeuvre file, config/manoeuvres/) is added to the trim's inputs. Output: CSV (stdout or
``--out FILE.csv``) or an MCAP file (``--out FILE.mcap``: /mp3/joint_states, /mp3/odom,
/mp3/steering_torque, /mp3/drive_force, a JSON status on /mp3/simulation/status, and the 3D
channels /robot_description, /tf, /tf_static, /mp3/scene of
:class:`mp3_analysis.recording.visual.VisualRecorder`).
"""

import argparse
import csv
import math
import sys

import numpy as np

from mp3_analysis.cli.common import (SubParsers, add_compile_arg, add_model_arg, compile_mode,
                                     load_model)
from mp3_analysis.recording.mcap_log import McapLogger
from mp3_analysis.recording.visual import stamp as _stamp, VisualRecorder
from mp3_driver.manoeuvre import load
from mp3_sim.errors import InputError
from mp3_sim.simulate import SimResult, simulate
from mp3_sim.trim import straight

#: Topic of each model input in the MCAP log (std_msgs/Float64; N m, N, N m).
INPUT_TOPICS = ('/mp3/steering_torque', '/mp3/drive_force', '/mp3/rider_lean_torque')


def register(sub: SubParsers) -> None:
    """Add the `simulate` parser."""
    p = sub.add_parser('simulate', help='time simulation under rider input (CSV or MCAP)')
    p.add_argument('vehicle', help='shipped vehicle name or a YAML path')
    add_model_arg(p, 'full')
    p.add_argument('--duration', type=float, required=True, help='s')
    p.add_argument('--speed', type=float, default=10.0, help='initial speed, m/s (default 10)')
    p.add_argument('--input', default=None, help='manoeuvre file (YAML or CSV), added to trim')
    p.add_argument('--dt', type=float, default=1e-3, help='step, s (default 1e-3)')
    p.add_argument('--method', default='rk4', choices=('rk4', 'radau'))
    p.add_argument('--every', type=int, default=10, help='record every N steps (default 10)')
    p.add_argument('--out', default=None, help='FILE.csv or FILE.mcap (default: CSV on stdout)')
    p.add_argument('--set', action='append', default=[], metavar='KEY=VALUE')
    add_compile_arg(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Trim, simulate, write; exit code 0 when the run completes, 1 when it stopped early."""
    if not (math.isfinite(args.speed) and args.speed > 0):
        raise InputError(f'--speed {args.speed}: a speed > 0 m/s')
    if args.every < 1:
        raise InputError(f'--every {args.every}: an integer >= 1')
    if args.out and not args.out.endswith(('.csv', '.mcap')):
        raise InputError(f'--out {args.out}: the file name must end in .csv or .mcap')
    model = load_model(args)
    trim = straight(model, args.speed)
    if not trim.converged:
        raise InputError(f'no steady straight running found at {args.speed} m/s '
                         f'(residual {trim.residual:.3g})')
    base = model.full_input(trim.u)     # the trim holds a rider lean torque at 0
    if args.input:
        man = load(args.input)
        if man.leans and model.nu < 3:
            raise InputError(f'{args.input}: rider_lean_torque given, but the {model.name} '
                             f'model of {model.vehicle.name} has no rider lean joint')

        def inputs(t: float) -> tuple[float, ...]:
            return tuple(base + model.full_input(man.value(t)))
    else:
        def inputs(t: float) -> tuple[float, ...]:
            return tuple(base)
    res = simulate(model, args.duration, x0=trim.x, inputs=inputs, dt=args.dt,
                   method=args.method, record_every=args.every,
                   compiled=compile_mode(args) == 'auto')
    print(f'simulate: {res.status} at t = {res.t_stop:.3f} s {res.reason}'.rstrip(),
          file=sys.stderr)
    if args.out and args.out.endswith('.mcap'):
        _write_mcap(args.out, res)
    else:
        _write_csv(args.out, res)
    return 0 if res.ok() else 1


def _write_csv(path: str | None, res: SimResult) -> None:
    stream = open(path, 'w', newline='') if path else sys.stdout
    try:
        w = csv.writer(stream, lineterminator='\n')
        w.writerow(['t'] + res.names + res.model.input_names)
        for t, s, u in zip(res.t, res.states, res.inputs):
            w.writerow([repr(float(t))] + [repr(float(v)) for v in s]
                       + [repr(float(v)) for v in u])
    finally:
        if path:
            stream.close()


def _write_mcap(path: str, res: SimResult) -> None:
    """Write the run as ROS 2 messages (CDR from field dicts: no rclpy needed) and a status."""
    names, pos, vel = res.joints()
    ix, iy, ipsi, iphi = (names.index(n) for n in ('x', 'y', 'psi', 'phi'))
    with McapLogger(path) as log:
        visual = VisualRecorder(log, res.model)
        for k, t in enumerate(res.t):
            ns = int(round(t * 1e9))
            visual.write(res.states[k], ns)
            header = {'stamp': _stamp(ns)}
            log.write_ros_fields('/mp3/joint_states', 'sensor_msgs/msg/JointState', {
                'header': header, 'name': names, 'position': [float(v) for v in pos[k]],
                'velocity': [float(v) for v in vel[k]]}, ns)
            log.write_ros_fields('/mp3/odom', 'nav_msgs/msg/Odometry', {
                'header': {**header, 'frame_id': 'odom'}, 'child_frame_id': 'base_link',
                'pose': {'pose': {
                    'position': {'x': float(pos[k, ix]), 'y': float(pos[k, iy])},
                    'orientation': _quaternion(pos[k, iphi], pos[k, ipsi])}},
                'twist': {'twist': {
                    'linear': {'x': float(np.hypot(vel[k, ix], vel[k, iy]))},
                    'angular': {'z': float(vel[k, ipsi])}}}}, ns)
            for topic, value in zip(INPUT_TOPICS, res.inputs[k]):
                log.write_ros_fields(topic, 'std_msgs/msg/Float64', {'data': float(value)}, ns)
        end = int(round(float(res.t[-1]) * 1e9))
        log.write_json('/mp3/simulation/status', {'status': res.status, 'reason': res.reason,
                                                  't_stop': res.t_stop}, end)


def _quaternion(roll: float, yaw: float) -> dict[str, float]:
    """Quaternion fields of yaw about z then roll about x (the rear frame F2, ISO 8855)."""
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return {'x': cy * sr, 'y': sy * sr, 'z': sy * cr, 'w': cy * cr}
