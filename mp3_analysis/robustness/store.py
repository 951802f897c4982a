# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The result store of a study folder: manifest, streamed rows, final Parquet (no Dask).

``DIR/run.json`` holds what defines the samples (vehicles, parameters and ranges, method, seed,
rows, model, grid); a resumed run must match it. ``DIR/samples.csv`` gets one row per sample
the moment it completes, flushed to disk, in completion order: an interrupted or killed run
keeps every finished sample, and a line torn by a kill is dropped on resume. Floats are written
with ``repr`` (they read back bit for bit); an absent value is an empty field. At the end
``DIR/samples.parquet`` holds the same rows sorted by sample, typed (pyarrow).
"""

import csv
import json
import os
from collections.abc import Iterable, Mapping, Sequence
from typing import IO, Any

import pyarrow as pa
import pyarrow.parquet as pq

from mp3_sim.errors import InputError

MANIFEST = 'run.json'
ROWS = 'samples.csv'
PARQUET = 'samples.parquet'


def column_kind(name: str) -> str:
    """'int', 'str', 'bool' or 'float' for a row column."""
    if name == 'sample':
        return 'int'
    if name in ('status', 'error'):
        return 'str'
    return 'bool' if name.startswith('holds_') else 'float'


def _encode(value: object) -> str:
    if value is None:
        return ''
    if isinstance(value, bool):
        return 'true' if value else 'false'
    if isinstance(value, float):
        return repr(value)
    return str(value)


def _decode(kind: str, text: str) -> str | int | bool | float | None:
    if kind == 'str':
        return text
    if text == '':
        return None
    if kind == 'int':
        return int(text)
    if kind == 'bool':
        if text not in ('true', 'false'):
            raise ValueError(text)
        return text == 'true'
    return float(text)


class ResultStore:
    """Rows of one study folder, streamed as they complete."""

    def __init__(self, out_dir: str, columns: Sequence[str]) -> None:
        """Use ``out_dir`` (which exists) with the row ``columns`` (in order)."""
        self.dir = out_dir
        self.columns = list(columns)
        self.path = os.path.join(out_dir, ROWS)
        self._fh: IO[str] | None = None
        self._writer: Any = None        # csv.writer of _fh

    # ---- manifest ------------------------------------------------------------------------
    def write_manifest(self, manifest: Mapping[str, Any]) -> None:
        """Write ``run.json`` (atomic replace)."""
        tmp = os.path.join(self.dir, MANIFEST + '.tmp')
        with open(tmp, 'w') as fh:
            json.dump(manifest, fh, indent=1)
        os.replace(tmp, os.path.join(self.dir, MANIFEST))

    def check_manifest(self, manifest: Mapping[str, Any]) -> None:
        """Raise InputError unless ``run.json`` defines the same samples as ``manifest``."""
        path = os.path.join(self.dir, MANIFEST)
        try:
            with open(path) as fh:
                old = json.load(fh)
        except (OSError, ValueError):
            raise InputError(f'--resume: {path} is missing or unreadable') from None
        for key, value in manifest.items():
            if old.get(key) != json.loads(json.dumps(value)):
                raise InputError(f'--resume: {self.dir} was run with another {key} '
                                 f'({_short(old.get(key))}, now {_short(value)})')

    # ---- rows ----------------------------------------------------------------------------
    def load(self) -> dict[int, dict[str, Any]]:
        """Return {sample: row} of the complete rows on disk; drop a torn last line."""
        if not os.path.exists(self.path):
            return {}
        with open(self.path, newline='') as fh:
            text = fh.read()
        keep = text[:text.rfind('\n') + 1]      # a kill can leave half a line
        lines = keep.splitlines(keepends=True)
        if not lines:
            return {}
        reader = csv.reader(lines)
        header = next(reader)
        if header != self.columns:
            raise InputError(f'--resume: {self.path} has other columns than this study')
        kinds = [column_kind(c) for c in header]
        rows: dict[int, dict[str, Any]] = {}
        for fields in reader:
            try:
                row: dict[str, Any] = {c: _decode(k, f)
                                       for c, k, f in zip(header, kinds, fields, strict=True)}
            except ValueError:
                continue                        # a damaged line: the sample is recomputed
            rows[row['sample']] = row
        if len(keep) != len(text):
            with open(self.path, 'r+') as fh:
                fh.truncate(len(keep.encode()))
        return rows

    def append(self, row: Mapping[str, Any]) -> None:
        """Write one row and flush it to disk."""
        if self._fh is None:
            new = not os.path.exists(self.path) or os.path.getsize(self.path) == 0
            self._fh = open(self.path, 'a', newline='')  # noqa: SIM115 - open across appends
            self._writer = csv.writer(self._fh, lineterminator='\n')
            if new:
                self._writer.writerow(self.columns)
        self._writer.writerow([_encode(row.get(c)) for c in self.columns])
        self._fh.flush()
        os.fsync(self._fh.fileno())

    def close(self) -> None:
        """Close the streamed file."""
        if self._fh is not None:
            self._fh.close()
            self._fh = None

    def write_parquet(self, rows: Iterable[Mapping[str, Any]]) -> None:
        """Write ``samples.parquet``: the rows sorted by sample, one typed column each."""
        rows = sorted(rows, key=lambda r: r['sample'])
        types = {'int': pa.int64(), 'str': pa.string(), 'bool': pa.bool_(),
                 'float': pa.float64()}
        table = pa.table({c: pa.array([r.get(c) for r in rows], type=types[column_kind(c)])
                          for c in self.columns})
        pq.write_table(table, os.path.join(self.dir, PARQUET))


def _short(value: object) -> str:
    text = json.dumps(value)
    return text if len(text) <= 60 else text[:57] + '...'
