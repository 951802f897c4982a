# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""MCAP logging of ROS 2 data and analysis results (file formats: docs/contracts.md).

The files follow the MCAP ``ros2`` profile, so that the ``mcap``/``mcap_ros2`` readers, rosbag2
(Jazzy's default storage is mcap) and Foxglove open them:

- ROS messages: schema encoding ``ros2msg`` (the type's ``.msg`` text followed by every nested
  definition, each after a line of ``=`` and ``MSG: pkg/Type``), message encoding ``cdr``;
  channel metadata carries rosbag2's ``offered_qos_profiles`` and ``topic_type_hash``.
- Analysis results: ``std_msgs/msg/String`` messages (CDR) holding the JSON text; the channel
  metadata carries the JSON schema (``json_schema``) and its name (``json_schema_name``), so
  every channel is ros2msg/CDR and ``mcap_ros2.reader.read_ros2_messages(file)`` reads every
  message without a topic filter, as ``ros2 bag`` does.
- Attachments (node parameters as YAML, a vehicle file, ...) and metadata records; at
  ``close()`` a ``rosbag2`` metadata record (``ROS_DISTRO`` and ``serialized_metadata``, the
  bag's YAML metadata), as rosbag2's MCAP storage plugin writes it.

Chunks are ZSTD-compressed and about 64 KiB (uncompressed). Every finished chunk goes to the
operating system with one unbuffered ``write``, so a process killed with SIGKILL loses at most
the chunk it was filling; ``mcap_recover`` rebuilds the index of such a file.

Times are nanoseconds (int). This module imports no rclpy and no ROS message package:
``write_ros_fields`` encodes a dict of fields with mcap_ros2's CDR encoder, which needs only the
``.msg`` text, and ``write_ros_raw`` takes already-serialized CDR bytes (raw subscriptions,
replay, recovery). Writing rclpy message objects (``write_ros``) and recording a live graph are
in :mod:`mp3_analysis.ros.mcap_ros`.
"""

import datetime
import functools
import json
import math
import os
import re
import sys
from collections.abc import Callable, Iterator, Mapping
from typing import IO, Any, Literal, cast

from mcap.writer import CompressionType, Writer
# The CDR encoder that mcap_ros2's own writer uses; it works from the .msg text alone, so the
# core writes ROS messages without rclpy (mcap-ros2-support is pinned in requirements.txt).
# Private module: mcap-ros2-support's public API (0.6.0: mcap_ros2.writer.Writer) encodes only
# inside its Writer, which creates and owns the mcap writer, so it cannot be composed with
# McapLogger's own (its chunking and crash safety). Upstream prefers such composition to
# exposing the wrapped writer (https://github.com/foxglove/mcap/pull/1215) and has none yet;
# pinned in requirements.txt for that reason.
from mcap_ros2._dynamic import serialize_dynamic
import yaml

from mp3_sim.errors import InputError
from mp3_sim.message_types import split_type

PROFILE = 'ros2'
LIBRARY = 'mp3_stability mcap_log'
ROS_DISTRO = 'jazzy'
RESULT_TYPE = 'std_msgs/msg/String'
# Channel-metadata keys of a JSON result channel (a std_msgs/String holding JSON text); the
# replay (mp3_driver.replay.Player) leaves such channels out unless asked for by name.
JSON_SCHEMA_KEY = 'json_schema'
JSON_SCHEMA_NAME_KEY = 'json_schema_name'
CHUNK_SIZE = 64 * 1024
SEPARATOR = '=' * 80

# rosbag2 stores the publisher QoS as YAML in channel metadata; without it `ros2 bag play`
# falls back to its defaults with a warning. This is the ROS default profile (reliable,
# volatile, keep last), written the way rosbag2 (Jazzy) writes it.
DEFAULT_QOS_YAML = (
    '- history: 1\n  depth: 10\n  reliability: 1\n  durability: 2\n'
    '  deadline:\n    sec: 9223372036\n    nsec: 854775807\n'
    '  lifespan:\n    sec: 9223372036\n    nsec: 854775807\n'
    '  liveliness: 1\n'
    '  liveliness_lease_duration:\n    sec: 9223372036\n    nsec: 854775807\n'
    '  avoid_ros_namespace_conventions: false\n'
)

_BUILTIN_TYPES = frozenset((
    'bool', 'byte', 'char', 'float32', 'float64', 'int8', 'uint8', 'int16', 'uint16', 'int32',
    'uint32', 'int64', 'uint64', 'string', 'wstring', 'time', 'duration'))
_TYPE_RE = re.compile(r'^([A-Za-z][A-Za-z0-9_]*(?:/[A-Za-z][A-Za-z0-9_]*){0,2})')


def _share_dirs() -> list[str]:
    """Yield the share/ directories of the ament prefixes, then of the running venv."""
    seen = []
    for prefix in os.environ.get('AMENT_PREFIX_PATH', '').split(os.pathsep):
        if prefix:
            seen.append(os.path.join(prefix, 'share'))
    seen.append(os.path.join(sys.prefix, 'share'))
    return [d for i, d in enumerate(seen) if d not in seen[:i]]


# Interface definitions used when their package is not installed (no PyPI wheel of tf2_msgs
# exists for this venv): the ROS 2 Jazzy interface text, one field.
KNOWN_DEFINITIONS = {
    ('tf2_msgs', 'TFMessage'): 'geometry_msgs/TransformStamped[] transforms\n',
}


@functools.lru_cache(maxsize=None)
def _msg_file_text(pkg: str, name: str) -> str:
    for share in _share_dirs():
        path = os.path.join(share, pkg, 'msg', name + '.msg')
        if os.path.isfile(path):
            with open(path, encoding='utf-8') as fh:
                return fh.read()
    if (pkg, name) in KNOWN_DEFINITIONS:
        return KNOWN_DEFINITIONS[(pkg, name)]
    raise InputError(f'no definition file {pkg}/msg/{name}.msg in any ament prefix '
                     '(is AMENT_PREFIX_PATH set?)')


def _dependencies(pkg: str, text: str) -> Iterator[tuple[str, str]]:
    """Yield the (pkg, Type) of every complex field type in a ``.msg`` text, in order."""
    for raw in text.splitlines():
        line = raw.split('#', 1)[0].strip()
        if not line:
            continue
        match = _TYPE_RE.match(line)
        if not match:
            continue
        token = match.group(1)
        # Constants ("int32 FOO=1") are always of builtin types, so they are skipped too.
        if token in _BUILTIN_TYPES:
            continue
        if '/' in token:
            dpkg, dname = split_type(token)
        elif token == 'Header':
            dpkg, dname = 'std_msgs', 'Header'
        else:
            dpkg, dname = pkg, token
        yield dpkg, dname


@functools.lru_cache(maxsize=None)
def message_definition(type_name: str) -> str:
    """Return the full ``ros2msg`` definition of ``pkg/msg/Type``, dependencies included.

    The text is the type's own ``.msg`` file, followed by each nested type (depth first, each
    once) after a line of 80 ``=`` and ``MSG: pkg/Type``, the convention of rosbag2, mcap_ros2
    and Foxglove.
    """
    pkg, name = split_type(type_name)
    root = _msg_file_text(pkg, name)
    order: list[tuple[tuple[str, str], str]] = []
    seen = {(pkg, name)}

    def visit(p: str, text: str) -> None:
        for dep in _dependencies(p, text):
            if dep not in seen:
                seen.add(dep)
                dep_text = _msg_file_text(*dep)
                order.append((dep, dep_text))
                visit(dep[0], dep_text)

    visit(pkg, root)
    parts = [root.rstrip('\n')]
    for (dpkg, dname), text in order:
        parts.append(f'{SEPARATOR}\nMSG: {dpkg}/{dname}\n{text.rstrip(chr(10))}')
    return '\n'.join(parts) + '\n'


@functools.lru_cache(maxsize=None)
def type_hash(type_name: str) -> str:
    """Return the RIHS01 type hash of ``pkg/msg/Type`` from its installed ``.json``, or ''."""
    pkg, name = split_type(type_name)
    for share in _share_dirs():
        path = os.path.join(share, pkg, 'msg', name + '.json')
        if os.path.isfile(path):
            try:
                with open(path, encoding='utf-8') as fh:
                    hashes = json.load(fh).get('type_hashes', [])
            except (OSError, ValueError):
                return ''
            for entry in hashes:
                if entry.get('type_name') == f'{pkg}/msg/{name}':
                    return entry.get('hash_string', '')
    return ''


@functools.lru_cache(maxsize=None)
def _encoder(full_type: str) -> Callable[[Mapping[str, Any]], bytes]:
    """CDR encoder (fields dict -> bytes) of ``pkg/msg/Type``, from its definition text."""
    return serialize_dynamic(full_type, message_definition(full_type))[full_type]


def _json_default(obj: Any) -> Any:
    """Convert NumPy scalars and arrays (and other sequences) for ``json.dumps``."""
    if hasattr(obj, 'tolist'):
        return obj.tolist()
    if isinstance(obj, (set, tuple)):
        return list(obj)
    raise TypeError(f'{type(obj).__name__} is not JSON serializable')


def _finite(obj: Any) -> Any:
    """Replace NaN and inf by None: JSON has no such numbers and Foxglove rejects them."""
    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    if isinstance(obj, dict):
        return {str(k): _finite(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_finite(v) for v in obj]
    if hasattr(obj, 'tolist'):
        return _finite(obj.tolist())
    return obj


class _UnbufferedFile:
    """A file whose every ``write`` reaches the operating system at once.

    mcap's Writer wraps raw files in a BufferedWriter, which would keep up to 8 KiB of a finished
    chunk in the process; this object is not a RawIOBase, so it is used as it is.
    """

    def __init__(self, path: str) -> None:
        self._fh = open(path, 'wb', buffering=0)
        self._pos = 0

    def write(self, data: bytes | memoryview) -> int:
        view = memoryview(data)
        while view:
            n = self._fh.write(view)
            view = view[n:]
        self._pos += len(data)
        return len(data)

    def tell(self) -> int:
        return self._pos

    def flush(self) -> None:
        pass

    def close(self) -> None:
        self._fh.close()


def _check_time(log_time_ns: int) -> int:
    if isinstance(log_time_ns, bool) or not isinstance(log_time_ns, int) or log_time_ns < 0:
        raise ValueError(f'log_time_ns must be a non-negative int (ns), got {log_time_ns!r}')
    return log_time_ns


class McapLogger:
    """Write ROS 2 messages (CDR), JSON results and attachments to one MCAP file.

    ``McapLogger(path)`` creates (or truncates) ``path``. Use it as a context manager or call
    ``close()``, which writes the summary and index; a file left without them (a killed
    process) is repaired by ``mp3-stability mcap-recover``.

    Examples
    --------
    A JSON result written to a temporary file and read back with mcap's own reader (NaN is
    written as null):

    >>> import json, os, tempfile
    >>> from mcap.reader import make_reader
    >>> path = os.path.join(tempfile.mkdtemp(), 'run.mcap')
    >>> with McapLogger(path) as log:
    ...     log.write_json('/mp3/analysis/eigen', {'speed_mps': 5.0, 're': float('nan')}, 1_000)
    ...     log.write_ros_fields('/mp3/speed', 'std_msgs/msg/Float64', {'data': 5.0}, 2_000)
    >>> with open(path, 'rb') as fh:
    ...     [(c.topic, m.log_time) for _s, c, m in make_reader(fh).iter_messages()]
    [('/mp3/analysis/eigen', 1000), ('/mp3/speed', 2000)]
    """

    def __init__(self, path: str | os.PathLike[str], *, chunk_size: int = CHUNK_SIZE,
                 compression: str = 'zstd', library: str = LIBRARY) -> None:
        """Open ``path``; ``chunk_size`` in bytes (uncompressed), ``compression`` zstd|lz4|none."""
        comp = {'zstd': CompressionType.ZSTD, 'lz4': CompressionType.LZ4,
                'none': CompressionType.NONE}.get(compression)
        if comp is None:
            raise InputError(f'compression {compression!r}: expected zstd, lz4 or none')
        self.path = str(path)
        self._file = _UnbufferedFile(self.path)
        # the Writer takes any object with write/tell/flush (its stubs say IO)
        self._writer = Writer(cast(IO[bytes], self._file), chunk_size=int(chunk_size),
                              compression=comp)
        self._writer.start(profile=PROFILE, library=library)
        self._schemas: dict[tuple[str, str, bytes], int] = {}   # (name, encoding, data) -> id
        #: topic -> (channel id, type name, message encoding)
        self._channels: dict[str, tuple[int, str, str]] = {}
        self._sequence: dict[int, int] = {}
        self._times: dict[int, list[int]] = {}   # channel id -> [count, first, last log time]
        self.message_count = 0
        self._closed = False

    # --- registration ---------------------------------------------------------------------
    def _schema(self, name: str, encoding: str, data: bytes) -> int:
        key = (name, encoding, data)
        sid = self._schemas.get(key)
        if sid is None:
            sid = self._schemas[key] = self._writer.register_schema(name, encoding, data)
        return sid

    def _channel(self, topic: str, type_name: str, encoding: str,
                 make_schema: Callable[[], tuple[str, str, bytes]],
                 metadata: Mapping[str, str] | None = None) -> int:
        entry = self._channels.get(topic)
        if entry is not None:
            if entry[1] != type_name or entry[2] != encoding:
                raise ValueError(f'topic {topic}: already logged as {entry[1]} ({entry[2]}), '
                                 f'not {type_name} ({encoding})')
            return entry[0]
        sid = self._schema(*make_schema())
        cid = self._writer.register_channel(topic, encoding, sid, dict(metadata or {}))
        self._channels[topic] = (cid, type_name, encoding)
        self._sequence[cid] = 0
        return cid

    def ros_channel(self, topic: str, type_name: str, qos_yaml: str | None = None,
                    metadata: Mapping[str, str] | None = None) -> int:
        """Register ``topic`` as a ROS channel of ``pkg/msg/Type``; return the channel id.

        ``qos_yaml`` is rosbag2's ``offered_qos_profiles`` text (default: the ROS default
        profile); ``metadata`` adds string key/values to the channel metadata.
        """
        pkg, name = split_type(type_name)
        full = f'{pkg}/msg/{name}'
        meta = {'offered_qos_profiles': qos_yaml or DEFAULT_QOS_YAML, **(metadata or {})}
        thash = type_hash(full)
        if thash:
            meta['topic_type_hash'] = thash
        return self._channel(
            topic, full, 'cdr',
            lambda: (full, 'ros2msg', message_definition(full).encode('utf-8')), meta)

    # --- writing --------------------------------------------------------------------------
    def _add(self, cid: int, data: Any, log_time_ns: int, publish_time_ns: int | None) -> None:
        self._check_open()
        _check_time(log_time_ns)
        seq = self._sequence[cid] = self._sequence[cid] + 1
        self._writer.add_message(cid, log_time_ns, bytes(data),
                                 log_time_ns if publish_time_ns is None else publish_time_ns,
                                 sequence=seq)
        self.message_count += 1
        times = self._times.setdefault(cid, [0, log_time_ns, log_time_ns])
        times[0] += 1
        times[1], times[2] = min(times[1], log_time_ns), max(times[2], log_time_ns)

    def write_ros_raw(self, topic: str, type_name: str, data: Any, log_time_ns: int,
                      publish_time_ns: int | None = None) -> None:
        """Write CDR bytes ``data`` of type ``pkg/msg/Type`` on ``topic`` at ``log_time_ns``."""
        self._check_open()
        self._add(self.ros_channel(topic, type_name), data, log_time_ns, publish_time_ns)

    def write_ros_fields(self, topic: str, type_name: str, fields: Mapping[str, Any],
                         log_time_ns: int, publish_time_ns: int | None = None) -> None:
        """Encode ``fields`` as a ``pkg/msg/Type`` message (CDR) and write it on ``topic``.

        Parameters
        ----------
        topic : str
        type_name : str
            ``pkg/msg/Type`` (or ``pkg/Type``).
        fields : dict
            Field name -> value; nested messages as dicts, arrays as lists; a missing field
            takes its default (zero, empty).
        log_time_ns, publish_time_ns : int
            Times in ns (publish time defaults to the log time).
        """
        pkg, name = split_type(type_name)
        full = f'{pkg}/msg/{name}'
        self.write_ros_raw(topic, full, _encoder(full)(fields), log_time_ns, publish_time_ns)

    def write_json(self, topic: str, obj: Any, log_time_ns: int, *,
                   schema: Mapping[str, Any] | None = None) -> None:
        """Write ``obj`` as JSON text in a ``std_msgs/msg/String`` message (CDR) on ``topic``.

        Parameters
        ----------
        topic : str
        obj : dict or list
            The result; NaN and inf become ``null`` (JSON has no such numbers).
        log_time_ns : int
            Log time (ns).
        schema : dict, optional
            JSON schema of ``obj``; it goes into the channel metadata (``json_schema``, and its
            ``title`` or else the topic as ``json_schema_name``). One topic keeps the schema of
            its first message.
        """
        self._check_open()
        schema = schema or {'type': 'object'}
        meta = {JSON_SCHEMA_KEY: json.dumps(schema, sort_keys=True),
                JSON_SCHEMA_NAME_KEY: str(schema.get('title') or topic)}
        cid = self.ros_channel(topic, RESULT_TYPE, metadata=meta)
        text = json.dumps(_finite(obj), default=_json_default, allow_nan=False,
                          separators=(',', ':'))
        self._add(cid, _encoder(RESULT_TYPE)({'data': text}), log_time_ns, None)

    def attach(self, name: str, data: bytes | str, *,
               media_type: str = 'application/octet-stream',
               log_time_ns: int | None = None) -> None:
        """Attach a file (``data`` bytes or str) named ``name``; log time in ns (default now)."""
        self._check_open()
        if isinstance(data, str):
            data = data.encode('utf-8')
        now = _now_ns()
        self._writer.add_attachment(create_time=now,
                                    log_time=now if log_time_ns is None else
                                    _check_time(log_time_ns),
                                    name=name, media_type=media_type, data=bytes(data))

    def attach_parameters(self, node_name: str, parameters: Mapping[str, Any], *,
                          log_time_ns: int | None = None) -> None:
        """Attach a node's parameters ({name: value}) as a ``ros__parameters`` YAML file."""
        text = yaml.safe_dump({node_name: {'ros__parameters': dict(parameters)}},
                              sort_keys=True)
        self.attach(f'{node_name.strip("/").replace("/", "_")}_parameters.yaml', text,
                    media_type='application/yaml', log_time_ns=log_time_ns)

    def add_metadata(self, name: str, data: Mapping[str, object]) -> None:
        """Write a metadata record ``name`` with string key/values ``data``."""
        self._check_open()
        self._writer.add_metadata(name, {str(k): str(v) for k, v in data.items()})

    def flush(self) -> None:
        """Finish the chunk in progress and hand it to the operating system."""
        self._check_open()
        self._writer.flush()

    # --- life cycle -----------------------------------------------------------------------
    def _check_open(self) -> None:
        if self._closed:
            raise ValueError(f'{self.path}: the MCAP logger is closed')

    @property
    def closed(self) -> bool:
        """True once ``close()`` has run."""
        return self._closed

    def close(self) -> None:
        """Write the last chunk, the summary, the index and the footer; idempotent."""
        if self._closed:
            return
        self._closed = True
        try:
            self._writer.add_metadata('rosbag2', {'ROS_DISTRO': ROS_DISTRO,
                                                  'serialized_metadata': self._bag_metadata()})
            self._writer.finish()
        finally:
            self._file.close()

    def _bag_metadata(self) -> str:
        """Return the rosbag2 ``BagMetadata`` of the file as YAML (``ros2 bag info`` shows it)."""
        counts = list(self._times.values())
        start = min((c[1] for c in counts), default=0)
        end = max((c[2] for c in counts), default=0)
        topics = []
        for topic, (cid, type_name, encoding) in sorted(self._channels.items()):
            topics.append({'topic_metadata': {
                'name': topic, 'type': type_name, 'serialization_format': encoding,
                'offered_qos_profiles': DEFAULT_QOS_YAML, 'type_description_hash':
                    type_hash(type_name)},
                'message_count': self._times.get(cid, [0])[0]})
        meta = {'rosbag2_bagfile_information': {
            'version': 9, 'storage_identifier': 'mcap',
            'relative_file_paths': [os.path.basename(self.path)],
            'duration': {'nanoseconds': end - start},
            'starting_time': {'nanoseconds_since_epoch': start},
            'message_count': self.message_count, 'topics_with_message_count': topics,
            'compression_format': '', 'compression_mode': '', 'files': [{
                'path': os.path.basename(self.path),
                'starting_time': {'nanoseconds_since_epoch': start},
                'duration': {'nanoseconds': end - start},
                'message_count': self.message_count}],
            'custom_data': {}, 'ros_distro': ROS_DISTRO}}
        return yaml.safe_dump(meta, sort_keys=False)

    def __enter__(self) -> 'McapLogger':
        return self

    def __exit__(self, *exc: object) -> Literal[False]:
        self.close()
        return False


def _now_ns() -> int:
    return int(datetime.datetime.now(datetime.timezone.utc).timestamp() * 1e9)
