# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The simulator's fast publishing path sends what the message-object path sends.

- a :class:`mp3_sim.ros.serialized.SerializedTemplate` serialized with new values and
  deserialized again equals the message built field by field (bit for bit: the same doubles);
- the /tf pose function (one CasADi function, parameters folded in) equals
  :func:`mp3_sim.visual.body_transforms` (scipy rotations) at ridden states of both variants,
  quaternion signs included.
"""

import math

import numpy as np
import pytest

pytestmark = pytest.mark.ros


def test_template_bytes_deserialize_to_the_message_built_field_by_field():
    from rclpy.serialization import deserialize_message, serialize_message
    from sensor_msgs.msg import JointState

    from mp3_sim.ros.serialized import SerializedTemplate

    names = ['phi', 'delta', 'theta_f']
    tmpl_msg = JointState(name=names)
    tmpl_msg.header.frame_id = 'base_link'
    tmpl = SerializedTemplate(tmpl_msg, [(tmpl_msg, 'position', 3), (tmpl_msg, 'velocity', 3)],
                              [tmpl_msg.header.stamp])
    rng = np.random.default_rng(3)
    for _ in range(5):
        vals = rng.normal(size=6) * 10.0 ** rng.integers(-300, 300, size=6)
        vals[0] = -0.0
        sec, nsec = int(rng.integers(0, 2**31 - 1)), int(rng.integers(0, 10**9))
        ref = JointState(name=names, position=vals[:3].tolist(), velocity=vals[3:].tolist())
        ref.header.frame_id = 'base_link'
        ref.header.stamp.sec, ref.header.stamp.nanosec = sec, nsec
        data = tmpl.serialize(vals, sec, nsec)
        assert data == serialize_message(ref)
        got = deserialize_message(data, JointState)
        assert got == ref and math.copysign(1.0, got.position[0]) == -1.0


def test_template_refuses_a_wrong_number_of_values():
    from std_msgs.msg import Float64MultiArray

    from mp3_sim.ros.serialized import SerializedTemplate

    msg = Float64MultiArray()
    tmpl = SerializedTemplate(msg, [(msg, 'data', 4)])
    with pytest.raises(ValueError, match='3 values, 4 slots'):
        tmpl.serialize(np.zeros(3))


@pytest.mark.parametrize('variant', ['simplified', 'full'])
def test_tf_pose_function_equals_body_transforms(variant):
    from mp3_sim.model import Model
    from mp3_sim.ros.visual import moving_transforms_function
    from mp3_sim.stepper import straight_stepper
    from mp3_sim.vehicle_params import load_vehicle
    from mp3_sim.visual import body_transforms, fixed_bodies

    model = Model(load_vehicle('mp3'), variant)
    core = straight_stepper(model, 8.0, 0.002, chunk=25)
    fn, children = moving_transforms_function(model)
    fixed = set(fixed_bodies(model))
    worst = 0.0
    for k in range(12):                         # a steered, leaning, yawing ride
        core.set_input(0, 15.0 * math.sin(0.7 * k))
        core.advance()
        out = core.outputs()
        ref = [tf for tf in body_transforms(model, core.state, out['q_full'])
               if tf.child not in fixed]
        assert [tf.child for tf in ref] == ['main_body', *children]
        got = np.asarray(fn(out['q_full'], core.parts()[0]), float).reshape(-1, 7)
        want = np.array([np.r_[tf.translation, tf.rotation] for tf in ref])
        worst = max(worst, float(np.max(np.abs(got - want))))
    assert abs(core.value('phi')) > 1e-3 and abs(core.parts()[0][2]) > 1e-3   # not trivial
    assert worst < 1e-12, worst


@pytest.mark.parametrize('variant', ['simplified', 'full'])
def test_published_outputs_equal_the_model_outputs_bit_for_bit(variant):
    from mp3_sim.model import Model
    from mp3_sim.ros.state_streams import PublishedOutputs
    from mp3_sim.stepper import straight_stepper
    from mp3_sim.vehicle_params import load_vehicle

    model = Model(load_vehicle('mp3'), variant, compiled=False)
    core = straight_stepper(model, 8.0, 0.002, chunk=25)
    pruned = PublishedOutputs(model, list(model.defn.tyre_labels))
    assert pruned._fn is not None and len(pruned.keys) == 2 + 6 * len(model.defn.tyre_labels)
    for k in range(6):
        core.set_input(0, 12.0 * math.sin(0.9 * k))
        core.set_input(1, 50.0 * k)
        core.advance()
        want, got = core.outputs(), pruned(core)
        assert set(got) == set(pruned.keys)
        for key, value in got.items():
            assert np.array_equal(np.asarray(value), np.asarray(want[key])), key
    assert abs(core.value('phi')) > 1e-4
