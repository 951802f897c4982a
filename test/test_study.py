# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The study: figures, CSV, report and MCAP; and the sport bike against the literature."""

import glob
import json
import os

import matplotlib.image
import numpy as np
import pytest

from mp3_analysis.modes.sweep import EigenSweep
from mp3_analysis.cli.study import PAGES
from mp3_analysis.study import run_study
from mp3_sim.model import Model
from mp3_sim.vehicle_params import load_vehicle


@pytest.fixture(scope='module')
def study_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp('study')
    run_study(str(out), quick=True, full=False, log=lambda msg: None, pages=PAGES)
    return str(out)


def test_study_writes_figures_csv_report_and_mcap(study_dir):
    pngs = sorted(glob.glob(os.path.join(study_dir, '*.png')))
    assert len(pngs) >= 10
    for png in pngs:
        assert os.path.getsize(png) > 5000
        assert os.path.isfile(png[:-4] + '.csv')
        height, width = matplotlib.image.imread(png).shape[:2]
        assert max(height, width) <= 3000, (png, width, height)
    loci = [p for p in pngs if os.path.basename(p).startswith('locus_')]
    assert len(loci) == 4, loci          # straight, 2x damping, R = 100 m, R = 13 m
    assert os.path.isfile(os.path.join(study_dir, 'sharp1971_root_locus.png'))
    with open(os.path.join(study_dir, 'report.md')) as fh:
        md = fh.read()
    for n in range(4, 14):
        assert f'Fig. {n}' in md, n
    assert '## Validation: Sharp (1971) standard machine' in md
    with open(os.path.join(study_dir, 'report.html')) as fh:
        html = fh.read()
    assert html.count('data:image/png;base64,') == len(pngs)
    with open(os.path.join(study_dir, 'conclusions.json')) as fh:
        conclusions = json.load(fh)
    assert len(conclusions) >= 8 and all(isinstance(c['holds'], bool) for c in conclusions)
    for c in conclusions:        # each check is a row: claim, quantity, range, test, value
        assert all(c[k] for k in ('claim', 'quantity', 'speed_range', 'threshold', 'ours'))
        assert c['verdict'] == ('holds' if c['holds'] else 'does not hold')
    c1 = next(c for c in conclusions if c['id'] == 'C1')
    assert c1['speed_range'] == '15-50 m/s' and 'Low-speed weave' in c1['note']
    c5 = next(c for c in conclusions if c['id'] == 'C5')
    assert 'none up to' not in c5['ours'], c5     # never judged on speeds that do not exist
    assert '<table>' in html and html.count('<tr>') >= len(conclusions) + 1

    from mcap.reader import make_reader
    with open(os.path.join(study_dir, 'study.mcap'), 'rb') as fh:
        reader = make_reader(fh)
        topics = [ch.topic for _s, ch, _m in reader.iter_messages()]
        summary = reader.get_summary()
    assert topics.count('/mp3/study/conclusions') == 1
    assert topics.count('/mp3/study/eigen') > 50
    assert all(s.encoding == 'ros2msg' for s in summary.schemas.values())
    by_topic = {c.topic: c for c in summary.channels.values()}
    assert 'json_schema' in by_topic['/mp3/study/conclusions'].metadata     # no fixed shape
    eigen_schema = summary.schemas[by_topic['/mp3/study/eigen'].schema_id]
    assert eigen_schema.name == 'mp3_stability_interfaces/msg/ModalAnalysis'


