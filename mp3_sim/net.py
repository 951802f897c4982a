# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Listening addresses: loopback by default, and a warning that names any wider bind.

The project's servers (the Foxglove WebSocket bridge, the Dask scheduler, workers and
dashboard of the robustness study) have no authentication, so they listen on the loopback
interface unless an explicit option asks for another address; that address is then named in a
warning (docs/contracts.md, "Network exposure").
"""

from __future__ import annotations

import ipaddress

LOOPBACK_HOST = '127.0.0.1'


def split_host(address: str) -> str:
    """Return the host part of ``HOST``, ``HOST:PORT``, ``[V6]:PORT`` or ``:PORT`` ('' = all).

    >>> split_host(':8787'), split_host('127.0.0.1:0'), split_host('[::1]:8787')
    ('', '127.0.0.1', '::1')
    """
    address = address.strip()
    if '://' in address:
        address = address.split('://', 1)[1]
    if address.startswith('['):
        return address[1:address.index(']')]
    if address.count(':') == 1:
        return address.split(':', 1)[0]
    return address


def is_loopback(host: str) -> bool:
    """Return True when ``host`` names only the loopback interface.

    '' and '0.0.0.0' / '::' mean every interface: False.

    >>> is_loopback('localhost'), is_loopback('127.0.0.2'), is_loopback('0.0.0.0')
    (True, True, False)
    """
    host = host.strip()
    if host == 'localhost':
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False        # '' (all interfaces), a host name, an interface address


def wide_bind_warning(what: str, address: str) -> str | None:
    """Return the warning for a server ``what`` listening on ``address``, None on loopback.

    >>> wide_bind_warning('dashboard', ':8787').split(',')[0]
    'dashboard listens on every interface (:8787)'
    >>> wide_bind_warning('dashboard', 'localhost:8787') is None
    True
    """
    host = split_host(address)
    if is_loopback(host):
        return None
    where = 'every interface' if host in ('', '0.0.0.0', '::') else f'the address {host}'
    return (f'{what} listens on {where} ({address}), not only on this machine: anyone who '
            'can reach it has no authentication to pass')
