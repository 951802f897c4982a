# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The simulator's run modes as one ROS-free state machine: pacing, lockstep, pause, stop.

A run is in one *phase*: ``running``, ``paused`` (``~/pause``, or a lockstep timeout) or
``stopped`` (the stepper's stop rules: capsize, steering lock, divergence; only a reset leaves
it). A running run advances in one of four *modes*:

============  ==================  ==========================================================
mode          when                a publish period is integrated
============  ==================  ==========================================================
``paced``     rtf > 0, no sources when wall time has caught up with it (catch-up bounded by
                                  ``max_catch_up`` periods; what is beyond is an overrun)
``free``      rtf = 0, no sources at every tick, as fast as possible
``lockstep``  sources, rtf = 0    when every source has answered the state awaited
``paced       sources, rtf > 0    when every source has answered and it is due
lockstep``
============  ==================  ==========================================================

Transitions: ``pause()``/``resume()`` (running <-> paused), a stop of the stepper (running ->
stopped), ``reset()`` (from any phase: the stepper restarts and old lockstep answers no longer
count, so a stopped run is running or paused again), ``set_rate(rtf)`` (between paced and
free), and in lockstep a ``watchdog()`` that times out pauses. The holder (the simulator node) asks
:meth:`RunControl.timers` which timers to run after every transition, forwards its timer
callbacks and stamped answers here, and publishes when a call says a period was done
(docs/contracts.md, "Time and lockstep"). Nothing here imports ROS; tests drive it with a
stub stepper and a fake clock.
"""

from __future__ import annotations

import enum
import time
from dataclasses import dataclass, field
from typing import Callable, Optional, Protocol, Sequence


class Stepped(Protocol):
    """What a run control uses of :class:`mp3_sim.stepper.Stepper`."""

    @property
    def t(self) -> float:
        """Simulated time (s)."""

    @property
    def stopped(self) -> bool:
        """True once a stop rule fired (until :meth:`restart`)."""

    def advance(self) -> object:
        """Integrate one publish period (what it returns is not used)."""

    def restart(self) -> None:
        """Back to the initial state, a new stamp epoch."""

    def set_input(self, which: int, value: float) -> bool:
        """Set input ``which`` (0 steering torque N m, 1 drive force N); False if refused."""

    def decay_stale_inputs(self, timeout: float, period: float) -> list[str]:
        """Decay the inputs silent for more than ``timeout`` s; return their names."""


class Phase(str, enum.Enum):
    """Where a run is: running, paused or stopped."""

    RUNNING = 'running'
    PAUSED = 'paused'
    STOPPED = 'stopped'


@dataclass
class WatchdogReport:
    """What a lockstep wait needs from its holder (``action`` in ``ACTIONS``)."""

    action: str                  #: 'none', 'resend', 'report' (resend and log) or 'timeout'
    awaited_ns: int = 0          #: stamp of the state awaited (ns of simulated time)
    waited_s: float = 0.0        #: wall time waited so far (s)
    missing: list[str] = field(default_factory=list)   #: sources that have not answered


class RunControl:
    """Pacing and lockstep of one :class:`mp3_sim.stepper.Stepper` (see the module doc).

    Parameters (keyword-only past ``stepper``): ``period`` (s of simulated time per publish),
    ``rtf`` (target real-time factor, 0 = as fast as possible), ``sources`` (lockstep source
    names), ``max_catch_up`` (periods), ``input_timeout`` (s after which a silent input decays),
    ``lockstep_timeout`` (s of wall time), ``paused`` (start paused), ``clock`` (wall clock,
    s; ``time.monotonic``).
    """

    RESEND_PERIOD = 0.1        # s (wall) between re-sends of the state while lockstep waits
    WAIT_REPORT = 1.0          # s (wall) of waiting before a lockstep wait is logged
    FREE_TICK = 1e-6           # s: the timer period of the free mode (always due)

    def __init__(self, stepper: Stepped, *, period: float, rtf: float,
                 sources: Sequence[str] = (), max_catch_up: int, input_timeout: float,
                 lockstep_timeout: float, paused: bool = False,
                 clock: Callable[[], float] = time.monotonic) -> None:
        """Start in ``paused`` or running (a stopped stepper makes it stopped)."""
        self.stepper = stepper
        self.period = float(period)
        self.rtf = float(rtf)
        self.sources = list(sources)
        self.max_catch_up = int(max_catch_up)
        self.input_timeout = float(input_timeout)
        self.lockstep_timeout = float(lockstep_timeout)
        self.clock = clock
        self._paused = bool(paused)
        self.overruns = 0
        self.stale: list[str] = []       # names of the inputs that timed out
        self._anchor: Optional[tuple[float, float]] = None   # (wall, sim time): pacing origin
        self._answers: dict[str, tuple[int, float, float]] = {}  # source -> (ns, torque, force)
        self._wait: Optional[tuple[int, float]] = None   # (stamp ns awaited, wall time begun)

    # --- state ----------------------------------------------------------------------------
    @property
    def phase(self) -> Phase:
        """The current phase (a stop of the stepper wins over a pause)."""
        if self.stepper.stopped:
            return Phase.STOPPED
        return Phase.PAUSED if self._paused else Phase.RUNNING

    @property
    def paused(self) -> bool:
        """True while paused (whether or not the stepper has stopped)."""
        return self._paused

    @property
    def lockstep(self) -> bool:
        """True when the run waits for the declared sources' stamped answers."""
        return bool(self.sources)

    @property
    def mode(self) -> str:
        """'paced', 'free', 'lockstep' or 'paced lockstep' (see the module doc)."""
        if self.lockstep:
            return 'paced lockstep' if self.rtf > 0 else 'lockstep'
        return 'paced' if self.rtf > 0 else 'free'

    def stamp_ns(self) -> int:
        """Return the stepper's time in ns (the stamp of the state it holds)."""
        return int(round(self.stepper.t * 1e9))

    def timers(self) -> dict[str, Optional[float]]:
        """``{'step': period or None, 'watchdog': period or None}``: what the holder runs.

        Call after every transition; it also re-anchors the pacing and, in lockstep, starts
        waiting for the answers to the current state. Nothing runs unless running.
        """
        self._anchor = None
        if self.phase is not Phase.RUNNING:
            self._wait = None
            return {'step': None, 'watchdog': None}
        paced = min(self.period, self.period / self.rtf) if self.rtf > 0 else None
        if self.lockstep:
            self._wait = (self.stamp_ns(), self.clock())
            return {'step': paced, 'watchdog': self.RESEND_PERIOD}
        return {'step': paced if paced is not None else self.FREE_TICK, 'watchdog': None}

    # --- transitions ----------------------------------------------------------------------
    def pause(self) -> None:
        """Pause: running -> paused (a stopped run stays stopped); call :meth:`timers` after."""
        self._paused = True

    def resume(self) -> None:
        """Resume: paused -> running (a stopped run stays stopped); call :meth:`timers` after."""
        self._paused = False

    def set_paused(self, paused: bool) -> None:
        """:meth:`pause` or :meth:`resume`."""
        self._paused = bool(paused)

    def reset(self) -> None:
        """Restart the stepper at its initial state; old lockstep answers no longer count."""
        self.stepper.restart()
        self._answers.clear()

    def set_rate(self, rtf: float) -> None:
        """Change the target real-time factor (0 = as fast as possible)."""
        self.rtf = float(rtf)

    # --- events ---------------------------------------------------------------------------
    def due_periods(self) -> int:
        """Publish periods due now when paced (catch-up bounded, overruns counted); 1 free."""
        if self.rtf == 0:
            return 1
        now = self.clock()
        if self._anchor is None:
            self._anchor = (now, self.stepper.t)
        due = self._anchor[1] + (now - self._anchor[0]) * self.rtf
        n = int((due - self.stepper.t) / self.period + 1e-9)
        if n > self.max_catch_up:
            self.overruns += n - self.max_catch_up
            n = self.max_catch_up
            self._anchor = None       # re-anchor: the lost time is not made up
        return max(n, 0)

    def advance(self) -> None:
        """One publish period: decay the stale inputs, then integrate the chunk."""
        self.stale = self.stepper.decay_stale_inputs(self.input_timeout, self.period)
        self.stepper.advance()

    def tick(self) -> int:
        """Integrate what is due (the paced and free modes' step timer); return periods done."""
        if self.phase is not Phase.RUNNING or self.lockstep:
            return 0
        done = 0
        for _ in range(self.due_periods()):
            self.advance()
            done += 1
            if self.stepper.stopped:
                break
        return done

    def answer(self, source: str, stamp_ns: int, torque: float, force: float) -> bool:
        """Take a lockstep source's stamped answer; return True when it released a period."""
        if source not in self.sources:
            return False
        self._answers[source] = (int(stamp_ns), float(torque), float(force))
        return self.try_step()

    def try_step(self) -> bool:
        """Integrate one period if every source answered the state awaited and it is due."""
        if self._wait is None or self.phase is not Phase.RUNNING:
            return False
        awaited = self._wait[0]
        if not all(self._answers.get(s, (None,))[0] == awaited for s in self.sources):
            return False
        if self.rtf > 0 and self.due_periods() < 1:
            return False
        for which in (0, 1):
            self.stepper.set_input(which, sum(self._answers[s][1 + which]
                                              for s in self.sources))
        self.advance()
        self._wait = (self.stamp_ns(), self.clock()) if not self.stepper.stopped else None
        return True

    def waiting_for(self) -> list[str]:
        """Names of the lockstep sources whose answer to the current state is missing."""
        if self._wait is None:
            return []
        return [s for s in self.sources if self._answers.get(s, (None,))[0] != self._wait[0]]

    def watchdog(self) -> WatchdogReport:
        """Watch a lockstep wait (its timer): resend, report, or time out (which pauses)."""
        if self._wait is None:
            return WatchdogReport('none')
        awaited, since = self._wait
        waited = self.clock() - since
        missing = self.waiting_for()
        if waited < self.RESEND_PERIOD or not missing:      # answered: waiting to be due
            return WatchdogReport('none', awaited, waited, missing)
        if waited > self.lockstep_timeout:
            self.pause()
            return WatchdogReport('timeout', awaited, waited, missing)
        action = 'report' if waited >= self.WAIT_REPORT else 'resend'
        return WatchdogReport(action, awaited, waited, missing)
