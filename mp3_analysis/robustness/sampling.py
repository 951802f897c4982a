# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The sample matrix of a study: Sobol (Saltelli), Latin hypercube or uniform random (no Dask).

The matrix is a pure function of (method, parameters, number of rows, seed), so a resumed run
and every worker count see the same samples. Sobol uses SALib's Saltelli scheme without
second-order terms: N base samples give N (D + 2) rows for D parameters, from which
:func:`SALib.analyze.sobol.analyze` estimates first-order and total indices.
"""

import math
import warnings
from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray
from SALib.sample import latin, sobol

from mp3_analysis.robustness.space import METHODS, Parameter, group_count, salib_problem
from mp3_sim.errors import InputError


#: Below this many base samples per factor the runner groups the parameters by family...
MIN_BASE = 32
#: ...when there are more parameters than this (a chosen few stay one index each).
MAX_UNGROUPED = 24


def use_groups(mode: str, method: str, samples: int, params: Sequence[Parameter]) -> bool:
    """Decide ``--groups auto|family|none``: Sobol by families when samples are too few.

    With D parameters a Saltelli design needs N (D + 2) rows; a full space (hundreds of
    parameters) at a thousand rows leaves N of a few, and no index. Families (the vehicle part
    of each key, :func:`space.family`) make G factors instead, G of order twenty; ``auto``
    groups only a space of more than :data:`MAX_UNGROUPED` parameters.
    """
    if method != 'sobol' or mode == 'none':
        return False
    if mode == 'family':
        return True
    return len(params) > MAX_UNGROUPED and samples < MIN_BASE * (len(params) + 2)


def rows_for(method: str, samples: int, n_params: int) -> int:
    """Return the number of rows for ``--samples`` (Sobol: rounded up to a multiple of D + 2).

    ``n_params`` is the number of Sobol factors (parameters, or families when grouped).
    """
    if samples < 1:
        raise InputError(f'--samples {samples}: need at least 1 sample')
    if method == 'sobol':
        return math.ceil(samples / (n_params + 2)) * (n_params + 2)
    return samples


def sample_matrix(method: str, params: Sequence[Parameter], samples: int, seed: int,
                  groups: bool = False) -> NDArray[np.float64]:
    """Return the (rows, D) matrix of parameter values, in the parameters' units.

    Parameters
    ----------
    method : str
        'sobol', 'lhs' or 'random'.
    params : list of Parameter
    samples : int
        requested rows (Sobol: rounded up to N (D + 2), see :func:`rows_for`).
    seed : int
    groups : bool
        Sobol by families (:func:`use_groups`): N (G + 2) rows for G families.

    Returns
    -------
    numpy.ndarray
        shape (rows, len(params)); row i is sample i.
    """
    if method not in METHODS:
        raise InputError(f"--method {method}: use one of {', '.join(METHODS)}")
    factors = group_count(params, groups)
    rows = rows_for(method, samples, factors)
    problem = salib_problem(params, groups)
    if method == 'sobol':
        base = rows // (factors + 2)
        with warnings.catch_warnings():
            # SALib warns when N is not a power of 2 (the runner says so once, on one line)
            warnings.simplefilter('ignore')
            x = sobol.sample(problem, base, calc_second_order=False, seed=seed)
    elif method == 'lhs':
        x = latin.sample(problem, rows, seed=seed)
    else:
        rng = np.random.default_rng(seed)
        lo = np.array([p.low for p in params])
        hi = np.array([p.high for p in params])
        x = lo + (hi - lo) * rng.random((rows, len(params)))
    return np.asarray(x, dtype=float)
