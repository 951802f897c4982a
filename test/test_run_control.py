# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The simulator's run modes without ROS: mp3_sim.run_control.RunControl on a stub stepper.

A fake wall clock drives pacing, catch-up and the lockstep watchdog; the stub stepper counts
periods, can be made to stop, and records the inputs a lockstep period was given.
"""

import pytest

from mp3_sim.run_control import Phase, RunControl


class StubStepper:
    """What RunControl uses of mp3_sim.stepper.Stepper: time, stop, inputs, restart."""

    def __init__(self, period=0.01, stop_after=None):
        self.t, self.period, self.steps, self.stop_after = 0.0, period, 0, stop_after
        self.stopped = False
        self.inputs = {}
        self.restarts = 0

    def advance(self):
        self.steps += 1
        self.t += self.period
        if self.stop_after is not None and self.steps >= self.stop_after:
            self.stopped = True

    def decay_stale_inputs(self, _timeout, _period):
        return []

    def set_input(self, which, value):
        self.inputs[which] = value
        return True

    def restart(self):
        self.restarts += 1
        self.stopped = False
        self.t += self.period          # a new stamp epoch: one period on


class Clock:
    def __init__(self):
        self.now = 100.0

    def __call__(self):
        return self.now


def _run(stepper=None, clock=None, **kw):
    opts = dict(period=0.01, rtf=1.0, max_catch_up=5, input_timeout=0.5, lockstep_timeout=2.0)
    opts.update(kw)
    return RunControl(stepper or StubStepper(), clock=clock or Clock(), **opts)


def test_modes_and_their_timers():
    assert _run().mode == 'paced' and _run().timers() == {'step': 0.01, 'watchdog': None}
    assert _run(rtf=2.0).timers()['step'] == pytest.approx(0.005)
    assert _run(rtf=0.0).mode == 'free' and _run(rtf=0.0).timers()['step'] == 1e-6
    lock = _run(rtf=0.0, sources=['driver'])
    assert lock.mode == 'lockstep' and lock.timers() == {'step': None, 'watchdog': 0.1}
    assert _run(sources=['driver']).mode == 'paced lockstep'
    assert _run(paused=True).timers() == {'step': None, 'watchdog': None}


def test_paced_steps_follow_the_wall_clock_and_count_overruns():
    clock, st = Clock(), StubStepper()
    run = _run(st, clock)
    run.timers()
    assert run.tick() == 0                         # anchored now: nothing due yet
    clock.now += 0.03
    assert run.tick() == 3 and st.steps == 3
    clock.now += 0.2                               # 20 periods late: 5 taken, 15 overrun
    assert run.tick() == 5 and run.overruns == 15


def test_pause_resume_stop_and_reset():
    st = StubStepper(stop_after=2)
    run = _run(st, rtf=0.0)
    assert run.phase is Phase.RUNNING
    run.pause()
    assert run.phase is Phase.PAUSED and run.tick() == 0
    run.resume()
    assert run.tick() == 1 and run.tick() == 1 and run.phase is Phase.STOPPED
    assert run.tick() == 0 and run.timers() == {'step': None, 'watchdog': None}
    run.pause()
    assert run.phase is Phase.STOPPED              # a stop wins over a pause
    run.reset()
    run.resume()
    assert st.restarts == 1 and run.phase is Phase.RUNNING


def test_lockstep_waits_for_every_source_of_the_awaited_stamp():
    st = StubStepper()
    run = _run(st, rtf=0.0, sources=['driver', 'rider'])
    run.timers()
    awaited = run.stamp_ns()
    assert not run.answer('driver', awaited, 1.0, 10.0)
    assert run.waiting_for() == ['rider']
    assert not run.answer('ghost', awaited, 5.0, 5.0)           # not a declared source
    assert not run.answer('rider', awaited - 1, 0.5, 0.0)       # answers an older state
    assert run.answer('rider', awaited, 0.5, 2.0) and st.steps == 1
    assert st.inputs == {0: 1.5, 1: 12.0}                       # the sum of the answers
    assert run.waiting_for() == ['driver', 'rider']             # the next state awaited


def test_a_reset_forgets_the_old_answers():
    st = StubStepper()
    run = _run(st, rtf=0.0, sources=['driver'])
    run.timers()
    old = run.stamp_ns()
    run.reset()
    run.timers()
    assert run.stamp_ns() != old
    assert not run.answer('driver', old, 1.0, 1.0) and st.steps == 0


def test_the_watchdog_resends_reports_and_times_out():
    clock = Clock()
    run = _run(StubStepper(), clock, rtf=0.0, sources=['driver'])
    run.timers()
    assert run.watchdog().action == 'none'
    clock.now += 0.5
    assert run.watchdog().action == 'resend'
    clock.now += 1.0
    rep = run.watchdog()
    assert rep.action == 'report' and rep.missing == ['driver']
    clock.now += 1.0
    assert run.watchdog().action == 'timeout' and run.phase is Phase.PAUSED
    assert run.timers() == {'step': None, 'watchdog': None}


def test_paced_lockstep_needs_the_answer_and_the_time():
    clock, st = Clock(), StubStepper()
    run = _run(st, clock, sources=['driver'])
    assert run.timers() == {'step': 0.01, 'watchdog': 0.1}
    assert not run.answer('driver', run.stamp_ns(), 1.0, 0.0)   # answered, not yet due
    clock.now += 0.01
    assert run.try_step() and st.steps == 1 and st.inputs == {0: 1.0, 1: 0.0}
    clock.now += 0.05                                           # due, not answered
    assert not run.try_step() and st.steps == 1 and run.waiting_for() == ['driver']


def test_a_rate_change_switches_between_paced_and_free():
    clock, st = Clock(), StubStepper()
    run = _run(st, clock)
    run.set_rate(0.0)
    assert run.mode == 'free' and run.timers()['step'] == 1e-6
    assert run.tick() == 1 and run.tick() == 1 and st.steps == 2    # no wall time passed
    run.set_rate(0.5)
    assert run.mode == 'paced' and run.timers()['step'] == 0.01
    assert run.tick() == 0
    clock.now += 0.04                                           # 0.02 s of sim time due
    assert run.tick() == 2 and st.steps == 4


def test_a_stepper_stopped_at_start_is_a_stopped_run():
    st = StubStepper()
    st.stopped = True
    run = _run(st, rtf=0.0, sources=['driver'])
    assert run.phase is Phase.STOPPED and run.timers() == {'step': None, 'watchdog': None}
    assert not run.answer('driver', run.stamp_ns(), 1.0, 1.0) and st.steps == 0
