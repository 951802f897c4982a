# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The paper's whole study (Sponziello, Frendo & Guiggiani 2008, Figs. 4-13) and more.

``run_study(out_dir)`` computes, with the shipped ``mp3`` and ``scooter_2w``:

* steady turns at R = 13 m (Figs. 4-5: roll, steer, steering torque against speed);
* eigenvalues against speed in straight running (Figs. 6-7), with the three-wheeler's
  steering damping doubled (Figs. 8-9), and in steady turns at R = 100 m (Figs. 10-11) and
  R = 13 m (Figs. 12-13), all with the simplified models, as the paper, drawn per mode;
* root loci (real against imaginary part, speed as colour) of every case;
* the same figures with the paper's full 14-DOF models (``full``: rigid frame, rider fixed;
  the paper's announced future work), and phasor diagrams of the weave and wobble mode
  shapes; every figure's title and caption name its variant and each vehicle's degrees of
  freedom (:meth:`Study.label`);

and writes PNG figures, a CSV file behind every figure, a Markdown and an HTML report (figures
inline) whose table checks each of the paper's conclusions with our numbers
(mp3_analysis.study.claims), and an MCAP file of the results that Foxglove opens.

Modules: ``sweeps`` (computations), ``figures``, ``claims`` (the checks as rows), ``report``.
Further report pages come in through ``run_study(..., pages=...)``: callables
``page(study) -> (title, markdown text)`` (the type :data:`Page`) that may add figures with
``mp3_analysis.study.figures.save``. The `study` command passes the validation and
robustness pages (mp3_analysis.cli.study), so this package imports neither.
"""

import math
import time
from collections.abc import Callable, Sequence

from mp3_analysis.study.steering_torque_figure import steering_torque_parts_figure
from mp3_analysis.study import claims, figures, report
from mp3_analysis.study.claims import ClaimRow
from mp3_analysis.study.sweeps import Overrides, Study, turn_speed_limit, VEHICLES
from mp3_sim.model import Compiled

__all__ = ['Page', 'Study', 'run_study', 'turn_speed_limit']

DAMPED = claims.DAMPED

#: An extra report page: ``page(study) -> (title, markdown text)``.
Page = Callable[[Study], tuple[str, str]]


def _steering_torque_parts(st: Study, variant: str) -> None:
    """Companion to Fig. 5: the steady steering torque at R = 13 m split into its parts."""
    trims = {label: st.trims(name, variant, 13.0) for name, label in VEHICLES}
    suffix = '' if variant == 'simplified' else '_full'
    caption = steering_torque_parts_figure(trims, st.out,
                                           stem=f'fig05b_steering_torque_parts{suffix}')
    st.figures.append((f'fig05b_steering_torque_parts{suffix}.png', caption))


def _paper_figures(st: Study) -> None:
    """Figs. 4-13 with the simplified models, their root loci and mode shapes."""
    st.log('steady turns, R = 13 m (Figs. 4-5)')
    figures.turn_states(st, 'simplified')
    _steering_torque_parts(st, 'simplified')
    st.log('straight running (Figs. 6-9)')
    cases: tuple[tuple[tuple[str, str], float, Overrides, str], ...] = (
        (('06', '07'), math.inf, None, 'straight'),
        (('08', '09'), math.inf, DAMPED, 'straight_damping2x'),
        (('10', '11'), 100.0, None, 'R100'), (('12', '13'), 13.0, None, 'R13'))
    for numbers, radius, ov, tag in cases:
        if not math.isinf(radius):
            st.log(f'steady turns R = {radius:g} m (Figs. {numbers[0]}-{numbers[1]})')
        figures.eigen_pair(st, numbers, radius, 'simplified',
                           (f'Fig. {int(numbers[0])}', f'Fig. {int(numbers[1])}'),
                           overrides_3w=ov)
        figures.root_locus(st, f'locus_{tag}_simplified', radius, 'simplified',
                           overrides_3w=ov)
    figures.mode_shapes(st, 20.0, variant='simplified')


def _full_figures(st: Study) -> None:
    """Draw the same with the full 14-DOF models (beyond the paper)."""
    st.log('full 14-DOF models (beyond the paper)')
    figures.turn_states(st, 'full')
    _steering_torque_parts(st, 'full')
    for numbers, radius, tag in ((('06_full', '07_full'), math.inf, 'straight'),
                                 (('10_full', '11_full'), 100.0, 'R100'),
                                 (('12_full', '13_full'), 13.0, 'R13')):
        n0, n1 = (n.split('_')[0] for n in numbers)
        figures.eigen_pair(st, numbers, radius, 'full',
                           (f'Fig. {int(n0)} full', f'Fig. {int(n1)} full'))
        figures.root_locus(st, f'locus_{tag}_full', radius, 'full')
    figures.mode_shapes(st, 20.0, variant='full')


def run_study(out_dir: str = 'results', *, quick: bool = False, full: bool = True,
              log: Callable[[str], object] | None = None, pages: Sequence[Page] = (),
              compiled: Compiled = 'auto') -> list[ClaimRow]:
    """Run the whole study into ``out_dir``; return the list of checks (claims rows).

    ``pages``: extra report pages, callables ``page(study) -> (title, markdown)``;
    ``compiled``: as :class:`mp3_sim.model.Model` (default: C where a compiler exists).
    """
    import matplotlib
    matplotlib.use('Agg')
    t0 = time.perf_counter()
    st = Study(out_dir, quick=quick, log=log, compiled=compiled)
    _paper_figures(st)
    if full:
        _full_figures(st)
    rows = claims.conclusions(st, 'simplified')
    texts = [page(st) for page in pages]
    report.write(st, rows, time.perf_counter() - t0, pages=texts)
    st.log(f'study written to {out_dir}/ in {time.perf_counter() - t0:.0f} s '
           f'({len(st.figures)} figures)')
    return rows
