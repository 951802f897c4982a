# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""What every node executable shares: start-up, clean exit, checked parameters.

- ``run(node_class, argv)``: a fresh rclpy Context with ``--ros-args`` (parameter files,
  remapping, ``use_sim_time``), the default namespace ``/mp3`` unless ``__ns`` is remapped,
  a spin loop that exits with code 0 and no traceback on SIGINT or SIGTERM, and exit code 2
  with one line on stderr for a refused parameter or for a parameter name (``-p`` or a
  params-file section that applies to the node) that the node does not declare.
- ``Params``: declares typed parameters with descriptors (ranges, read-only), checks them,
  refusing a bad one with an ``InputError`` that names it, and guards ``set_parameters``;
- the QoS profiles of the topics (``STATE_QOS``, ``INPUT_QOS``, ``LATCHED_QOS``).
"""

import difflib
import importlib
import math
import re
import signal
import sys
from types import FrameType
from typing import Any, Callable, Collection, Iterable, Iterator, Mapping, Protocol, cast, Union

from rcl_interfaces.msg import (FloatingPointRange, IntegerRange, ParameterDescriptor,
                                 ParameterType, SetParametersResult)
import rclpy
# rclpy raises RCLError (a RuntimeError) for rcl failures, e.g. a malformed params file, but
# rclpy.exceptions has no alias of it: the class exists only in the C extension, where
# ros2/rclpy#478 put it for https://github.com/ros2/rclpy/issues/31. Taken through the
# implementation singleton, as rclpy's own modules (rclpy.action.server) do, rather than from
# the private extension module; catching RuntimeError instead would turn programming errors
# into one-line 'bad input' exits.
from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy_impl
from rclpy.context import Context
from rclpy.event_handler import PublisherEventCallbacks
from rclpy.exceptions import (InvalidParameterTypeException, InvalidParameterValueException,
                              ParameterException)
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.signals import SignalHandlerOptions
import yaml

from mp3_sim.errors import InputError
from mp3_sim.message_types import split_type

RCLError = _rclpy_impl.RCLError
DEFAULT_NAMESPACE = '/mp3'

# The argv of the running executable (set by run()): the parameter names a user gave, checked
# against the node's declarations by Params.check_unknown. None for a node built in a test.
_run_argv: list[str] | None = None

#: The kind of a parameter (:meth:`Params.get`): bool, int, float, str, 'str_list' or
#: 'float_list'.
Kind = Union[type[Any], str]
#: A parameter's value: of the type its kind names (bool, int, float, str, list[str],
#: list[float]), known only when the parameter is declared, so Any to the checker.
Value = Any
#: A check of a value: False refuses it.
Check = Callable[[Any], bool]

#: High-rate state streams (joint_states, model_state, odom, tyre/*): sensor data, i.e. best
#: effort, volatile, keep the last 10 (a late sample is worth less than the next one).
STATE_QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=10,
                       reliability=ReliabilityPolicy.BEST_EFFORT,
                       durability=DurabilityPolicy.VOLATILE)
#: Inputs (steering_torque, drive_force, input_stamped, driver/command): reliable, keep the
#: last 1000, so a 10 kHz burst is queued rather than lost while a step runs.
INPUT_QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=1000,
                       reliability=ReliabilityPolicy.RELIABLE,
                       durability=DurabilityPolicy.VOLATILE)
#: Latched status (sim_status): reliable, transient local, the last one, so that a node that
#: starts later still learns whether the simulator runs.
LATCHED_QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=1,
                         reliability=ReliabilityPolicy.RELIABLE,
                         durability=DurabilityPolicy.TRANSIENT_LOCAL)

#: Event callbacks of the simulator's publishers: none. rclpy's defaults (a warning when a
#: subscription of incompatible QoS or type appears) put two waitables per publisher in the wait
#: set that the executor rebuilds in Python at every spin: ~30 for the simulator, a large share
#: of its CPU at 100 Hz. The subscribing side (ros2 topic echo, RViz, the other nodes) reports
#: the same incompatibility with its own default callbacks.
NO_PUBLISHER_EVENTS = PublisherEventCallbacks(use_default_callbacks=False)

_KIND_NAMES: dict[Kind, str] = {
    bool: 'bool', int: 'integer', float: 'double', str: 'string',
    'str_list': 'string array', 'float_list': 'double array'}
_PARAM_TYPES: dict[Kind, int] = {
    bool: ParameterType.PARAMETER_BOOL, int: ParameterType.PARAMETER_INTEGER,
    float: ParameterType.PARAMETER_DOUBLE, str: ParameterType.PARAMETER_STRING,
    'str_list': ParameterType.PARAMETER_STRING_ARRAY,
    'float_list': ParameterType.PARAMETER_DOUBLE_ARRAY}
_PARAM_TYPES_PY: dict[Kind, Parameter.Type] = {
    bool: Parameter.Type.BOOL, int: Parameter.Type.INTEGER,
    float: Parameter.Type.DOUBLE, str: Parameter.Type.STRING,
    'str_list': Parameter.Type.STRING_ARRAY,
    'float_list': Parameter.Type.DOUBLE_ARRAY}


class Params:
    """Declare typed, range-checked parameters of ``node`` and guard their run-time changes.

    Every parameter gets a descriptor with its type, a description that states the accepted
    values, a FloatingPointRange/IntegerRange when it has bounds, and ``read_only`` unless it is
    ``live`` (can change while the node runs). Overrides from the command line or a params
    file are checked here first, so that a wrong type or value is one ``InputError`` line that
    names the parameter (an integer is accepted for a double, [''] and [] for an empty array).
    At run time, ``set_parameters`` is refused (``successful=False`` with the reason) for a
    read-only parameter, a wrong type or a value out of range; accepted live values are passed
    to ``on_change(name, value)`` after they are set.

    Parameters
    ----------
    node : rclpy.node.Node
    on_change : callable, optional
        Called with (name, checked value) for each accepted change of a live parameter.
    """

    def __init__(self, node: Node,
                 on_change: Callable[[str, Value], None] | None = None) -> None:
        """Bind to ``node`` and register the set-parameters callbacks."""
        self.node = node
        self.on_change = on_change
        # name -> (kind, check, accepted)
        self.specs: dict[str, tuple[Kind, Check | None, str]] = {}
        self._probing = False      # True while _override reads an override
        node.add_on_set_parameters_callback(self._validate)
        node.add_post_set_parameters_callback(self._apply)

    def get(self, name: str, default: Value, kind: Kind | None = None,
            check: Check | None = None, accepted: str = '', description: str = '',
            lo: float | None = None, hi: float | None = None, live: bool = False) -> Value:
        """Declare ``name`` and return its checked value.

        Parameters
        ----------
        name : str
        default
            Value when nothing overrides it.
        kind : type or str, optional
            bool, int, float, str, 'str_list' or 'float_list' (default: the type of
            ``default``).
        check : callable, optional
            ``check(value)`` False refuses the value (besides ``lo``/``hi``).
        accepted : str
            The accepted values, for the messages and the description.
        description : str
        lo, hi : float, optional
            Inclusive bounds, checked and written into the descriptor's range.
        live : bool
            True when a change at run time takes effect (else the parameter is read-only).
        """
        kind = kind or type(default)
        self.specs[name] = (kind, self._bounded(check, lo, hi), accepted)
        desc = ParameterDescriptor(
            description=description + (f' (accepted: {accepted})' if accepted else ''),
            type=_PARAM_TYPES[kind], read_only=not live,
            additional_constraints=accepted)
        if lo is not None and hi is not None and kind in (int, float):
            if kind is float:
                desc.floating_point_range = [FloatingPointRange(
                    from_value=float(lo), to_value=float(hi), step=0.0)]
            else:
                desc.integer_range = [IntegerRange(from_value=int(lo), to_value=int(hi),
                                                   step=0)]
        given = self._override(name)
        value = self.checked(name, default if given is None else given.value)
        typed = value if value != [] else _PARAM_TYPES_PY[kind]    # an empty array's type
        if given is not None and given.type_ == _PARAM_TYPES_PY[kind]:
            typed = given.value         # of the declared type already (e.g. [''] as given)
        try:    # the override is checked and typed already: declared as such
            self.node.declare_parameter(name, typed, desc, ignore_override=True)
        except (InvalidParameterTypeException, InvalidParameterValueException) as exc:
            raise InputError(str(exc).split(':')[0], where=f'parameter {name!r}') from None
        return value

    def check_unknown(self, also: Collection[str] = ()) -> None:
        """Refuse (InputError) a parameter the user set that the node has not declared.

        Called by each node once its parameters are declared and before anything heavy (a
        compile, a file, a server) starts; ``also`` names parameters declared later. Only for
        a node started by :func:`run` (the command line's names).
        """
        if _run_argv is not None:
            check_known_parameters(self.node, _run_argv, also)

    def _override(self, name: str) -> Parameter | None:
        """Return the user's override of ``name`` as a Parameter, or None.

        Overrides: the command line, a params file, the node's ``parameter_overrides``. rclpy
        has no public getter of them (rclcpp's NodeOptions has ``parameter_overrides()``), and
        declaring with the typed descriptor first would refuse a mistyped override with rclpy's
        multi-line error instead of ours. So, with public calls only: declared once with
        dynamic typing (any type, no check of ours runs), read, and undeclared again; the
        parameter is then declared typed with the checked value (``ignore_override``).
        """
        self._probing = True
        try:
            param = self.node.declare_parameter(name, None,
                                                ParameterDescriptor(dynamic_typing=True))
            self.node.undeclare_parameter(name)
        finally:
            self._probing = False
        return None if param.type_ == Parameter.Type.NOT_SET else param

    def checked(self, name: str, value: Value) -> Value:
        """Return ``value`` coerced to the kind of ``name``; raise InputError when refused."""
        kind, check, accepted = self.specs[name]
        value = _coerce(name, value, kind)
        if check is not None and not check(value):
            raise InputError(f'{value!r} is out of range'
                             + (f' (accepted: {accepted})' if accepted else ''),
                             where=f'parameter {name!r}')
        return value

    @staticmethod
    def _bounded(check: Check | None, lo: float | None, hi: float | None) -> Check | None:
        if lo is None and hi is None:
            return check
        return lambda x: ((lo is None or x >= lo) and (hi is None or x <= hi)
                          and (check is None or check(x)))

    def _validate(self, parameters: list[Parameter]) -> SetParametersResult:
        """Pre-set callback: refuse a bad value with the reason (rclpy checks read_only)."""
        for param in parameters:
            if param.name not in self.specs or self._probing:
                continue
            try:
                self.checked(param.name, param.value)
            except InputError as exc:
                return SetParametersResult(successful=False, reason=str(exc))
        return SetParametersResult(successful=True)

    def _apply(self, parameters: list[Parameter]) -> None:
        """Post-set callback: hand accepted live values to ``on_change``."""
        if self.on_change is None or self._probing:
            return
        for param in parameters:
            if param.name in self.specs:
                self.on_change(param.name, self.checked(param.name, param.value))


def _coerce(name: str, value: Value, kind: Kind) -> Value:
    """``value`` as ``kind`` (see :meth:`Params.get`); raise InputError naming ``name``."""
    where = f'parameter {name!r}'
    want = _KIND_NAMES[kind]
    if isinstance(kind, str):          # 'str_list' or 'float_list'
        if value is None or value == [] or value == () or (
                hasattr(value, '__len__') and not isinstance(value, (str, bytes))
                and len(value) == 0):
            return []
        inner = str if kind == 'str_list' else (int, float)
        if (isinstance(value, (str, bytes)) or not hasattr(value, '__iter__')
                or not all(isinstance(v, inner) and not isinstance(v, bool)
                           for v in value)):
            raise InputError(f'expected a {want}, got {value!r}', where=where)
        if kind == 'str_list':
            # A YAML parameter file cannot hold a typed empty array, so [''] means empty.
            return [str(v) for v in value if str(v)]
        return [float(v) for v in value]
    if kind is float and isinstance(value, int) and not isinstance(value, bool):
        value = float(value)
    if not isinstance(value, kind) or (kind is int and isinstance(value, bool)):
        raise InputError(f'expected a {want}, got {value!r}', where=where)
    if kind is float and not math.isfinite(value):
        raise InputError(f'{value!r} is not a finite number', where=where)
    return value


def positive(x: float) -> bool:
    """Check: x > 0."""
    return x > 0


def non_negative(x: float) -> bool:
    """Check: x >= 0."""
    return x >= 0


def one_of(*choices: object) -> Check:
    """Check: x is one of ``choices``."""
    return lambda x: x in choices


def check_ros_args(argv: Iterable[str]) -> None:
    """Raise InputError for a missing or malformed params file or a bad ``-p`` rule in ``argv``.

    rcl would refuse these inside ``rclpy.init`` with a multi-line error; this names the file
    or the rule in one line first. Only the ``--ros-args`` sections are read.
    """
    in_ros, i = False, 0
    args = list(argv)
    while i < len(args):
        arg = args[i]
        if arg == '--ros-args':
            in_ros = True
        elif arg == '--':
            in_ros = False
        elif in_ros and arg in ('--params-file', '-p', '--param'):
            if i + 1 >= len(args):
                raise InputError(f'{arg} needs an argument')
            value = args[i + 1]
            if arg == '--params-file':
                _check_params_file(value)
            else:
                name, sep, _rest = value.partition(':=')
                if not sep or not name:
                    raise InputError(f'{arg} {value!r}: expected NAME:=VALUE')
            i += 1
        i += 1


def _check_params_file(path: str) -> None:
    """Raise InputError unless ``path`` is a readable YAML mapping of node -> ros__parameters."""
    where = f'params file {path!r}'
    try:
        with open(path, encoding='utf-8') as fh:
            data = yaml.safe_load(fh)
    except OSError as exc:
        raise InputError(exc.strerror or str(exc), where=where) from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, 'problem_mark', None)
        at = f' at line {mark.line + 1}' if mark is not None else ''
        raise InputError(f'not valid YAML{at}: {getattr(exc, "problem", exc)}',
                         where=where) from None
    if not isinstance(data, dict) or not all(
            isinstance(v, dict) and isinstance(v.get('ros__parameters'), dict)
            for v in data.values()):
        raise InputError('expected node names mapping to ros__parameters', where=where)


def _section_matches(key: str, fqn: str) -> bool:
    """Return True when a params-file node key (``/**``, ``/mp3/simulator``...) names ``fqn``.

    rcl's rules: a key is a node's fully qualified name in which ``*`` stands for one name
    token and ``**`` for any number of them; a key without a leading slash is absolute too.
    """
    pattern = ''
    for token in key.strip('/').split('/'):
        if token == '**':
            pattern += '(?:/[^/]+)*'
        else:
            pattern += '/' + re.escape(token).replace(r'\*', '[^/]*')
    return re.fullmatch(pattern, fqn) is not None


def _flatten(params: Mapping[str, Any], prefix: str = '') -> Iterator[str]:
    """Yield the dotted names of a ``ros__parameters`` mapping (nested keys joined by '.')."""
    for name, value in params.items():
        if isinstance(value, dict):
            yield from _flatten(value, f'{prefix}{name}.')
        else:
            yield f'{prefix}{name}'


def requested_parameters(argv: Iterable[str], fqn: str) -> list[tuple[str, str]]:
    """Return [(name, source)] of the parameters ``argv``'s --ros-args set on node ``fqn``.

    ``-p NAME:=V`` (and ``-p NODE:NAME:=V`` for this node's name) and every section of a
    ``--params-file`` whose key matches ``fqn`` (:func:`_section_matches`). The files were
    checked by :func:`check_ros_args` already.
    """
    out: list[tuple[str, str]] = []
    in_ros, args = False, list(argv)
    node_name = fqn.rsplit('/', 1)[-1]
    for i, arg in enumerate(args):
        if arg in ('--ros-args', '--'):
            in_ros = arg == '--ros-args'
        elif in_ros and arg in ('-p', '--param') and i + 1 < len(args):
            rule = args[i + 1].partition(':=')[0]
            node, sep, name = rule.rpartition(':')
            if not sep or node in (node_name, fqn):
                out.append((name, f'-p {args[i + 1]}'))
        elif in_ros and arg == '--params-file' and i + 1 < len(args):
            with open(args[i + 1], encoding='utf-8') as fh:
                data = yaml.safe_load(fh)
            for key, section in data.items():
                if _section_matches(str(key), fqn):
                    out += [(name, f'params file {args[i + 1]!r} ({key})')
                            for name in _flatten(section['ros__parameters'])]
    return out


def check_known_parameters(node: Node, argv: Iterable[str],
                           also: Collection[str] = ()) -> None:
    """Raise InputError for a parameter set in ``argv`` that ``node`` does not declare.

    ``also``: names the node declares later (accepted here).

    rcl keeps an override of an undeclared name without a word, so a misspelt
    ``real_time_factr`` would leave the real one at its default.
    """
    declared = node.list_parameters([], 0).names
    for name, source in requested_parameters(argv, node.get_fully_qualified_name()):
        if not node.has_parameter(name) and name not in also:
            close = difflib.get_close_matches(name, declared, n=1)
            hint = f"; did you mean '{close[0]}'?" if close else ''
            raise InputError(f'{node.get_name()} has no such parameter (from {source}){hint}',
                             where=f'parameter {name!r}')


def _one_line(exc: BaseException) -> str:
    """Return the first meaningful line of an rcl/rclpy error (no source locations)."""
    text = str(exc).replace('failed to initialize rcl: ', '').strip().splitlines()
    return (text[0] if text else type(exc).__name__).split(', at /')[0]


def _init(argv: list[str], prog: str) -> Context | None:
    """Return an initialised Context for ``argv``, or None after one error line on stderr."""
    context = Context()
    try:
        check_ros_args(argv)
        rclpy.init(args=argv, context=context, signal_handler_options=SignalHandlerOptions.NO)
    except InputError as exc:
        print(f'{prog}: error: {exc}', file=sys.stderr)
        return None
    except RCLError as exc:
        print(f'{prog}: error: {_one_line(exc)}', file=sys.stderr)
        return None
    return context


class _Closable(Protocol):
    def close(self) -> None: ...


class NodeClass(Protocol):
    """What :func:`run` takes: a node class with ``NODE_NAME`` and a ``close()`` method."""

    NODE_NAME: str

    def __call__(self, *, context: Context) -> Node:
        """Create the node in ``context``."""
        ...


def run(node_class: NodeClass, argv: Iterable[str] | None = None,
        prog: str | None = None) -> int:
    """Run ``node_class(context=...)`` until SIGINT/SIGTERM or ``node.finished``; return 0.

    A refused argument or parameter (a missing or malformed params file, a ``-p`` rule without
    ``:=``, a wrong type or value) returns 2 after one line on stderr, without a traceback.
    """
    global _run_argv
    argv = list(sys.argv if argv is None else argv)
    prog = prog or node_class.NODE_NAME
    context = _init(argv, prog)
    if context is None:
        return 2
    _run_argv = argv

    stop_requested: list[bool] = []

    def stop(_signum: int, _frame: FrameType | None) -> None:
        # Only set a flag: a handler that shut the context down itself could re-enter one of
        # rclpy's non-reentrant locks held by the interrupted code and hang the process.
        stop_requested.append(True)

    executor = SingleThreadedExecutor(context=context)
    old = {s: signal.signal(s, stop) for s in (signal.SIGINT, signal.SIGTERM)}
    node: Node | None = None
    code = 0
    try:
        node = node_class(context=context)
        check_known_parameters(node, argv)
        executor.add_node(node)
        while (not stop_requested and context.ok()
               and not getattr(node, 'finished', False)):
            executor.spin_once(timeout_sec=0.1)
    except InputError as exc:
        print(f'{prog}: error: {exc}', file=sys.stderr)
        code = 2
    except (ParameterException, RCLError) as exc:
        print(f'{prog}: error: {_one_line(exc)}', file=sys.stderr)
        code = 2
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except Exception:
        # A signal that lands while the node is being built invalidates the context under
        # rclpy's feet; that is a requested shutdown, not a failure.
        if context.ok():
            raise
    finally:
        try:
            if node is not None:
                cast(_Closable, node).close()      # every node class given here has one
                node.destroy_node()
            executor.shutdown()
        except Exception:
            if context.ok():
                raise
        context.try_shutdown()
        for s, h in old.items():
            signal.signal(s, h)
    return code


def message_class(type_name: str) -> type[Any]:
    """Import and return the Python class of ``pkg/msg/Type`` (as rosidl_runtime_py does).

    The lowest ROS layer, so the replay node and the analysis node's recorder share it; a type
    that is not installed is an InputError naming it.
    """
    pkg, name = split_type(type_name)
    try:
        return getattr(importlib.import_module(f'{pkg}.msg'), name)
    except (ImportError, AttributeError) as exc:
        raise InputError(f'message type {pkg}/msg/{name} is not installed ({exc})') from None
