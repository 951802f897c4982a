# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""`python -m mp3_analysis` is the `mp3-stability` command line."""

import sys

from mp3_analysis.cli.parser import main

sys.exit(main())
