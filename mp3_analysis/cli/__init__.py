# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""The `mp3-stability` command line: the parser (`parser`) and one module per sub-command.

Sub-commands: `eigen`, `events`, `critical`, `trim` (eigen); `simulate`; `study`; `mcap-recover`
(mcap); `tyre`; `validate-sharp1971` (validate); `params`; `urdf`; `robustness`. Each module
exposes ``register(subparsers)``; `common` holds the options they share. The entry point is
``mp3_analysis.cli.parser:main``.
"""