def test_study_mcap_points_are_typed_modal_analyses(tmp_path):
    """One sweep point as ModalAnalysis: read_ros2_messages gives the sweep's numbers."""
    from mcap_ros2.reader import read_ros2_messages

    from mp3_analysis.recording.mcap_log import McapLogger
    from mp3_analysis.study.report import _study_point
    from mp3_sim.operating_point import MODAL_ANALYSIS_TYPE

    m = Model(load_vehicle('mp3'), 'simplified', compiled=False)
    sweep = EigenSweep(m, [8.0, 12.0], 40.0)
    rows = sweep.rows()
    path = str(tmp_path / 'study.mcap')
    with McapLogger(path) as log:
        for k, trim in enumerate(sweep.trims):
            log.write_ros_fields('/mp3/study/eigen', MODAL_ANALYSIS_TYPE, _study_point(
                trim, [r for r in rows if r['speed_mps'] == trim.speed], 'mp3', 'simplified',
                ['rider.mass=80']), k * 1_000_000)
    got = [r.ros_msg for r in read_ros2_messages(path)]
    assert [g.speed for g in got] == [8.0, 12.0]
    for g, trim in zip(got, sweep.trims):
        assert g.radius == 40.0 and g.vehicle == 'mp3' and 'rider.mass=80' in g.note
        assert list(g.steady_state.state) == [float(v) for v in trim.x]
        assert g.steady_state.yaw_rate == pytest.approx(8.0 / 40.0 if g.speed == 8.0
                                                        else 12.0 / 40.0, rel=1e-6)
        want = [(r['re'], r['im'], r['mode'], str(r['branch'])) for r in rows
                if r['speed_mps'] == trim.speed]
        pairs = [(e.re, e.im, e.mode, e.branch) for e in g.eigenvalues if e.im >= 0]
        assert pairs == want
        assert len(g.eigenvalues) == sum(2 if w[1] > 0 else 1 for w in want)


def test_study_has_the_nonlinear_page(study_dir):
    with open(os.path.join(study_dir, 'report.md')) as fh:
        md = fh.read()
    page = md.split('## Beyond linear: Hopf character and limit cycles', 1)[1]
    # the Hopf character of both vehicles' wobble and one rider sentence each
    assert '| mp3 | simplified | wobble | destabilising |' in page
    assert '| scooter_2w | simplified | wobble | destabilising |' in page
    assert page.count('subcritical') >= 2 and '**mp3** (three-wheeler)' in page
    assert '**scooter_2w** (two-wheeler)' in page
    for name in ('mp3', 'scooter_2w'):
        assert os.path.isfile(os.path.join(study_dir, f'nonlinear_wobble_{name}.png'))


def test_sport_2004_wobble_and_weave_in_the_literature_range():
    # Sharp, Evangelou & Limebeer 2004 (second-hand; docs/data_sources.md,
    # config/reference/sharp2004.yaml results_published): wobble about 7.6 Hz, least damped
    # near 13 m/s; weave up to about 3.5 Hz at 40 m/s. The source gives the wobble frequency
    # near 13 m/s only, so it is checked there (with the MF-MC moment normalised by the crown
    # radius, issue 13, the rigid model's wobble falls to 6.5 Hz at 40 m/s, where no
    # published figure exists).
    m = Model(load_vehicle('sport_2004'), 'simplified', compiled=False)
    sweep = EigenSweep(m, [13.0, 20.0, 30.0, 40.0])
    wobble = sweep.mode_series('wobble').imag / (2 * np.pi)
    weave = sweep.mode_series('weave').imag / (2 * np.pi)
    assert 7.0 < wobble[0] < 9.0, wobble
    assert np.all(np.diff(wobble) < 0), wobble     # the wobble frequency falls with speed
    assert 3.2 < weave[-1] < 3.9, weave


def test_every_variant_is_labelled_with_its_degrees_of_freedom(tmp_path):
    # issue 22: the figures name the variant and each vehicle's independent coordinates (the
    # paper's 14 for the full three-wheeler; 11 for the two-wheeler: no beta, one front lever)
    from mp3_analysis.study.sweeps import Study
    st = Study(str(tmp_path), quick=True, compiled=False, log=lambda _msg: None)
    assert st.label('full') == 'full: mp3 14 DOF, scooter_2w 11 DOF'
    assert st.label('simplified') == 'simplified: mp3 8 DOF, scooter_2w 7 DOF'
    # frame twist and rider lean on both shipped files
    assert st.label('compliant') == 'compliant: mp3 16 DOF, scooter_2w 13 DOF'
