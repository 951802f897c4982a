# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Compile CasADi functions to a shared library once, and cache it.

docs/numerics.md: CasADi SX generated as C and compiled with gcc is ~70x faster per call than the
CasADi virtual machine, but gcc takes tens of seconds on large expressions. The library is
therefore cached under a key made of the functions' *structure* (their serialization, which
holds no parameter values because parameters are function inputs), the CasADi version and the
compiler flags. One library per model architecture and variant serves every parameter set.

Cache folder: ``$MP3_STABILITY_CACHE`` or ``~/.cache/mp3_stability``. Set
``MP3_STABILITY_NO_COMPILE=1`` (or have no C compiler) to use the virtual machine; the numbers
are the same, only slower.
"""

import fcntl
import hashlib
import os
import platform
import shutil
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterable, Sequence
from typing import Any

import casadi as ca

DEFAULT_FLAGS = ('-O1', '-fPIC', '-shared', '-fno-math-errno')


def cache_dir() -> str:
    """Return the cache folder (created if missing)."""
    root = os.environ.get('MP3_STABILITY_CACHE') or os.path.join(
        os.path.expanduser('~'), '.cache', 'mp3_stability')
    os.makedirs(root, exist_ok=True)
    return root


def compiler() -> str | None:
    """Return the C compiler path, or None when compiling is off or impossible."""
    if os.environ.get('MP3_STABILITY_NO_COMPILE', '') not in ('', '0'):
        return None
    return shutil.which(os.environ.get('CC', 'gcc')) or shutil.which('cc')


def _cpu_signature() -> str:
    """Return the CPU's model and feature flags (code built with -march=native runs only there)."""
    try:
        with open('/proc/cpuinfo') as fh:
            lines = [ln for ln in fh if ln.startswith(('model name', 'flags', 'Features'))]
        return ''.join(sorted(set(lines)))
    except OSError:
        return platform.machine() + platform.processor()


def structure_key(functions: Iterable[Any], flags: Sequence[str] = DEFAULT_FLAGS) -> str:
    """Hash of the functions' structure, CasADi version and flags (16 hex digits).

    With ``-march=native`` the CPU's features enter the key too, so a cache folder shared
    between machines never hands one machine another's instructions.
    """
    h = hashlib.sha256()
    h.update(ca.__version__.encode())  # type: ignore[attr-defined]  # casadi.pyi omits it
    h.update(' '.join(flags).encode())
    if any('native' in f for f in flags):
        h.update(_cpu_signature().encode())
    for f in functions:
        h.update(f.name().encode())
        h.update(f.serialize().encode())
    return h.hexdigest()[:16]


def compile_functions(name: str, functions: Iterable[Any], *, flags: Sequence[str] = DEFAULT_FLAGS,
                      verbose: bool = True) -> dict[str, Any]:
    """Return compiled versions of ``functions`` (a list of ca.Function), keyed by name.

    The first call generates C and runs the compiler (progress on stderr); later calls with the
    same structure load the cached library. Concurrent processes serialise on a file lock, so
    a test session and a benchmark never compile the same library twice. Without a compiler,
    the original functions (CasADi virtual machine) are returned.
    """
    functions = list(functions)
    cc = compiler()
    if cc is None:
        return {f.name(): f for f in functions}
    key = structure_key(functions, flags)
    folder = cache_dir()
    lib = os.path.join(folder, f'{name}_{key}.so')
    with open(os.path.join(folder, f'{name}_{key}.lock'), 'w') as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not os.path.exists(lib):
            _build(name, functions, cc, flags, lib, verbose)
    return {f.name(): ca.external(f.name(), lib) for f in functions}


def _build(name: str, functions: list[Any], cc: str, flags: Sequence[str], lib: str,
           verbose: bool) -> None:
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix='mp3cg_') as tmp:
        cg = ca.CodeGenerator(f'{name}.c', {'with_header': False})
        for f in functions:
            cg.add(f)
        cwd = os.getcwd()
        try:
            os.chdir(tmp)
            cg.generate()
        finally:
            os.chdir(cwd)
        src = os.path.join(tmp, f'{name}.c')
        if verbose:
            size = os.path.getsize(src) / 1e6
            print(f'[mp3_stability] compiling {name} ({size:.1f} MB of C), once per cache...',
                  file=sys.stderr, flush=True)
        tmp_lib = os.path.join(tmp, 'lib.so')
        res = subprocess.run([cc, *flags, src, '-o', tmp_lib, '-lm'],
                             check=False, capture_output=True, text=True)
        if res.returncode != 0:
            raise RuntimeError(f'compiling {name} failed: {res.stderr.strip()[:500]}')
        # Atomic move into the cache: a reader never sees a half-written library.
        part = lib + f'.{os.getpid()}.part'
        shutil.copyfile(tmp_lib, part)
        os.replace(part, lib)
    if verbose:
        print(f'[mp3_stability] compiled {name} in {time.perf_counter() - t0:.1f} s',
              file=sys.stderr, flush=True)
