# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Backend dispatch: one implementation for floats, NumPy arrays and CasADi SX/MX.

Model code is written once against an ``ops`` namespace and runs unchanged on

* Python floats and NumPy arrays (vectorised, elementwise, broadcasting as NumPy does), and
* CasADi ``SX`` / ``MX`` / ``DM`` (the result is an expression the caller can differentiate,
  ``jacobian`` or compile).

Usage::

    from mp3_sim.symbolic import ops_for

    def trail(fz, alpha, p):
        ops = ops_for(fz, alpha)           # picks the backend from the arguments
        return p * ops.cos(ops.atan(alpha)) * ops.smooth_abs(fz, 1.0)

Rules for code written against ``ops``:

* Never branch in Python (``if x > 0``) on a value that could be symbolic; use
  ``ops.if_else(cond, a, b)`` (NumPy: ``np.where``; CasADi: ``ca.if_else``, both branches are
  evaluated, so keep both finite) or, better for gradients, a smooth function
  (``ops.smooth_abs``, ``ops.smooth_sign``, ``ops.smooth_max``).
* Comparisons (``x > 0``) and arithmetic operators work on every backend, as do Python
  numbers mixed with any of them.
* 3-vectors are passed as anything indexable by 0, 1, 2 (tuple, list, NumPy array of shape
  (3,) or (3, N), CasADi column); ``ops.vec`` builds the backend's native vector and
  ``dot``/``cross``/``norm`` work on components.

