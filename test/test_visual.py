# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""3D description: the frame tree is the model's body poses, the URDF the model's bodies."""

import xml.etree.ElementTree as ET

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from mp3_sim.integrators import Layout
from mp3_sim.model import Model
from mp3_sim.urdf import vehicle_urdf
from mp3_sim.vehicle_params import load_vehicle
from mp3_sim.visual import body_shapes, body_transforms, fixed_bodies, reference_state


@pytest.fixture(scope='module', params=[('mp3', 'full'), ('scooter_2w', 'simplified')])
def model(request):
    name, variant = request.param
    return Model(load_vehicle(name), variant, compiled=False)


def _moved_state(model):
    """Return a rolled, steered, yawed, displaced state with turned wheels (nothing at rest)."""
    layout = Layout(model)
    x = model.straight_state(6.0)
    x[model.index('phi')], x[model.index('delta')] = 0.25, -0.12
    pose = np.zeros(layout.npose)
    pose[:3] = 4.0, -1.5, 0.8
    pose[3:] = np.linspace(0.3, 1.1, layout.npose - 3)      # spin angles
    z = model.solve_z(x) if model.nz else np.zeros(0)
    return layout.pack(pose, x, z), pose, x, z


def test_frame_tree_composes_to_the_model_body_poses(model):
    state, pose, x, z = _moved_state(model)
    poses = model.body_poses(x, z if model.nz else None, pose=pose)
    tree = body_transforms(model, state)
    assert tree[0].parent == 'odom' and tree[0].child == 'main_body'
    assert {t.parent for t in tree[1:]} == {'main_body'}
    assert sorted(t.child for t in tree) == sorted(poses)
    root = Rotation.from_quat(tree[0].rotation)
    for tf in tree[1:]:
        position = root.apply(tf.translation) + tree[0].translation
        rotation = root * Rotation.from_quat(tf.rotation)
        np.testing.assert_allclose(position, poses[tf.child][0], atol=1e-12, err_msg=tf.child)
        assert abs(abs(rotation.as_quat() @ poses[tf.child][1]) - 1.0) < 1e-12, tf.child


def test_fixed_links_keep_their_relative_pose(model):
    state = _moved_state(model)[0]
    fixed = fixed_bodies(model)
    assert fixed == ['rider']
    here = {t.child: t for t in body_transforms(model, state)}
    rest = {t.child: t for t in body_transforms(model, reference_state(model))}
    for name in fixed:
        np.testing.assert_allclose(here[name].translation, rest[name].translation, atol=1e-12)
        assert abs(abs(here[name].rotation @ rest[name].rotation) - 1.0) < 1e-12
    # a steered part does move relative to the main body
    steered = next(n for n in here if n.startswith('steered'))
    assert np.linalg.norm(here[steered].translation - rest[steered].translation) > 1e-3


def test_box_has_the_body_mass_and_principal_moments(model):
    bodies = {b.name: b for b in model.bodies()}
    for shape in body_shapes(model):
        body = bodies[shape.body]
        axes = Rotation.from_quat(shape.rotation).as_matrix()
        principal = axes.T @ body.inertia @ axes
        np.testing.assert_allclose(principal, np.diag(np.diag(principal)), atol=1e-12)
        if shape.kind == 'cylinder':
            assert shape.size[0] == pytest.approx(2 * body.radius)
            assert shape.size[2] == pytest.approx(body.width)
            np.testing.assert_allclose(axes[:, 2], [0, 1, 0], atol=1e-15)   # axle along y
            continue
        a, b, c = shape.size
        box = body.mass / 12 * np.array([b * b + c * c, a * a + c * c, a * a + b * b])
        if np.all(shape.size > 0.021):       # not clipped at the smallest drawn edge
            np.testing.assert_allclose(box, np.diag(principal), rtol=1e-9, err_msg=shape.body)


