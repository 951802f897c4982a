# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Where the shipped configuration lives: the source tree's ``config/``, else the install's.

No ROS here (a core imports nothing of ROS): the installed configuration is found from where
this package itself is installed. ``setup.py`` puts ``config/`` in ``<prefix>/share/
mp3_stability/config`` and the Python packages in ``<prefix>/lib/pythonX.Y/site-packages``, so
the share folder is ``share/mp3_stability/config`` under one of the package's parent folders:
the same folder ament's index would name for the prefix the package was installed into.
``MP3_STABILITY_CONFIG`` names another configuration folder explicitly.
"""

import os

PACKAGE = 'mp3_stability'
#: The folder holding mp3_sim, mp3_driver and mp3_analysis (the source tree, a colcon build
#: folder, or site-packages).
PACKAGE_ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def config_dir(*parts: str) -> str:
    """Return a folder of the shipped configuration.

    Parameters
    ----------
    *parts : str
        Sub-folders below ``config/`` (``config_dir('tyres')`` -> ``.../config/tyres``).

    Returns
    -------
    str
        ``$MP3_STABILITY_CONFIG/<parts>`` when that variable is set; else the source tree's
        folder when it exists (a checkout or a ``--symlink-install``), else the installed
        share's (:func:`installed_config`); the source path when neither exists.

    Examples
    --------
    >>> os.path.basename(config_dir('vehicles'))
    'vehicles'
    """
    explicit = os.environ.get('MP3_STABILITY_CONFIG')
    if explicit:
        return os.path.join(explicit, *parts)
    source = os.path.join(PACKAGE_ROOT, 'config', *parts)
    if os.path.isdir(source):
        return source
    share = installed_config(PACKAGE_ROOT, *parts)
    return share if share is not None else source


def installed_config(package_root: str, *parts: str) -> 'str | None':
    """Return ``<prefix>/share/mp3_stability/config/<parts>`` above ``package_root``, or None.

    ``package_root`` is the folder the Python packages are installed in; every parent folder is
    tried as the install prefix, nearest first.
    """
    folder = os.path.abspath(package_root)
    while True:
        share = os.path.join(folder, 'share', PACKAGE, 'config', *parts)
        if os.path.isdir(share):
            return share
        parent = os.path.dirname(folder)
        if parent == folder:
            return None
        folder = parent
