# Copyright 2026 mp3_stability contributors
# SPDX-License-Identifier: Apache-2.0
"""Beyond the linear analysis: Hopf character, limit cycles and their time-domain checks.

Generic numerical cores that know nothing of vehicles:

* :mod:`.forms` -- exact second and third derivative multilinear forms of the reduced vector
  field of a semi-explicit index-1 DAE ``y' = f(y, w, a)``, ``0 = h(y, w, a)`` (an ODE when
  ``w`` is empty), by CasADi forward-mode AD and the implicit-function theorem;
* :mod:`.hopf` -- the first Lyapunov coefficient (Kuznetsov, Elements of Applied Bifurcation
  Theory, 3rd ed., eq. (3.20) / (5.39)), the crossing speed of the pair and the amplitude law
  of the cycle born at the Hopf point;
* :mod:`.collocation` -- periodic orbits of the DAE by Gauss-Legendre collocation on finite
  elements (one sparse Newton system per point, built with CasADi), Floquet multipliers;
* :mod:`.continuation` -- pseudo-arclength continuation of the orbits in the parameter, with
  fold detection.

The vehicle side: :mod:`.vehicle` (the project's Model as such a DAE at a steady state),
:mod:`.timedomain` (the cycles checked with the project's own simulator), and the
sub-commands :mod:`.hopf_cli` (``hopf``) and :mod:`.cycles_cli` (``limit-cycles``).
"""
