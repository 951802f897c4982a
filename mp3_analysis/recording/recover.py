# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Recover an MCAP file whose writer died (no summary, no footer, maybe a torn last record).

The data section is scanned record by record (opcode, 8-byte length, body). Every complete
record is kept: schemas, channels and messages outside chunks, attachments, metadata, and each
chunk that decompresses and passes its CRC. A record cut short by the end of the file (usually
the chunk being written when the process was killed), or a chunk that fails its CRC, is
dropped and counted. The kept records are rewritten, in file order, into a new file with a
fresh summary and index, so every reader opens it.

A chunk that fails in the middle of the file does not stop the scan: the following records
are still recovered, and messages whose channel was only defined in a dropped chunk are
counted as dropped.
"""

import io
import os
import struct
from dataclasses import dataclass, field
from collections.abc import Iterator
from typing import Any

from mcap.data_stream import ReadDataStream
from mcap.opcode import Opcode
from mcap.records import Attachment, Channel, Chunk, Header, Message, Metadata, Schema
from mcap.stream_reader import breakup_chunk
from mcap.writer import CompressionType, Writer

from mp3_sim.errors import InputError

MAGIC = b'\x89MCAP0\r\n'
_HEAD = struct.Struct('<BQ')


@dataclass
class RecoveryReport:
    """What ``recover`` kept and dropped (counts; sizes in bytes)."""

    messages: int = 0
    chunks: int = 0
    channels: int = 0
    schemas: int = 0
    attachments: int = 0
    metadata: int = 0
    had_footer: bool = False
    dropped_chunks: int = 0
    dropped_messages: int = 0
    dropped_bytes: int = 0
    notes: list = field(default_factory=list)

    @property
    def lost_anything(self) -> bool:
        """True if a chunk, a message or trailing bytes were dropped."""
        return bool(self.dropped_chunks or self.dropped_messages or self.dropped_bytes)

    def summary(self) -> str:
        """One line for stderr: what was recovered and whether anything was dropped."""
        kept = (f'recovered {self.messages} messages on {self.channels} channels '
                f'({self.chunks} chunks, {self.attachments} attachments, '
                f'{self.metadata} metadata)')
        if not self.lost_anything:
            if self.had_footer:
                return f'{kept}; the input was complete'
            return (f'{kept}; nothing in the file dropped (no footer: the writer died, and '
                    'the chunk it was still filling, at most one, never reached the file)')
        lost = [f'{self.dropped_chunks} incomplete or corrupt chunk(s)'] \
            if self.dropped_chunks else []
        if self.dropped_messages:
            lost.append(f'{self.dropped_messages} messages without a channel')
        if self.dropped_bytes:
            lost.append(f'{self.dropped_bytes} trailing bytes of a torn record')
        return f'{kept}; dropped: ' + ', '.join(lost)


def _records(data: Any, start: int, report: RecoveryReport) -> Iterator[tuple[int, bytes]]:
    """Yield (opcode, body) of every complete top-level record from ``start``."""
    pos, end = start, len(data)
    while pos < end:
        if end - pos < _HEAD.size:
            report.dropped_bytes += end - pos
            report.notes.append(f'torn record header at byte {pos}')
            return
        opcode, length = _HEAD.unpack_from(data, pos)
        body_start = pos + _HEAD.size
        if length > end - body_start:
            report.dropped_bytes += end - pos
            if opcode == Opcode.CHUNK:
                report.dropped_chunks += 1
            report.notes.append(f'record 0x{opcode:02x} at byte {pos} is cut short')
            return
        yield opcode, data[body_start:body_start + length]
        pos = body_start + length
        if opcode in (Opcode.FOOTER, Opcode.DATA_END):
            return


def _parse(cls: Any, body: bytes, *extra: Any) -> Any:
    return cls.read(ReadDataStream(io.BytesIO(body)), *extra)


class _Rewriter:
    """Map the input's schema and channel ids to the output writer's."""

    def __init__(self, writer: Writer, report: RecoveryReport) -> None:
        self.w = writer
        self.report = report
        self.schemas: dict[int, int] = {}       # input schema id -> output id
        self.channels: dict[int, int] = {}      # input channel id -> output id
        self.pending: dict[int, Schema] = {}    # input schema id -> Schema, registered when used

    def schema(self, rec: Any) -> None:
        self.pending.setdefault(rec.id, rec)

    def channel(self, rec: Any) -> None:
        if rec.id in self.channels:
            return
        sid = 0
        if rec.schema_id:
            if rec.schema_id not in self.schemas:
                sch = self.pending.get(rec.schema_id)
                if sch is None:
                    self.report.notes.append(f'channel {rec.topic}: schema {rec.schema_id} lost')
                    return
                self.schemas[rec.schema_id] = self.w.register_schema(sch.name, sch.encoding,
                                                                     sch.data)
                self.report.schemas += 1
            sid = self.schemas[rec.schema_id]
        self.channels[rec.id] = self.w.register_channel(rec.topic, rec.message_encoding, sid,
                                                        dict(rec.metadata))
        self.report.channels += 1

    def message(self, rec: Any) -> None:
        cid = self.channels.get(rec.channel_id)
        if cid is None:
            self.report.dropped_messages += 1
            return
        self.w.add_message(cid, rec.log_time, rec.data, rec.publish_time, rec.sequence)
        self.report.messages += 1

    def inner(self, rec: Any) -> None:
        if isinstance(rec, Schema):
            self.schema(rec)
        elif isinstance(rec, Channel):
            self.channel(rec)
        elif isinstance(rec, Message):
            self.message(rec)


def recover(in_path: str | os.PathLike[str], out_path: str | os.PathLike[str], *,
            chunk_size: int = 64 * 1024) -> RecoveryReport:
    """Rewrite the complete records of ``in_path`` into a valid, indexed ``out_path``.

    Returns a ``RecoveryReport``. Raises ``InputError`` if ``in_path`` is missing or is not an
    MCAP file, or if both paths are the same file.
    """
    in_path, out_path = os.fspath(in_path), os.fspath(out_path)
    if not os.path.isfile(in_path):
        raise InputError('no such file', where=in_path)
    if os.path.exists(out_path) and os.path.samefile(in_path, out_path):
        raise InputError('the output must not be the input file', where=out_path)
    with open(in_path, 'rb') as fh:
        data = fh.read()
    if not data.startswith(MAGIC):
        raise InputError('not an MCAP file (bad magic bytes)', where=in_path)
    report = RecoveryReport()
    records = _records(data, len(MAGIC), report)
    first = next(records, None)
    if first is None or first[0] != Opcode.HEADER:
        raise InputError('not an MCAP file (no header record)', where=in_path)
    header = _parse(Header, first[1])
    writer = Writer(out_path, chunk_size=chunk_size, compression=CompressionType.ZSTD)
    writer.start(profile=header.profile, library=header.library or 'mp3_stability recover')
    rw = _Rewriter(writer, report)
    try:
        for opcode, body in records:
            if opcode == Opcode.CHUNK:
                try:
                    inner = breakup_chunk(_parse(Chunk, body), validate_crc=True)
                except Exception as exc:  # a corrupt chunk of any kind: drop it, go on
                    report.dropped_chunks += 1
                    report.notes.append(f'chunk dropped: {exc}')
                    continue
                report.chunks += 1
                for rec in inner:
                    rw.inner(rec)
            elif opcode == Opcode.SCHEMA:
                rw.schema(_parse(Schema, body))
            elif opcode == Opcode.CHANNEL:
                rw.channel(_parse(Channel, body))
            elif opcode == Opcode.MESSAGE:
                rw.message(_parse(Message, body, len(body)))
            elif opcode == Opcode.ATTACHMENT:
                att = _parse(Attachment, body)
                writer.add_attachment(att.create_time, att.log_time, att.name, att.media_type,
                                      att.data)
                report.attachments += 1
            elif opcode == Opcode.METADATA:
                meta = _parse(Metadata, body)
                writer.add_metadata(meta.name, dict(meta.metadata))
                report.metadata += 1
            elif opcode in (Opcode.FOOTER, Opcode.DATA_END):
                report.had_footer = True
            # Indexes, statistics and summary offsets are rebuilt by the writer.
    finally:
        writer.finish()
    return report
