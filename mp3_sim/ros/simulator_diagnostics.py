# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The simulator node's status messages, built from the stepper and its run control.

``sim_status`` (latched: running, paused or stopped, sim time, reason, resets) and
``/diagnostics`` (status, inputs, dropped, lost and stale inputs, overruns, target and achieved
real-time factor, lockstep waits; WARN below 0.9 of the target real-time factor). Plain
functions of their arguments: nothing reads the node's attributes.
"""

from __future__ import annotations

from typing import Mapping, TYPE_CHECKING

from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue

if TYPE_CHECKING:
    from mp3_sim.run_control import RunControl
    from mp3_sim.stepper import Stepper


def status_array(core: Stepper, phase: str, resets: int, stamp: Time) -> DiagnosticArray:
    """DiagnosticArray of ``sim_status``: ``phase`` ('running', 'paused', 'stopped')."""
    st = DiagnosticStatus(
        level=bytes([2 if core.stopped else 0]), name='sim_status',
        hardware_id=core.model.name, message=phase,
        values=[KeyValue(key=k, value=v) for k, v in (
            ('sim_time_s', f'{core.t:.6f}'), ('reason', core.reason),
            ('resets', str(resets)), ('status', core.status))])
    arr = DiagnosticArray(status=[st])
    arr.header.stamp = stamp
    return arr


def vehicle_status(core: Stepper, run: RunControl, *, received: int, lost: int,
                   achieved_rtf: float) -> tuple[int, str, dict[str, str]]:
    """(level, message, values) of the vehicle status (values are strings).

    ``core`` the :class:`mp3_sim.stepper.Stepper`, ``run`` its
    :class:`mp3_sim.run_control.RunControl`, ``received``/``lost`` the input message counts,
    ``achieved_rtf`` the measured real-time factor (NaN when not measurable).
    """
    status = 'paused' if run.paused and not core.stopped else core.status
    behind = run.rtf > 0 and achieved_rtf < 0.9 * run.rtf
    values = {
        'sim_time_s': f'{core.t:.6f}', 'status': status, 'reason': core.reason,
        'steps': str(core.steps), 'speed_mps': f'{core.speed():.6g}',
        'roll_rad': f'{core.value("phi"):.6g}', 'steer_rad': f'{core.value("delta"):.6g}',
        'steering_torque_nm': f'{core.u[0]:.6g}', 'drive_force_n': f'{core.u[1]:.6g}',
        'dropped_steering_torque': str(core.dropped['steering_torque']),
        'dropped_drive_force': str(core.dropped['drive_force']),
        'inputs_received': str(received), 'lost_inputs': str(lost),
        'stale_inputs': ','.join(run.stale),
        'overruns': str(run.overruns),
        'real_time_factor_target': f'{run.rtf:g}',
        'real_time_factor_achieved': f'{achieved_rtf:.3g}',
        'lockstep_waiting_for': ','.join(run.waiting_for()),
    }
    notes = []
    if any(core.dropped.values()) or lost:
        notes.append(f'{sum(core.dropped.values())} bad inputs dropped, {lost} lost')
    if run.stale:
        notes.append(f'stale input ({", ".join(run.stale)}): decaying to zero')
    if behind and not run.paused:
        notes.append(f'behind real time: achieved real-time factor '
                     f'{achieved_rtf:.3g} of {run.rtf:g}')
    level = 2 if core.stopped else 1 if notes else 0
    message = core.reason if core.stopped else '; '.join([status] + notes)
    return level, message, values


def diagnostic_array(name: str, hardware_id: str, level: int, message: str,
                     values: Mapping[str, str], stamp: Time) -> DiagnosticArray:
    """DiagnosticArray of one status (``values`` a dict of strings)."""
    st = DiagnosticStatus(level=bytes([level]), name=name, hardware_id=hardware_id,
                          message=message,
                          values=[KeyValue(key=k, value=v) for k, v in values.items()])
    arr = DiagnosticArray(status=[st])
    arr.header.stamp = stamp
    return arr
