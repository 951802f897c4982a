# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Simulator node through ROS: real time by default, CPU use, lockstep speed, idle CPU.

In process, one SingleThreadedExecutor, publishing at 100 Hz (the first run compiles into
``$MP3_STABILITY_CACHE``). CPU use is ``time.process_time`` over a wall interval (100 % = one
core); a real-time factor is the simulated time over the wall time. Measured:

- the default simulator (no parameter set: full model, compiled RK4 loop, paced at 1): the
  achieved real-time factor (it must hold >= 0.9);
- simplified and full with the outputs compiled too: CPU at 1 kHz real time, and the
  as-fast-as-possible (free-running) real-time factor;
- lockstep with the virtual driver (``real_time_factor`` 0, ``lockstep_inputs``): simulated
  seconds per wall second of the closed loop;
- a paused simulator executable (its own process): CPU (near zero: no stepping timer runs);
- the default simulator executable (no parameter: full model, compiled loop, real time, /tf
  at 100 Hz), its own process as a user starts it: CPU seconds per wall second over
  ``DEFAULT_WALL`` s (user + system time of the process from /proc, all its threads: rclpy,
  Fast DDS), the median of the runs, with the 1-minute load average of each (the machine is
  shared: CPU time, not wall time, is the figure). Where the time goes (profile of the node
  in one process, issue 21): the compiled RK4 chunks ~4.5 % of a core, the publishing
  ~3.5 % (the pruned model outputs in the virtual machine, the /tf pose function, writing
  the serialized templates of :mod:`mp3_sim.ros.serialized`), rclpy's executor the rest
  (~4 % for a bare 100 Hz timer: it rebuilds its wait set in Python at every spin); before
  the templates, the /tf pose function and the pruned outputs the publishing alone was ~16 %.
