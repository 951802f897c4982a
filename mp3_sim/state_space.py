# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The linearization of a model at an operating point, with its names: :class:`Linearization`.

``Model.linearize`` returns one. It unpacks as the pair it used to be (``A, B =
model.linearize(x)``), carries the state and input names and the operating point, and converts
to a python-control ``StateSpace`` (:meth:`Linearization.to_statespace`) where python-control is
installed (it is not a dependency of this package).
"""

from typing import Any, Iterator, Optional, Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray


class Linearization:
    """x' ~ A dx + B du about an operating point (x, z, u) of a model.

    Attributes
    ----------
    A : numpy.ndarray, shape (nx, nx)
        State matrix (1/s and the units of the state ratios), contact loads eliminated.
    B : numpy.ndarray, shape (nx, nu)
        Input matrix (per N m, per N).
    state_names, input_names : list of str
        Names of the rows/columns of A and the columns of B (``Model.state_names``,
        ``Model.input_names``).
    x : numpy.ndarray, shape (nx,)
        The operating point's state; ``z`` (nz,) its contact loads (N), ``u`` (nu,) its
        inputs, ``diss`` the dissipation switch.

    Examples
    --------
    >>> import numpy as np
    >>> lin = Linearization(np.array([[0.0, 1.0], [-4.0, 0.0]]), np.array([[0.0], [1.0]]),
    ...                     ['q', 'q_dot'], ['torque'], np.zeros(2))
    >>> a, b = lin                      # unpacks as the (A, B) pair
    >>> lin
    Linearization(2 states, 1 input: q, q_dot; torque)
    >>> np.allclose(abs(lin.eigenvalues().imag), 2.0)   # omega = sqrt(4) rad/s
    True
    """

    def __init__(self, A: ArrayLike, B: ArrayLike, state_names: Sequence[str],
                 input_names: Sequence[str], x: ArrayLike, z: Optional[ArrayLike] = None,
                 u: Optional[ArrayLike] = None, diss: float = 1.0) -> None:
        """Store the matrices, their names and the operating point."""
        self.A = np.asarray(A, float)
        self.B = np.asarray(B, float)
        self.state_names = list(state_names)
        self.input_names = list(input_names)
        if self.A.shape != (len(self.state_names),) * 2 or self.B.shape != (
                len(self.state_names), len(self.input_names)):
            raise ValueError(f'A {self.A.shape} and B {self.B.shape} do not match '
                             f'{len(self.state_names)} states and {len(self.input_names)} '
                             'inputs')
        self.x = np.asarray(x, float)
        self.z = np.zeros(0) if z is None else np.asarray(z, float)
        self.u = np.zeros(len(self.input_names)) if u is None else np.asarray(u, float)
        self.diss = float(diss)

    # the (A, B) pair it used to be
    def __iter__(self) -> Iterator[NDArray[np.float64]]:
        """Yield A, then B (``A, B = model.linearize(x)``)."""
        yield self.A
        yield self.B

    def __len__(self) -> int:
        """Return 2: the pair (A, B)."""
        return 2

    def __getitem__(self, index: int) -> NDArray[np.float64]:
        """Return A (0) or B (1)."""
        return (self.A, self.B)[index]

    def __repr__(self) -> str:
        """Sizes and names, short."""
        nx, nu = len(self.state_names), len(self.input_names)
        names = ', '.join(self.state_names[:6]) + (', ...' if nx > 6 else '')
        return (f'Linearization({nx} state{"s" * (nx != 1)}, {nu} input{"s" * (nu != 1)}: '
                f'{names}; {", ".join(self.input_names)})')

    def eigenvalues(self) -> NDArray[np.complex128]:
        """Eigenvalues of A (1/s), as numpy gives them."""
        return np.linalg.eigvals(self.A)

    def to_statespace(self) -> Any:
        """Return a python-control ``StateSpace`` (outputs: every state, D = 0).

        Needs python-control (``pip install control``), which this package does not depend
        on; without it, an ``ImportError`` says so.
        """
        try:
            import control
        except ImportError as exc:
            raise ImportError('Linearization.to_statespace needs python-control '
                              '(pip install control); it is not a dependency of '
                              'mp3_stability') from exc
        nx = len(self.state_names)
        return control.ss(self.A, self.B, np.eye(nx), np.zeros((nx, len(self.input_names))),
                          states=self.state_names, inputs=self.input_names,
                          outputs=list(self.state_names))
