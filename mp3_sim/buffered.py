# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""CasADi functions called through their buffer interface: no DM conversion per call.

Calling a ``casadi.Function`` with numpy arrays converts every argument to a DM and every
result back, which costs far more than evaluating the compiled code: for the full
three-wheeler the state derivative takes ~4 us through the buffer and ~55 us through the
ordinary call, its Jacobians ~28 us against ~90 us (docs/numerics.md). The same compiled code
or virtual-machine instructions are evaluated, so the numbers are bit for bit the same.
"""

from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray


class BufferedFunction:
    """One ``casadi.Function`` with dense inputs, evaluated in preallocated buffers.

    Not thread-safe: the buffers are reused by every call, so keep one per thread.
    """

    def __init__(self, function: Any) -> None:
        """Allocate the inputs (dense vectors) and the outputs' nonzeros, bind the buffer."""
        self.function = function
        for i in range(function.n_in()):
            if not function.sparsity_in(i).is_dense():
                raise ValueError(f'{function.name()}: input {i} is not dense')
        self._buffer, self._evaluate = function.buffer()
        self._args = [np.zeros(function.nnz_in(i)) for i in range(function.n_in())]
        self._nonzeros = [np.zeros(function.nnz_out(i)) for i in range(function.n_out())]
        for i, arg in enumerate(self._args):
            self._buffer.set_arg(i, arg.data)
        for i, res in enumerate(self._nonzeros):
            self._buffer.set_res(i, res.data)
        # where each output's nonzeros go in its dense (rows, cols) array, C order
        self._scatter: list[tuple[tuple[int, int], NDArray[np.int_], bool]] = []
        for i in range(function.n_out()):
            sp = function.sparsity_out(i)
            rows, cols = (np.asarray(a, int) for a in sp.get_triplet())
            self._scatter.append(((sp.size1(), sp.size2()), rows * sp.size2() + cols,
                                  sp.is_dense() and sp.size2() == 1))

    def evaluate(self, *args: ArrayLike) -> list[NDArray[np.float64]] | None:
        """Evaluate; return fresh dense arrays (a dense column output as a 1-D vector).

        Parameters
        ----------
        *args : array_like
            One per input, each with exactly that input's number of elements.

        Returns
        -------
        list of numpy.ndarray, or None
            None when an argument has another size (a scalar is not broadcast): the caller
            then uses the ordinary call, which reports the mismatch as CasADi does.
        """
        if len(args) != len(self._args):
            return None
        for dst, arg in zip(self._args, args):
            flat = np.ravel(arg)
            if flat.size != dst.size:
                return None
            dst[:] = flat
        self._evaluate()
        out = []
        for nz, (shape, flat, column) in zip(self._nonzeros, self._scatter):
            if column:
                out.append(nz.copy())
                continue
            dense = np.zeros(shape)
            dense.flat[flat] = nz
            out.append(dense)
        return out