Names provided by every backend: ``sin cos tan atan atan2 sqrt exp log tanh fabs sign fmax
fmin if_else``, and the helpers ``smooth_abs smooth_sign smooth_max smooth_min vec dot cross
norm``, the constant ``pi``, and ``symbolic`` (True for CasADi).
"""

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

_ca: Any    # the casadi module, or None without it (casadi ships no type information)
try:  # CasADi is a hard dependency of the models, but plain numeric use must not need it.
    import casadi as _ca
except ImportError:  # pragma: no cover - casadi is in requirements.txt
    _ca = None

#: a value of any backend: float, numpy array, CasADi SX/MX/DM (no common static type)
Value = Any

__all__ = ['CASADI', 'NUMPY', 'is_symbolic', 'ops_for']


class _Backend:
    """Common helpers built on the primitive functions of a backend."""

    pi = math.pi
    symbolic = False
    name = 'base'
    # each backend binds these primitive functions (np.sin, ca.sin, ...) to its own kind
    sin: Any
    cos: Any
    tan: Any
    atan: Any
    atan2: Any
    sqrt: Any
    exp: Any
    log: Any
    tanh: Any
    fabs: Any
    sign: Any
    fmax: Any
    fmin: Any
    if_else: Any
    vec: Any

    # --- smooth replacements for kinks (C-infinity, exact away from |x| << eps) ------------
    def smooth_abs(self, x: Value, eps: float) -> Value:
        """Return sqrt(x^2 + eps^2): |x| rounded off over a width ``eps``; >= eps."""
        return self.sqrt(x * x + eps * eps)

    def smooth_sign(self, x: Value, eps: float) -> Value:
        """Return x / sqrt(x^2 + eps^2): sign(x) for |x| >> eps, linear through 0."""
        return x / self.sqrt(x * x + eps * eps)

    def smooth_max(self, a: Value, b: Value, eps: float) -> Value:
        """Return a smooth max(a, b), exceeding the true max by at most eps/2 (at a == b)."""
        d = a - b
        return 0.5 * (a + b + self.sqrt(d * d + eps * eps))

    def smooth_min(self, a: Value, b: Value, eps: float) -> Value:
        """Return a smooth min(a, b), below the true min by at most eps/2 (at a == b)."""
        d = a - b
        return 0.5 * (a + b - self.sqrt(d * d + eps * eps))

    # --- 3-vectors as components ---------------------------------------------------------
    @staticmethod
    def comps(v: Sequence[Value]) -> tuple[Value, Value, Value]:
        """Return the three components of an indexable 3-vector as a tuple."""
        return (v[0], v[1], v[2])

    def dot(self, a: Sequence[Value], b: Sequence[Value]) -> Value:
        """Return the dot product of two 3-vectors (component-wise, any backend)."""
        return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]

    def cross(self, a: Sequence[Value],
              b: Sequence[Value]) -> tuple[Value, Value, Value]:
        """Return the cross product a x b as a tuple of three components."""
        return (a[1] * b[2] - a[2] * b[1],
                a[2] * b[0] - a[0] * b[2],
                a[0] * b[1] - a[1] * b[0])

    def norm(self, a: Sequence[Value]) -> Value:
        """Return the Euclidean norm of a 3-vector."""
        return self.sqrt(self.dot(a, a))


class _NumpyBackend(_Backend):
    """NumPy backend: floats and arrays, elementwise with broadcasting."""

    name = 'numpy'
    sin = staticmethod(np.sin)
    cos = staticmethod(np.cos)
    tan = staticmethod(np.tan)
    atan = staticmethod(np.arctan)
    atan2 = staticmethod(np.arctan2)
    sqrt = staticmethod(np.sqrt)
    exp = staticmethod(np.exp)
    log = staticmethod(np.log)
    tanh = staticmethod(np.tanh)
    fabs = staticmethod(np.abs)
    sign = staticmethod(np.sign)
    fmax = staticmethod(np.maximum)
    fmin = staticmethod(np.minimum)

    @staticmethod
    def if_else(cond: Value, a: Value, b: Value) -> Value:
        """Return ``a`` where ``cond`` holds, else ``b`` (elementwise, np.where)."""
        return np.where(cond, a, b)

    @staticmethod
    def vec(*components: Value) -> Value:
        """Stack components into an array of shape (n,) or (n, ...) (broadcast first)."""
        return np.stack(np.broadcast_arrays(*[np.asarray(c, dtype=float)
                                              for c in components]))


class _CasadiBackend(_Backend):
    """CasADi backend: SX/MX/DM expressions (elementwise on matrices)."""

    name = 'casadi'
    symbolic = True

    def __init__(self) -> None:
        ca: Any = _ca
        self.sin, self.cos, self.tan = ca.sin, ca.cos, ca.tan
        self.atan, self.atan2 = ca.atan, ca.atan2
        self.sqrt, self.exp, self.log, self.tanh = ca.sqrt, ca.exp, ca.log, ca.tanh
        self.fabs, self.sign = ca.fabs, ca.sign
        self.fmax, self.fmin = ca.fmax, ca.fmin

    @staticmethod
    def if_else(cond: Value, a: Value, b: Value) -> Value:
        """Return ``a`` where ``cond`` holds, else ``b`` (ca.if_else; both are evaluated)."""
        return _ca.if_else(cond, a, b)

    @staticmethod
    def vec(*components: Value) -> Value:
        """Concatenate scalar expressions into a CasADi column vector."""
        return _ca.vertcat(*components)


#: the type of an ``ops`` namespace (annotations: ``ops: Backend``)
Backend = _Backend

NUMPY = _NumpyBackend()
CASADI = _CasadiBackend() if _ca is not None else None
_CASADI_TYPES = (_ca.SX, _ca.MX, _ca.DM) if _ca is not None else ()


def _contains_symbolic(x: object) -> bool:
    if isinstance(x, _CASADI_TYPES):
        return True
    if isinstance(x, (list, tuple)):
        return any(_contains_symbolic(v) for v in x)
    if isinstance(x, np.ndarray) and x.dtype == object:
        return any(_contains_symbolic(v) for v in x.flat)
    return False


def is_symbolic(*args: object) -> bool:
    """Return True if any argument (or element of a list/tuple argument) is a CasADi type."""
    return any(_contains_symbolic(a) for a in args)


def ops_for(*args: object) -> _Backend:
    """Return the backend namespace for the given arguments.

    CasADi if any argument is (or contains, in a list/tuple) an SX, MX or DM; NumPy otherwise
    (floats and arrays). Pass every input that flows into the computation.

    Examples
    --------
    >>> import casadi as ca
    >>> ops_for(0.3, [1.0, 2.0]).name
    'numpy'
    >>> x = ca.SX.sym('x')
    >>> ops = ops_for(1.0, x)
    >>> ops.name, ops.symbolic
    ('casadi', True)
    >>> ca.Function('f', [x], [ops.smooth_abs(x, 1e-3)])(-2.0)
    DM(2)
    """
    # is_symbolic holds only where casadi imported, so CASADI is then never None
    return CASADI if is_symbolic(*args) and CASADI is not None else NUMPY
