# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Linearization at one operating point, with eigenvalues and mode names (no ROS).

What the simulator node's ``~/linearize`` service answers (``mp3_sim.ros.simulator_node``,
typed ``mp3_stability_interfaces/srv/Linearize``): either the running simulation's current
state (:func:`at_current_state`, refined to the steady state at its speed and yaw rate when
it is close to one) or the steady state at a given speed and radius (:func:`at_steady_state`,
the trim continuation of :func:`mp3_sim.trim.sweep`, as ``mp3-stability eigen`` computes it).

Mode names come from a *namer* ``namer(model, lam, vec) -> list[str]``, a pure function of one
point's eigen-decomposition (conjugates share a name): by default
:func:`mp3_sim.modes.name_roots`, the names every sweep gives the same roots; with
``namer=None`` every name is ''. The decomposition here is :func:`numpy.linalg.eig` sorted by
``|lambda|`` then by decreasing imaginary part (the order of :func:`mp3_sim.modes.eigen`).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
import math
from typing import TYPE_CHECKING, Any, Callable, Optional

import numpy as np
from numpy.typing import ArrayLike, NDArray

from mp3_sim.errors import InputError
from mp3_sim.modes import name_roots
from mp3_sim.trim import TrimResult, newton, sweep

if TYPE_CHECKING:
    from mp3_sim.model import Model
    from mp3_sim.stepper import Stepper

#: ``namer(model, lam, vec)``: one mode name per eigenvalue ``lam[i]`` (eigenvector
#: ``vec[:, i]``), the same name for both members of a complex pair.
ModeNamer = Callable[['Model', NDArray[np.complex128], NDArray[np.complex128]], Sequence[str]]

#: The ROS type the fields of :func:`modal_analysis_fields` encode.
MODAL_ANALYSIS_TYPE = 'mp3_stability_interfaces/msg/ModalAnalysis'

#: A state within this much roll and steer (rad) of the trim at its speed and yaw rate is
#: replaced by that trim (the simulator near a steady state).
NEAR_STEADY_RAD = 0.05


@dataclass
class OperatingPointAnalysis:
    """One linearized operating point (SI units, radians; names as the model's).

    ``radius_m`` is ``inf`` for straight running; ``a`` is (nx, nx), ``b`` (nx, nu);
    ``eigenvalues`` (1/s) is sorted by ``|lambda|``, ``modes`` names each of them.
    """

    model_name: str
    speed_mps: float
    radius_m: float
    yaw_rate_rps: float
    trimmed: bool
    trim_residual: float
    note: str
    state_names: list[str]
    state: NDArray[np.float64]
    algebraic_names: list[str]
    algebraic: NDArray[np.float64]
    input_names: list[str]
    inputs: NDArray[np.float64]
    a: NDArray[np.float64]
    b: NDArray[np.float64]
    eigenvalues: NDArray[np.complex128] = field(default_factory=lambda: np.zeros(0, complex))
    modes: list[str] = field(default_factory=list)


def eigen_sorted(a: NDArray[np.float64]) -> tuple[NDArray[np.complex128], NDArray[np.complex128]]:
    """Eigenvalues and eigenvectors of ``a``, sorted by ``|lambda|`` then by ``-Im lambda``.

    >>> lam, _vec = eigen_sorted(np.array([[0.0, 1.0], [-4.0, 0.0]]))
    >>> [complex(round(v.real, 12), round(v.imag, 12)) for v in lam]
    [2j, -2j]
    """
    lam, vec = np.linalg.eig(a)
    order = np.lexsort((-lam.imag, np.abs(lam)))
    return lam[order], vec[:, order]


def _analysis(model: Model, x: ArrayLike, z: ArrayLike, u: ArrayLike,
              namer: Optional[ModeNamer], **point: Any) -> OperatingPointAnalysis:
    """Linearize ``model`` at (x, z, u); ``point`` holds the descriptive fields."""
    zz = z if model.nz else None
    a, b = model.linearize(x, zz, u)    # a bare (A, B) or a named result that unpacks so
    a, b = np.asarray(a, float), np.asarray(b, float)
    lam, vec = eigen_sorted(a)
    names = list(namer(model, lam, vec)) if namer is not None else [''] * lam.size
    if len(names) != lam.size:
        raise ValueError(f'the mode namer gave {len(names)} names for {lam.size} eigenvalues')
    return OperatingPointAnalysis(
        model_name=model.name, state_names=list(model.state_names), state=np.array(x, float),
        algebraic_names=list(model.defn.z_names) if model.nz else [],
        algebraic=np.array(z if model.nz else [], float),
        input_names=list(model.input_names), inputs=_full_inputs(model, u), a=a, b=b,
        eigenvalues=lam, modes=names, **point)


