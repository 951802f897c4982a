# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The paper's whole study (Sponziello, Frendo & Guiggiani 2008, Figs. 4-13) and more.

``run_study(out_dir)`` computes, with the shipped ``mp3`` and ``scooter_2w``:

* steady turns at R = 13 m (Figs. 4-5: roll, steer, steering torque against speed);
* eigenvalues against speed in straight running (Figs. 6-7), with the three-wheeler's
  steering damping doubled (Figs. 8-9), and in steady turns at R = 100 m (Figs. 10-11) and
  R = 13 m (Figs. 12-13), all with the simplified models, as the paper, drawn per branch;
* root loci (real against imaginary part, speed as colour) of every case;
* the same figures with the full 14-DOF models (the paper's announced future work), and
  phasor diagrams of the weave and wobble mode shapes;

and writes PNG figures, a CSV file behind every figure, a Markdown and an HTML report (figures
inline) whose table checks each of the paper's conclusions with our numbers
(mp3_analysis.study.claims), and an MCAP file of the results that Foxglove opens.

Modules: ``sweeps`` (computations), ``figures``, ``claims`` (the checks as rows), ``report``.
``EXTRA_PAGES`` is the hook for further report pages (e.g. a validation figure): callables
``page(study) -> (title, markdown text)`` that may add figures with
``mp3_analysis.study.figures.save``.
"""

import math
import time

from mp3_analysis import validation_sharp1971
from mp3_analysis.nonlinear.study_page import nonlinear_page
from mp3_analysis.steering_torque_figure import steering_torque_parts_figure
from mp3_analysis.study import claims, figures, report
from mp3_analysis.study.sweeps import Study, turn_speed_limit, VEHICLES

__all__ = ['EXTRA_PAGES', 'Study', 'register', 'run_study', 'turn_speed_limit']

DAMPED = claims.DAMPED


def sharp1971_page(st):
    """Report page: the tyred two-wheeler proven on Sharp (1971) Tables 1-3.

    Writes its figures and CSV files beside the study's; returns ``(title, markdown)``.
    """
    speeds = None if not st.quick else [1.0 + 2.0 * i for i in range(25)]
    text = validation_sharp1971.write_page(st.out, speeds)
    body = text.split('\n', 1)[1] if text.startswith('## ') else text
    return 'Validation: Sharp (1971) standard machine', body


def robustness_page(st):
    """Report page: the small robustness study (Sobol samples of the ranged parameters).

    Minutes of work, so the quick study (tests) leaves it out.
    """
    if st.quick:
        return ('Robustness of the conclusions',
                'Left out of the quick study; `make study` runs it (64 samples).\n')
    # deferred: Dask and SALib take about a second to import, and only this page needs them
    from mp3_analysis.robustness import small as small_robustness
    return small_robustness.study_page(st)


EXTRA_PAGES = [sharp1971_page, robustness_page, nonlinear_page]


def _steering_torque_parts(st, variant):
    """Companion to Fig. 5: the steady steering torque at R = 13 m split into its parts."""
    trims = {label: st.trims(name, variant, 13.0) for name, label in VEHICLES}
    suffix = '' if variant == 'simplified' else '_full'
    caption = steering_torque_parts_figure(trims, st.out, f'fig05b_steering_torque_parts{suffix}')
    st.figures.append((f'fig05b_steering_torque_parts{suffix}.png', caption))


def _paper_figures(st):
    """Figs. 4-13 with the simplified models, their root loci and mode shapes."""
    st.log('steady turns, R = 13 m (Figs. 4-5)')
    figures.turn_states(st, 'simplified')
    _steering_torque_parts(st, 'simplified')
    st.log('straight running (Figs. 6-9)')
    cases = ((('06', '07'), math.inf, None, 'straight'),
             (('08', '09'), math.inf, DAMPED, 'straight_damping2x'),
             (('10', '11'), 100.0, None, 'R100'), (('12', '13'), 13.0, None, 'R13'))
    for numbers, radius, ov, tag in cases:
        if not math.isinf(radius):
            st.log(f'steady turns R = {radius:g} m (Figs. {numbers[0]}-{numbers[1]})')
        figures.eigen_pair(st, numbers, radius, 'simplified',
                           (f'Fig. {int(numbers[0])}', f'Fig. {int(numbers[1])}'), ov)
        figures.root_locus(st, f'locus_{tag}_simplified', radius, 'simplified', ov)
    figures.mode_shapes(st, 20.0, 'simplified')


def _full_figures(st):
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
    figures.mode_shapes(st, 20.0, 'full')


def run_study(out_dir='results', quick=False, full=True, log=None):
    """Run the whole study into ``out_dir``; return the list of checks (claims rows)."""
    import matplotlib
    matplotlib.use('Agg')
    t0 = time.perf_counter()
    st = Study(out_dir, quick=quick, log=log)
    _paper_figures(st)
    if full:
        _full_figures(st)
    rows = claims.conclusions(st, 'simplified')
    pages = [page(st) for page in EXTRA_PAGES]
    report.write(st, rows, time.perf_counter() - t0, pages)
    st.log(f'study written to {out_dir}/ in {time.perf_counter() - t0:.0f} s '
           f'({len(st.figures)} figures)')
    return rows


def register(sub):
    """Add the `study` sub-command."""
    p = sub.add_parser('study', help="the paper's whole study: figures, CSV, report, MCAP")
    p.add_argument('--out', default='results', help='output folder (default results/)')
    p.add_argument('--quick', action='store_true', help='coarse speed grids (for tests)')
    p.add_argument('--no-full', action='store_true', help='skip the full 14-DOF figures')
    p.set_defaults(func=lambda a: (run_study(a.out, a.quick, not a.no_full), 0)[1])