def test_urdf_holds_every_body_with_its_inertia_and_wheel_size(model):
    robot = ET.fromstring(vehicle_urdf(model))
    links = {link.get('name'): link for link in robot.findall('link')}
    bodies = {b.name: b for b in model.bodies()}
    assert set(links) == set(bodies)
    assert sum(float(link.find('inertial/mass').get('value')) for link in links.values()) == \
        pytest.approx(model.vehicle.total_mass(), rel=1e-9)
    for name, body in bodies.items():
        inertia = links[name].find('inertial/inertia')
        for key, (i, j) in {'ixx': (0, 0), 'iyy': (1, 1), 'izz': (2, 2), 'ixz': (0, 2),
                            'ixy': (0, 1), 'iyz': (1, 2)}.items():
            assert float(inertia.get(key)) == pytest.approx(body.inertia[i, j], abs=1e-9)
        cylinder = links[name].find('visual/geometry/cylinder')
        if body.wheel is not None:
            assert float(cylinder.get('radius')) == pytest.approx(body.radius, rel=1e-8)
            assert float(cylinder.get('length')) == pytest.approx(body.width, rel=1e-8)
        else:
            assert cylinder is None and links[name].find('visual/geometry/box') is not None
    # visual origins: URDF rpy = roll, pitch, yaw about the fixed X, Y, Z axes
    for shape in body_shapes(model):
        roll, pitch, yaw = (float(v) for v in
                            links[shape.body].find('visual/origin').get('rpy').split())
        c, s = np.cos, np.sin
        rx = np.array([[1, 0, 0], [0, c(roll), -s(roll)], [0, s(roll), c(roll)]])
        ry = np.array([[c(pitch), 0, s(pitch)], [0, 1, 0], [-s(pitch), 0, c(pitch)]])
        rz = np.array([[c(yaw), -s(yaw), 0], [s(yaw), c(yaw), 0], [0, 0, 1]])
        np.testing.assert_allclose(rz @ ry @ rx, Rotation.from_quat(shape.rotation).as_matrix(),
                                   atol=1e-8, err_msg=shape.body)
    joints = robot.findall('joint')
    children = [j.find('child').get('link') for j in joints]
    assert sorted(children) == sorted(set(bodies) - {'main_body'})     # a tree, root main_body
    assert {j.find('parent').get('link') for j in joints} == {'main_body'}
    types = {j.find('child').get('link'): j.get('type') for j in joints}
    assert types.pop('rider') == 'fixed' and set(types.values()) == {'floating'}
    rest = {t.child: t for t in body_transforms(model, reference_state(model))}
    for joint in joints:
        origin = joint.find('origin')
        child = joint.find('child').get('link')
        xyz = [float(v) for v in origin.get('xyz').split()]
        np.testing.assert_allclose(xyz, rest[child].translation, atol=1e-8)


def test_foxglove_layout_reads_the_topics_we_write():
    import json
    import os
    import re

    from conftest import REPO
    from mp3_analysis.recording.visual import PLOTS

    with open(os.path.join(REPO, 'config', 'foxglove', 'mp3.json')) as fh:
        layout = json.load(fh)
    panels = layout['configById']
    plotted = {p['value'].rsplit('.', 1)[0] for k, v in panels.items() if k.startswith('Plot!')
               for p in v['paths']}
    assert plotted == set(PLOTS) | {'/mp3/steering_torque'}
    three_d = next(v for k, v in panels.items() if k.startswith('3D!'))
    assert three_d['followTf'] == 'main_body'
    assert {'/scene', '/mp3/scene'} <= set(three_d['topics'])
    script = layout['userNodes']['eigen-table']['sourceCode']
    assert re.search(r'inputs = \["/mp3/analysis/eigen"\]', script)
    table = next(v for k, v in panels.items() if k.startswith('Table!'))
    assert table['topicPath'].startswith('/studio_script/eigen_table')

    def leaves(node):
        return [node] if isinstance(node, str) else leaves(node['first']) + \
            leaves(node['second'])

    assert sorted(leaves(layout['layout'])) == sorted(panels)


def test_urdf_command_writes_the_simulator_description(tmp_path):
    import subprocess
    import sys

    from conftest import REPO

    out = tmp_path / 'mp3.urdf'
    res = subprocess.run([sys.executable, '-m', 'mp3_analysis', 'urdf', 'mp3', '--model',
                          'simplified', '--out', str(out)], capture_output=True, text=True,
                         cwd=REPO, timeout=300)
    assert res.returncode == 0, res.stderr
    model = Model(load_vehicle('mp3'), 'simplified', compiled=False)
    assert out.read_text() == vehicle_urdf(model)
    bad = subprocess.run([sys.executable, '-m', 'mp3_analysis', 'urdf', 'mp3', '--set',
                          'rider.mass=-3'], capture_output=True, text=True, cwd=REPO,
                         timeout=300)
    assert bad.returncode == 2 and 'Traceback' not in bad.stderr and 'rider.mass' in bad.stderr