def _full_inputs(model: Model, u: ArrayLike) -> NDArray[np.float64]:
    """``u`` padded with zeros to the model's inputs (a trim gives steering and drive only)."""
    out = np.zeros(model.nu)
    uu = np.asarray(u, float)
    out[:min(uu.size, model.nu)] = uu[:model.nu]
    return out


def at_steady_state(model: Model, speed: float, radius: float = math.inf,
                    namer: Optional[ModeNamer] = name_roots) -> OperatingPointAnalysis:
    """Trim ``model`` at ``speed`` (m/s) on ``radius`` (m; inf = straight) and linearize.

    The trim is :func:`mp3_sim.trim.sweep` at one speed (continuation from straight running),
    so the eigenvalues are those of ``mp3-stability eigen`` at that speed. Raises InputError
    when the trim does not converge.

    >>> from mp3_sim.model import Model
    >>> from mp3_sim.vehicle_params import load_vehicle
    >>> model = Model(load_vehicle('scooter_2w'), 'simplified', compiled=False)
    >>> op = at_steady_state(model, 10.0)
    >>> op.trimmed, op.a.shape == (model.nx, model.nx), len(op.modes) == op.eigenvalues.size
    (True, True, True)
    >>> sorted({name for name in op.modes} & {'capsize', 'weave', 'wobble'})
    ['capsize', 'weave', 'wobble']
    """
    if not (math.isfinite(speed) and speed > 0):
        raise InputError(f'{speed!r} m/s: the speed must be > 0', where='speed')
    if radius == 0 or (math.isfinite(radius) and abs(radius) < 2.0) or math.isnan(radius):
        raise InputError(f'{radius!r} m: use |radius| >= 2 m, or 0 for straight',
                         where='radius')
    tr = sweep(model, [speed], radius)[0]
    if not tr.converged:
        raise InputError(f'no steady state at {speed:g} m/s on radius {radius:g} m '
                         f'(residual {tr.residual:.3g})', where='trim')
    return _analysis(model, tr.x, tr.z, tr.u, namer, speed_mps=float(speed),
                     radius_m=float(radius), yaw_rate_rps=tr.yaw_rate, trimmed=True,
                     trim_residual=float(tr.residual),
                     note='steady state trimmed by continuation (mp3_sim.trim.sweep)')


def _refined(model: Model, speed: float, radius: float, x: NDArray[np.float64],
             z: NDArray[np.float64], u: NDArray[np.float64]) -> TrimResult | None:
    """Return the trim near (x, z, u) at ``speed`` and ``radius``, or None when not near one."""
    if speed <= 0.1:
        return None
    tr = newton(model, speed, radius, x, z if model.nz else np.zeros(0), u)
    near = (tr.converged
            and abs(tr.value('phi') - x[model.index('phi')]) < NEAR_STEADY_RAD
            and abs(tr.value('delta') - x[model.index('delta')]) < NEAR_STEADY_RAD)
    return tr if near else None


def at_current_state(stepper: Stepper,
                     namer: Optional[ModeNamer] = name_roots) -> OperatingPointAnalysis:
    """Linearize the running simulation ``stepper`` (:class:`mp3_sim.stepper.Stepper`) now.

    When the state is near a steady state (the trim Newton at the current speed and yaw rate
    converges within 0.05 rad of the roll and steer), the refined steady state is used and
    ``trimmed`` is true; otherwise the instantaneous state, with ``trimmed`` false.
    """
    m = stepper.model
    _pose, x, z = (np.array(p) for p in stepper.parts())
    u = np.array(stepper.u, float)
    speed = stepper.speed()
    r = stepper.value('r')
    radius = math.inf if abs(r) < 1e-9 or abs(speed / r) > 1e5 else speed / r
    tr = _refined(m, speed, radius, x, z, u)
    if tr is None:
        return _analysis(m, x, z, u, namer, speed_mps=_speed(m, x), radius_m=radius,
                         yaw_rate_rps=float(x[m.index('r')]), trimmed=False,
                         trim_residual=0.0, note='linearized at the instantaneous state')
    return _analysis(m, tr.x, tr.z, _full_inputs(m, tr.u), namer, speed_mps=_speed(m, tr.x),
                     radius_m=radius, yaw_rate_rps=tr.yaw_rate, trimmed=True,
                     trim_residual=float(tr.residual),
                     note='refined to the steady state at the current speed and yaw rate '
                          '(mp3_sim.trim.newton), then linearized')


def _speed(model: Model, x: NDArray[np.float64]) -> float:
    """Ground speed of the rear contact, hypot(u, v) (m/s)."""
    return float(math.hypot(x[model.index('u')], x[model.index('v')]))