"""

import os
import signal
import statistics
import subprocess
import time

from bench.harness import report

WALL = 3.0     # s of wall time per measurement
IDLE_WALL = 5.0    # s of wall time over which the paused process's CPU is measured
DEFAULT_WALL = 30.0    # s of wall time over which the default simulator's CPU is measured


def _node(ctx, variant, rtf):
    from rclpy.parameter import Parameter

    from mp3_sim.ros.simulator_node import SimulatorNode

    params = {'model': variant, 'real_time_factor': rtf, 'initial_speed': 10.0,
              'compiled': True, 'compiled_model': True, 'dt': 0.001,
              'publish_rate': 100.0}
    return SimulatorNode(context=ctx, parameter_overrides=[Parameter(k, value=v)
                                                           for k, v in params.items()])


def _spin(executor, node, wall):
    """Spin for ``wall`` s; return (CPU fraction, simulated s per wall s, overruns)."""
    t_sim0, ov0 = node.core.t, node.run.overruns
    c0, w0 = time.process_time(), time.monotonic()
    while time.monotonic() - w0 < wall:
        executor.spin_once(timeout_sec=0.01)
    dw = time.monotonic() - w0
    return ((time.process_time() - c0) / dw, (node.core.t - t_sim0) / dw,
            node.run.overruns - ov0)


def _measure(make, wall=None, repeat=3):
    """Build nodes with ``make(ctx)`` (the first is the simulator), spin; return the runs."""
    wall = WALL if wall is None else wall
    import rclpy
    from rclpy.context import Context
    from rclpy.executors import SingleThreadedExecutor

    ctx = Context()
    rclpy.init(context=ctx)
    ex = SingleThreadedExecutor(context=ctx)
    nodes = make(ctx)
    for n in nodes:
        ex.add_node(n)
    _spin(ex, nodes[0], 0.5)           # warm-up
    runs = [_spin(ex, nodes[0], wall) for _ in range(repeat)]
    status = nodes[0].core.status
    for n in nodes:
        n.close()
    ex.shutdown()
    for n in nodes:
        n.destroy_node()
    rclpy.shutdown(context=ctx)
    return runs, status


def _default(ctx, **params):
    from rclpy.parameter import Parameter

    from mp3_sim.ros.simulator_node import SimulatorNode

    return SimulatorNode(context=ctx, parameter_overrides=[Parameter(k, value=v)
                                                           for k, v in params.items()])


def _lockstep(ctx):
    from rclpy.parameter import Parameter

    from mp3_driver.ros.driver_node import DriverNode

    drv = DriverNode(context=ctx, parameter_overrides=[
        Parameter('use_sim_time', value=True), Parameter('radius', value=20.0)])
    return [_default(ctx, real_time_factor=0.0, lockstep_inputs=['virtual_driver']), drv]


def run(args):
    global WALL, IDLE_WALL
    if getattr(args, 'quick', False):     # smoke run: short waits
        WALL, IDLE_WALL = 0.5, 1.0
    repeat = max(1, min(args.repeat, 3))
    runs, status = _measure(lambda ctx: [_default(ctx)], repeat=repeat)
    speed = statistics.median(r[1] for r in runs)
    report('default simulator (full, compiled loop), real time', statistics.median(
        r[0] for r in runs), unit='', extra=f'achieved real-time factor {speed:.3f} (median), '
        f'overruns {sum(r[2] for r in runs)}, {status}')
    runs, status = _measure(_lockstep, repeat=repeat)
    speed = statistics.median(r[1] for r in runs)
    report('lockstep simulator + virtual driver (full, circle 20 m)', 1.0 / max(speed, 1e-9),
           extra=f'{speed:.2f} s of sim per wall s, CPU '
                 f'{100 * statistics.median(r[0] for r in runs):.0f} %, {status}')
    cpu = statistics.median(_process_cpu([], IDLE_WALL) for _ in range(repeat))
    report('paused simulator executable, CPU', cpu, unit='',
           extra=f'CPU {100 * cpu:.2f} % of a core (its own process, {IDLE_WALL:g} s)')
    runs = []
    for _ in range(repeat):
        runs.append((_process_cpu(None, DEFAULT_WALL), os.getloadavg()[0]))
    cpu = statistics.median(r[0] for r in runs)
    report('default simulator executable at real time, CPU', cpu, unit='',
           extra=f'CPU {100 * cpu:.1f} % of a core (median; its own process, '
                 f'{DEFAULT_WALL:g} s each: '
                 + ', '.join(f'{100 * c:.1f} % at load {la:.1f}' for c, la in runs) + ')')
    _variants(repeat)


def _process_cpu(ros_args, wall):
    """CPU fraction of a ``simulator`` process over ``wall`` s (user + system, /proc).

    ``ros_args`` None: no argument at all (the default simulator); [] : paused.
    """
    from ament_index_python.packages import get_package_prefix

    exe = os.path.join(get_package_prefix('mp3_stability'), 'lib', 'mp3_stability', 'simulator')
    argv = [exe] if ros_args is None else [exe, '--ros-args', '-p', 'start_paused:=true',
                                           *ros_args]
    proc = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            text=True)
    try:
        for line in proc.stderr:
            if 'simulator: mp3' in line:
                break
        time.sleep(2.0)               # past the start-up (the first publishes, discovery)
        c0, w0 = _process_seconds(proc.pid), time.monotonic()
        time.sleep(wall)
        return (_process_seconds(proc.pid) - c0) / (time.monotonic() - w0)
    finally:
        proc.send_signal(signal.SIGINT)
        proc.wait(timeout=30)


def _process_seconds(pid):
    """User + system CPU seconds of process ``pid`` (Linux /proc)."""
    with open(f'/proc/{pid}/stat', encoding='ascii') as fh:
        fields = fh.read().rsplit(')', 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf('SC_CLK_TCK')


def _variants(repeat):
    """CPU at real time and free-running speed, simplified and full, outputs compiled too."""
    for variant in ('simplified', 'full'):
        for rtf in (1.0, 0.0):
            runs, status = _measure(lambda ctx, v=variant, r=rtf: [_node(ctx, v, r)],
                                    repeat=repeat)
            cpu = statistics.median(r[0] for r in runs)
            speed = statistics.median(r[1] for r in runs)
            if rtf:
                report(f'simulator {variant}, 1 kHz real time, CPU', cpu, unit='',
                       extra=f'CPU {100 * cpu:.1f} % of a core, sim/wall {speed:.3f}, '
                             f'overruns {sum(r[2] for r in runs)}, {status}')
            else:
                report(f'simulator {variant}, as fast as possible', 1.0 / max(speed, 1e-9),
                       extra=f'real-time factor {speed:.1f} through ROS (1 ms steps), '
                             f'{status}')
