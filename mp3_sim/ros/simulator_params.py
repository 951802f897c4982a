# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The simulator node's parameters: declared, typed and checked (table: docs/contracts.md)."""

from typing import Any

from mp3_sim.model import VARIANTS
from mp3_sim.ros.node_common import one_of, Params
from mp3_sim.stepper import MAX_FORCE, MAX_TORQUE


def read_parameters(p: Params) -> dict[str, Any]:
    """Declare and check every parameter; return {name: value} (``limits`` a pair)."""
    dt = p.get('dt', 0.001, float, lo=1e-5, hi=0.01, accepted='1e-5 .. 0.01 s',
               description='RK4 step (s)')
    return {
        'vehicle': p.get('vehicle', 'mp3', str, bool, 'a vehicle name or path'),
        'overrides': p.get('overrides', [], 'str_list',
                           description='key=value overrides of the vehicle file'),
        'model': p.get('model', 'full', str, one_of(*VARIANTS),
                       ', '.join(VARIANTS)),
        'dt': dt,
        'publish_rate': p.get('publish_rate', 100.0, float, lo=1e-3, hi=1.0 / dt,
                              accepted=f'1e-3 .. 1/dt = {1.0 / dt:g} Hz'),
        'real_time_factor': p.get('real_time_factor', 1.0, float, lo=0.0, hi=1000.0,
                                  accepted='0 .. 1000 (0: as fast as possible)',
                                  live=True),
        'initial_speed': p.get('initial_speed', 10.0, float, lo=0.5, hi=100.0,
                               accepted='0.5 .. 100 m/s'),
        'compiled': p.get('compiled', True, bool, description='RK4 loop in C (cached)'),
        'compiled_model': p.get('compiled_model', False, bool,
                                description='outputs and linearization in C (cached)'),
        'max_roll': p.get('max_roll', 1.2, float, lo=0.01, hi=1.57,
                          accepted='0.01 .. 1.57 rad', live=True),
        'max_steer': p.get('max_steer', 1.2, float, lo=0.01, hi=1.57,
                           accepted='0.01 .. 1.57 rad', live=True),
        'limits': (p.get('max_steering_torque', MAX_TORQUE, float, lo=1e-3, hi=1e4,
                         accepted='1e-3 .. 1e4 N m', live=True),
                   p.get('max_drive_force', MAX_FORCE, float, lo=1e-3, hi=1e6,
                         accepted='1e-3 .. 1e6 N', live=True)),
        'start_paused': p.get('start_paused', False, bool),
        'diagnostics_period': p.get('diagnostics_period', 1.0, float, lo=0.01, hi=3600.0,
                                    accepted='0.01 .. 3600 s', live=True),
        'max_catch_up': p.get('max_catch_up', 5, int, lo=1, hi=1000,
                              accepted='1 .. 1000 publish periods', live=True),
        'input_timeout': p.get('input_timeout', 0.5, float, lo=0.0, hi=3600.0,
                               accepted='0 (off) .. 3600 s of sim time', live=True),
        'lockstep_inputs': p.get('lockstep_inputs', [], 'str_list',
                                 description='source nodes waited for at rate 0'),
        'lockstep_timeout': p.get('lockstep_timeout', 10.0, float, lo=0.1, hi=3600.0,
                                  accepted='0.1 .. 3600 s (wall)', live=True),
    }