def damping_ratio(lam: complex) -> float:
    """Damping ratio ``-Re(lambda) / |lambda|`` (dimensionless); 0 for ``lambda = 0``.

    >>> damping_ratio(complex(-3.0, 4.0))
    0.6
    """
    mag = abs(lam)
    return 0.0 if mag == 0 else -lam.real / mag


def eigenvalue_fields(lam: complex, mode: str, branch: str = '') -> dict[str, Any]:
    """Fields of one ``mp3_stability_interfaces/msg/Eigenvalue`` (docs/contracts.md).

    >>> f = eigenvalue_fields(complex(-1.0, 2 * math.pi), 'weave')
    >>> round(f['frequency'], 12), f['mode'], f['branch']
    (1.0, 'weave', '')
    """
    lam = complex(lam)
    return {'re': float(lam.real), 'im': float(lam.imag),
            'frequency': abs(lam.imag) / (2 * math.pi), 'damping_ratio': damping_ratio(lam),
            'mode': str(mode), 'branch': str(branch)}


def _radius_field(radius: float) -> float:
    """Return the messages' radius: 0 for straight running (inf), else the radius (m)."""
    return 0.0 if math.isinf(radius) else float(radius)


def from_trim(trim: TrimResult, eigenvalues: ArrayLike, modes: Sequence[str],
              note: str = '') -> OperatingPointAnalysis:
    """Return the :class:`OperatingPointAnalysis` of a :class:`mp3_sim.trim.TrimResult`.

    Its eigenvalues (1/s) and mode names were found elsewhere (a sweep); A and B are empty.
    """
    m = trim.model
    return OperatingPointAnalysis(
        model_name=m.name, speed_mps=float(trim.speed), radius_m=float(trim.radius),
        yaw_rate_rps=trim.yaw_rate, trimmed=bool(trim.converged),
        trim_residual=float(trim.residual), note=note, state_names=list(m.state_names),
        state=np.array(trim.x, float),
        algebraic_names=list(m.defn.z_names) if m.nz else [],
        algebraic=np.array(trim.z if m.nz else [], float), input_names=list(m.input_names),
        inputs=_full_inputs(m, trim.u), a=np.zeros((0, 0)), b=np.zeros((0, 0)),
        eigenvalues=np.asarray(eigenvalues, complex), modes=list(modes))


def modal_analysis_fields(res: OperatingPointAnalysis, *, vehicle: str, variant: str,
                          stamp_ns: int = 0, steady: Optional[bool] = None,
                          target_speed: float = 0.0,
                          branches: Optional[Sequence[str]] = None) -> dict[str, Any]:
    """Fields of a ``mp3_stability_interfaces/msg/ModalAnalysis`` of ``res`` (nested dicts).

    ``stamp_ns`` is the header stamp (ns; the simulated time), ``steady`` defaults to
    ``res.trimmed``, ``branches`` labels each eigenvalue's sweep branch (default ''). Raises
    ValueError when a number is not finite (nothing non-finite is published or written).
    """
    labels = [str(b) for b in branches] if branches is not None else [''] * len(res.modes)
    stamp_ns = int(stamp_ns)
    fields = {
        'header': {'stamp': {'sec': stamp_ns // 1_000_000_000,
                             'nanosec': stamp_ns % 1_000_000_000}, 'frame_id': ''},
        'vehicle': str(vehicle), 'model': f'{variant} ({res.model_name})',
        'speed': float(res.speed_mps), 'target_speed': float(target_speed),
        'radius': _radius_field(res.radius_m),
        'steady': bool(res.trimmed if steady is None else steady), 'note': res.note,
        'steady_state': {
            'speed': float(res.speed_mps), 'radius': _radius_field(res.radius_m),
            'yaw_rate': float(res.yaw_rate_rps), 'trimmed': bool(res.trimmed),
            'trim_residual': float(res.trim_residual),
            'state_names': list(res.state_names), 'state': [float(v) for v in res.state],
            'algebraic_names': list(res.algebraic_names),
            'algebraic': [float(v) for v in res.algebraic],
            'input_names': list(res.input_names), 'inputs': [float(v) for v in res.inputs]},
        'eigenvalues': [eigenvalue_fields(lam, mode, branch)
                        for lam, mode, branch in zip(res.eigenvalues, res.modes, labels)],
    }
    _check_finite(fields)
    return fields


def _check_finite(obj: object, where: str = 'ModalAnalysis') -> None:
    """Raise ValueError naming the first non-finite number in nested dicts and lists."""
    if isinstance(obj, float) and not math.isfinite(obj):
        raise ValueError(f'{where} is {obj!r}: not finite')
    if isinstance(obj, dict):
        for key, val in obj.items():
            _check_finite(val, f'{where}.{key}')
    elif isinstance(obj, list):
        for i, val in enumerate(obj):
            _check_finite(val, f'{where}[{i}]')
