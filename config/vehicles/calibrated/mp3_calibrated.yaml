name: mp3_calibrated
architecture: three_wheeler
description: MP3-like tilting three-wheeler (public data + engineering estimates, NOT Piaggio data), 75
  kg rider
gravity:
  value: 9.809762562881694
  range:
  - 9.78
  - 9.83
  source: 'standard gravity, rounded as in Meijaard 2007 (reference/meijaard2007_benchmark.yaml g); range:
    sea-level gravity from the equator (9.780) to the poles (9.832) | calibrated (issue 19, mp3-stability
    calibrate): was 9.81, range [9.78, 9.83]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to
    the nominal)'
wheelbase:
  value: 1.4838998140750843
  range:
  - 1.4
  - 1.56
  source: 'estimate: reference/mp3_public.yaml gives 1.547 m only for an MP3 LT with a 14-inch rear (Cycle
    News 2014, low confidence); the 12-inch-rear MP3 is shorter; 1.49 m taken (between that and the Tricity''s
    1.308 m); range: from a Tricity-like layout stretched for 12-inch wheels (1.40) to the 14-inch-rear
    MP3 LT figure 1.547 m (reference/mp3_public.yaml) rounded up | calibrated (issue 19, mp3-stability
    calibrate): was 1.49, range [1.4, 1.56]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to
    the nominal)'
track:
  value: 0.41998905441772594
  range:
  - 0.415
  - 0.425
  source: 'reference/mp3_public.yaml piaggio_mp3.front_track_m.standard (gpone.com 2006-05-11: ''carreggiata
    anteriore di soli 420 mm''); range: published 420 mm; range = rounding of a press figure (+-5 mm)
    | calibrated (issue 19, mp3-stability calibrate): was 0.42, range [0.415, 0.425]; moved to meet C1,
    C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
rear_wheel:
  tyre: mp3_rear_wheel_calibrated.yaml
  radius:
    value: 0.2432599866774946
    range:
    - 0.238
    - 0.248
    source: 'estimate: nominal unloaded radius of a 130/70-12 (6 in rim radius 0.1524 m + 0.70 x 0.130
      m sidewall); the tyre file mp3_rear_130_70_12 is authoritative; range: spread of catalogue overall
      diameters of 130/70-12 tyres (+-5 mm) | calibrated (issue 19, mp3-stability calibrate): was 0.2434,
      range [0.238, 0.248]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  mass:
    value: 8.207867729263734
    range:
    - 6.5
    - 10.0
    source: 'estimate: 130/70-12 scooter tyre ~3.8 kg + cast 12-inch rim ~3.2 kg + 240 mm disc ~1 kg (reference/mp3_public.yaml
      brakes: three 240 mm discs); range: steel vs. cast rim, tyre make; -20/+25 % | calibrated (issue
      19, mp3-stability calibrate): was 8, range [6.5, 10]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest
      pair to the nominal)'
  ixx:
    value: 0.12506865133535136
    range:
    - 0.09
    - 0.15
    source: 'estimate: diametral ~ iyy/2 + m w^2/12 (w ~0.13 m); range: +-25 % (follows iyy/2; keep iyy
      <= 2 ixx) | calibrated (issue 19, mp3-stability calibrate): was 0.12, range [0.0927273, 0.147273];
      moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  iyy:
    value: 0.22929252744814416
    range:
    - 0.17
    - 0.27
    source: 'estimate: tyre 3.8 kg at radius of gyration ~0.20 m (0.15) + rim and disc 4.2 kg at ~0.13
      m (0.07); cf. Sharp 2004 rear 17-inch wheel 0.638 (reference/sharp2004.yaml bodies.rear_wheel) scaled
      by m r^2; range: radius of gyration 0.146-0.18 m for the wheel mass, +-22 % | calibrated (issue
      19, mp3-stability calibrate): was 0.22, range [0.17, 0.27]; moved to meet C1, C2, C3, C4, C5, C6,
      C7 (nearest pair to the nominal)'
rear_unit:
  mass:
    value: 36.07675117083588
    range:
    - 28.0
    - 42.0
    source: 'estimate: 250-300 cc scooter swinging engine unit (engine, CVT, final drive, exhaust, air
      box, swinging-arm link) without the wheel; about 1/6 of the 204 kg vehicle; range: 125-300 cc single-cylinder
      scooter engine units with CVT, 28-42 kg | calibrated (issue 19, mp3-stability calibrate): was 34,
      range [28, 42]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  com:
    value:
    - 0.20744987972375023
    - 0.2914655271779828
    range:
    - - 0.15
      - 0.24
    - - 0.33
      - 0.36
    source: 'estimate: engine unit mass centre between the axle and the pivot, low (typical scooter layout);
      range: anywhere between the axle region and the pivot, low | calibrated (issue 19, mp3-stability
      calibrate): was 0.24, range [0.15, 0.33]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair
      to the nominal) | calibrated (issue 19, mp3-stability calibrate): was 0.3, range [0.24, 0.36]; moved
      to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  inertia:
    value:
      ixx: 0.6002032981542305
      iyy: 1.2804337027290251
      izz: 1.3704641974521599
      ixz: 0.05001694151285255
    range:
      ixx:
      - 0.4
      - 0.9
      ixz:
      - -0.1
      - 0.2
      iyy:
      - 0.9
      - 1.8
      izz:
      - 1.0
      - 1.9
    source: 'estimate: 34 kg box 0.60 x 0.35 x 0.30 m (m(b^2+c^2)/12); small ixz for the forward-up cylinder;
      lateral asymmetry (CVT case on the left) neglected (symmetric schema); range: box dimensions +-20
      % and the mass range; ixz sign not known | calibrated (issue 19, mp3-stability calibrate): was 0.6,
      range [0.437956, 0.832117]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)
      | calibrated (issue 19, mp3-stability calibrate): was 1.28, range [0.934307, 1.77518]; moved to
      meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal) | calibrated (issue 19, mp3-stability
      calibrate): was 1.37, range [1, 1.9]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to
      the nominal) | calibrated (issue 19, mp3-stability calibrate): was 0.05, range [0.0364964, 0.0693431];
      moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  pivot:
    value:
    - 0.52
    - 0.36
    range:
    - - 0.46
      - 0.32
    - - 0.58
      - 0.42
    source: 'estimate: scooter engine-unit pivot (link to the frame) ahead of the unit, above the axle;
      swinging-arm length 0.54 m; range: swinging-arm length 0.48-0.60 m of scooter engine units'
  engine_spin:
    inertia:
      value: 0.009014813046557827
      range:
      - 0.004
      - 0.015
      source: 'estimate: spin inertia of the engine-speed parts about their own (transverse) axis: 250-300
        cc single crank assembly with flywheel-magneto ~0.005 kg m^2 + CVT drive pulley and fan ~0.003;
        range 125 cc to 400 cc units | calibrated (issue 19, mp3-stability calibrate): was 0.008, range
        [0.004, 0.015]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
    gear_ratio:
      value: 8.640432686109143
      range:
      - 5.5
      - 14.0
      source: 'estimate: engine speed / rear wheel speed, positive = same sense as the wheel (two-stage
        gear final drive after the belt: two reversals); CVT: about 12 at 10 m/s (5000 rpm, wheel 400
        rpm) falling to about 6.3 at 30 m/s (7500 rpm, 1180 rpm, R = 0.243 m); 8 = near 20 m/s; range
        = the CVT''s span from low to top ratio | calibrated (issue 19, mp3-stability calibrate): was
        8, range [5.5, 14]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
rear_suspension:
  unit_point:
    value:
    - -0.02
    - 0.31
    range:
    - - -0.06
      - 0.28
    - - 0.02
      - 0.34
    source: 'estimate: twin shock lower mount on the transmission case just behind and above the axle;
      range: +-0.04 m about the estimate'
  body_point:
    value:
    - 0.06
    - 0.64
    range:
    - - 0.0
      - 0.6
    - - 0.12
      - 0.68
    source: 'estimate: upper mount on the frame under the seat; unit length 0.340 m, inclined 14 deg,
      motion ratio (unit stroke / axle travel) 0.987; range: +-0.06 m fore-aft, +-0.04 m height'
  spring:
    stroke:
      value:
      - -0.03
      - 0.0
      - 0.02
      - 0.04
      - 0.06
      - 0.078
      source: 'estimate: unit stroke from 0.03 m extension (top-out) to 0.078 m bump; total 0.108 m =
        0.110 m wheel travel x 0.987 (reference/mp3_public.yaml suspension_travel_m.rear, bikespecs 2008,
        converted)'
    force:
      value:
      - 741.0
      - 1234.0
      - 1563.0
      - 1923.0
      - 2343.0
      - 2811.0
      range:
        rate_scale:
        - 0.7
        - 1.4
      source: 'estimate: both shocks together; 1234 N at stroke 0 = static rear load 1476 N held by the
        unit (moment balance of rear unit + wheel about the pivot); rate 16.4 kN/m rising to 26 kN/m (progressive),
        i.e. a wheel rate of 16 kN/m ~ 1.7 Hz for ~140 kg sprung mass over the rear; range: wheel ride
        frequency 1.4-2.0 Hz (rate_scale scales the table about its value at stroke 0, keeping the static
        load)'
  damping:
    value: 950.0
    range:
    - 500.0
    - 1600.0
    source: 'estimate: ~0.3 of critical at the wheel (2 x 0.3 x sqrt(16 kN/m x 140 kg) = 900 N s/m) /
      motion ratio^2; cf. Sharp 2004 rear unit 11650 N s/m through a 0.55 linkage (reference/sharp2004.yaml);
      range: 0.15-0.5 of critical at the wheel'
main_body:
  mass:
    value: 121.4334734628649
    range:
    - 110.0
    - 135.0
    source: 'estimate: 204 kg vehicle (reference/mp3_public.yaml mass_kg.MP3_250, ''weighs 450 pounds'',
      wet/dry unclear) minus the wheels, rear unit and front assemblies listed here (81.2 kg): frame,
      central tube, bodywork, fuel, battery, tilt-lock hydraulics; range: vehicle mass 199 kg (125 dry)
      to ~215 kg (250 wet) minus the parts listed here (reference/mp3_public.yaml mass_kg) | calibrated
      (issue 19, mp3-stability calibrate): was 122.8, range [110, 135]; moved to meet C1, C2, C3, C4,
      C5, C6, C7 (nearest pair to the nominal)'
  com:
    value:
    - 0.7157223165212702
    - 0.4935233633442198
    range:
    - - 0.68
      - 0.44
    - - 0.8
      - 0.56
    source: 'estimate: chosen so that the kerb vehicle is close to 50/50 (front-heavy tilting front; Tricity
      125 and Niken are reported 50/50, reference/mp3_public.yaml) and the laden front share is 0.46;
      range: kerb front share 0.45-0.55 and +-0.06 m in height | calibrated (issue 19, mp3-stability calibrate):
      was 0.74, range [0.68, 0.8]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)
      | calibrated (issue 19, mp3-stability calibrate): was 0.5, range [0.44, 0.56]; moved to meet C1,
      C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  inertia:
    value:
      ixx: 8.796834385500786
      iyy: 19.663512155825288
      izz: 14.488903693766
      ixz: -1.0349216924118572
    range:
      ixx:
      - 6.0
      - 12.0
      ixz:
      - -3.0
      - 1.0
      iyy:
      - 14.0
      - 26.0
      izz:
      - 10.0
      - 20.0
    source: 'estimate: Sharp 2004 main frame (165 kg: 11.1 / 22.0 / 15.0, reference/sharp2004.yaml bodies.main_frame)
      scaled by mass (0.74), pitch and yaw raised for the long scooter body; ixz < 0 for the high front
      cowl; range: scaled Sharp 2004 frame -30/+40 %; ixz sign not known (independent samples may violate
      the triangle inequality: the loader refuses them) | calibrated (issue 19, mp3-stability calibrate):
      was 8.5, range [6.26316, 11.6316]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the
      nominal) | calibrated (issue 19, mp3-stability calibrate): was 19, range [14, 26]; moved to meet
      C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal) | calibrated (issue 19, mp3-stability calibrate):
      was 14, range [10.3158, 19.1579]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the
      nominal) | calibrated (issue 19, mp3-stability calibrate): was -1, range [-0.736842, -1.36842];
      moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
rider:
  mass:
    value: 65.55297858982058
    range:
    - 55.0
    - 100.0
    source: 'estimate: 75 kg rider (common design rider; Cossalter Table 7.2 has 75 kg = 270 - 195, reference/cossalter.yaml
      masses_kg); range: 5th-percentile woman to 95th-percentile man, clothed | calibrated (issue 19,
      mp3-stability calibrate): was 75, range [55, 100]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest
      pair to the nominal)'
  com:
    value:
    - 0.4983726974745102
    - 0.9704201623084696
    range:
    - - 0.42
      - 0.92
    - - 0.58
      - 1.08
    source: 'estimate: seated upright scooter rider; seat ~0.78 m high, rider mass centre ~0.22 m above
      the seat, 0.5 m ahead of the rear axle; range: +-0.08 m: seat position and posture | calibrated
      (issue 19, mp3-stability calibrate): was 0.5, range [0.42, 0.58]; moved to meet C1, C2, C3, C4,
      C5, C6, C7 (nearest pair to the nominal) | calibrated (issue 19, mp3-stability calibrate): was 1,
      range [0.92, 1.08]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  inertia:
    value:
      ixx: 4.715790614417005
      iyy: 4.421053701015943
      izz: 1.5719302048056685
      ixz: 0.3929825512014171
    range:
      ixx:
      - 3.5
      - 6.5
      ixz:
      - -0.2
      - 0.9
      iyy:
      - 3.3
      - 6.0
      izz:
      - 1.1
      - 2.2
    source: 'estimate: seated rider about its own centre: Sharp 2004 upper body (33.7 kg: 1.43 / 1.35
      / 0.92, reference/sharp2004.yaml) plus ~41 kg legs and pelvis 0.15 m lower, parallel-axis combined;
      ixz > 0 for legs forward-low, head up-rear (z-up axes); range: the mass range and posture; ixz from
      legs-forward to upright | calibrated (issue 19, mp3-stability calibrate): was 4.8, range [3.52,
      6.4]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal) | calibrated (issue
      19, mp3-stability calibrate): was 4.5, range [3.3, 6]; moved to meet C1, C2, C3, C4, C5, C6, C7
      (nearest pair to the nominal) | calibrated (issue 19, mp3-stability calibrate): was 1.6, range [1.17333,
      2.13333]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal) | calibrated (issue
      19, mp3-stability calibrate): was 0.4, range [0.293333, 0.533333]; moved to meet C1, C2, C3, C4,
      C5, C6, C7 (nearest pair to the nominal)'
steering:
  caster:
    value: 0.4588436372432413
    range:
    - 0.4189
    - 0.4887
    source: 'estimate: 26 deg, between Cossalter''s sport tourer 26.8 deg (reference/cossalter.yaml) and
      Sharp 2004''s 24 deg (reference/sharp2004.yaml); usual scooter range 25-28 deg. Not public for the
      MP3 (reference/mp3_public.yaml gaps); range: 24-28 deg: Sharp 2004 (24) to the usual scooter upper
      value (28) | calibrated (issue 19, mp3-stability calibrate): was 0.453786, range [0.4189, 0.4887];
      moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  trail:
    value: 0.0835883692587439
    range:
    - 0.065
    - 0.105
    source: 'estimate: scooters with 12-inch wheels have smaller trail than the 0.0965-0.105 m of sport
      bikes (Sharp 2004, Cossalter); not public for the MP3; range: small-wheel scooters (65-90 mm) to
      the sport-bike value (Cossalter 0.105 m) | calibrated (issue 19, mp3-stability calibrate): was 0.085,
      range [0.065, 0.105]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  damping:
    value: 2.7304710466987565
    range:
    - 0.3
    - 3.0
    source: 'estimate: Cossalter Table 7.2 steering damping 1.0 N m s/rad (reference/cossalter.yaml);
      scooters have no steering damper. Same TOTAL value as scooter_2w, as in the paper''s baseline (Figs.
      6-7); the paper''s Figs. 8-9 use 2x (each of the two steering systems with the two-wheeler''s damping):
      override steering_damping=2x; range: bearing and linkage friction only (no damper): 0.3x-3x Cossalter
      1.0 N m s/rad | calibrated (issue 19, mp3-stability calibrate): was 1, range [0.3, 3]; moved to
      meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  handlebar:
    mass:
      value: 6.0461721229059595
      range:
      - 4.5
      - 8.0
      source: 'estimate: handlebar with controls, mirrors and the central steering column and its linkage
        to the two steering tubes; range: -25/+33 % | calibrated (issue 19, mp3-stability calibrate):
        was 6, range [4.5, 8]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
    com:
      value:
      - 1.1918432230966933
      - 0.8316334377892031
      range:
      - - 1.1
        - 0.76
      - - 1.23
        - 0.88
      source: 'estimate: close to the central steering axis (axis at x = 1.575 - z tan(caster)), high;
        range: +-0.06 m | calibrated (issue 19, mp3-stability calibrate): was 1.165, range [1.1, 1.23];
        moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal) | calibrated (issue 19,
        mp3-stability calibrate): was 0.82, range [0.76, 0.88]; moved to meet C1, C2, C3, C4, C5, C6,
        C7 (nearest pair to the nominal)'
    inertia:
      value:
        ixx: 0.1995095975517482
        iyy: 0.1088234168464081
        izz: 0.14509788912854416
        ixz: 0.027205854211602026
      range:
        ixx:
        - 0.15
        - 0.3
        ixz:
        - 0.0
        - 0.06
        iyy:
        - 0.08
        - 0.18
        izz:
        - 0.11
        - 0.22
      source: 'estimate: 3 kg bar 0.70 m wide (m L^2/12 = 0.12 about x and z) + 3 kg column along the
        axis; range: bar width 0.6-0.8 m and the mass range | calibrated (issue 19, mp3-stability calibrate):
        was 0.22, range [0.15125, 0.3]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the
        nominal) | calibrated (issue 19, mp3-stability calibrate): was 0.12, range [0.0825, 0.163636];
        moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal) | calibrated (issue 19,
        mp3-stability calibrate): was 0.16, range [0.11, 0.218182]; moved to meet C1, C2, C3, C4, C5,
        C6, C7 (nearest pair to the nominal) | calibrated (issue 19, mp3-stability calibrate): was 0.03,
        range [0.020625, 0.0409091]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
front_wheel:
  tyre: mp3_front_wheel_calibrated.yaml
  radius:
    value: 0.23655246555867213
    range:
    - 0.231
    - 0.241
    source: 'estimate: nominal unloaded radius of a 120/70-12 (0.1524 m + 0.70 x 0.120 m); the tyre file
      mp3_front_120_70_12 is authoritative; range: spread of catalogue overall diameters of 120/70-12
      tyres (+-5 mm) | calibrated (issue 19, mp3-stability calibrate): was 0.2364, range [0.231, 0.241];
      moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  mass:
    value: 6.337156005451239
    range:
    - 5.5
    - 8.5
    source: 'estimate: 120/70-12 tyre ~3.4 kg + 12-inch rim ~2.6 kg + 240 mm disc ~1 kg (reference/mp3_public.yaml
      brakes); range: rim, tyre make; +-20 % | calibrated (issue 19, mp3-stability calibrate): was 7,
      range [5.5, 8.5]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  ixx:
    value: 0.09191076917042651
    range:
    - 0.07
    - 0.12
    source: 'estimate: diametral ~ iyy/2 + m w^2/12 (w ~0.12 m); range: +-25 % (follows iyy/2; keep iyy
      <= 2 ixx) | calibrated (issue 19, mp3-stability calibrate): was 0.095, range [0.0726471, 0.117353];
      moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  iyy:
    value: 0.16447190272602638
    range:
    - 0.13
    - 0.21
    source: 'estimate: tyre 3.4 kg at ~0.195 m (0.13) + rim and disc 3.6 kg at ~0.11 m (0.04); cf. Sharp
      2004 front 17-inch 0.484 (reference/sharp2004.yaml), Meijaard benchmark front 0.28 (reference/meijaard2007_benchmark.yaml
      IFyy); range: +-22 % (radius of gyration 0.136-0.173 m) | calibrated (issue 19, mp3-stability calibrate):
      was 0.17, range [0.13, 0.21]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
front_suspension:
  type: lever
  lever_pivot:
    value:
    - 1.6
    - 0.27
    range:
    - - 1.57
      - 0.25
    - - 1.63
      - 0.3
    source: 'estimate: Vespa-style trailing link, pivot 0.11 m ahead of and 0.034 m above the axle (lever
      0.115 m, 17 deg); 0.085 m axle travel = 42 deg of lever rotation; range: lever 0.09-0.14 m, 5-30
      deg'
  lever:
    mass:
      value: 1.4088257990555215
      range:
      - 1.0
      - 2.2
      source: 'estimate: cast aluminium link with axle; range: -33/+47 % | calibrated (issue 19, mp3-stability
        calibrate): was 1.5, range [1, 2.2]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to
        the nominal)'
    com:
      value:
      - 1.54515823826158
      - 0.25322488263644605
      range:
      - - 1.53
        - 0.24
      - - 1.56
        - 0.27
      source: 'estimate: half-way between pivot and axle; range: follows the pivot range | calibrated
        (issue 19, mp3-stability calibrate): was 1.545, range [1.53, 1.56]; moved to meet C1, C2, C3,
        C4, C5, C6, C7 (nearest pair to the nominal) | calibrated (issue 19, mp3-stability calibrate):
        was 0.253, range [0.24, 0.27]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
    inertia:
      value:
        ixx: 0.0008069376158050754
        iyy: 0.0030384688002536796
        izz: 0.002829262751711623
        ixz: -0.0006774291095647547
      range:
        ixx:
        - 0.0005
        - 0.0012
        ixz:
        - -0.0011
        - -0.0003
        iyy:
        - 0.002
        - 0.0045
        izz:
        - 0.0019
        - 0.0042
      source: 'estimate: 1.5 kg bar 0.14 m along the pivot-axle line (m L^2/12 = 0.00245, direction 17
        deg up forward) + 0.0006 for its section; range: mass and length ranges | calibrated (issue 19,
        mp3-stability calibrate): was 0.00081, range [0.000541901, 0.00119508]; moved to meet C1, C2,
        C3, C4, C5, C6, C7 (nearest pair to the nominal) | calibrated (issue 19, mp3-stability calibrate):
        was 0.00305, range [0.00204049, 0.0045]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair
        to the nominal) | calibrated (issue 19, mp3-stability calibrate): was 0.00284, range [0.0019,
        0.00419016]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal) | calibrated
        (issue 19, mp3-stability calibrate): was -0.00068, range [-0.00045493, -0.00100328]; moved to
        meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  steered:
    mass:
      value: 2.7848928429283752
      range:
      - 2.5
      - 6.0
      source: 'estimate: inner steering tube ~1.5 kg + hub carrier / lever bracket and brake caliper ~2.5
        kg; range: -38/+50 %: hub-carrier design unknown | calibrated (issue 19, mp3-stability calibrate):
        was 4, range [2.5, 6]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
    com:
      value:
      - 1.4371302438004394
      - 0.3264995435391614
      range:
      - - 1.41
        - 0.29
      - - 1.48
        - 0.37
      source: 'estimate: 0.03 m ahead of the tube axis (bracket reaching forward to the lever pivot),
        below the lower arm; range: +-0.04 m | calibrated (issue 19, mp3-stability calibrate): was 1.444,
        range [1.41, 1.48]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal) | calibrated
        (issue 19, mp3-stability calibrate): was 0.33, range [0.29, 0.37]; moved to meet C1, C2, C3, C4,
        C5, C6, C7 (nearest pair to the nominal)'
    inertia:
      value:
        ixx: 0.026314239720368195
        iyy: 0.034702275441329575
        izz: 0.01532849080922729
        ixz: 0.007029689510829332
      range:
        ixx:
        - 0.017
        - 0.04
        ixz:
        - 0.004
        - 0.011
        iyy:
        - 0.022
        - 0.052
        izz:
        - 0.01
        - 0.023
      source: 'estimate: principal 0.012 about the tube axis, 0.030 normal to it in the x-z plane, 0.035
        about y (0.3 m long assembly, m L^2/12), rotated by the caster; range: mass range, length 0.25-0.35
        m | calibrated (issue 19, mp3-stability calibrate): was 0.02654, range [0.0171669, 0.0394309];
        moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal) | calibrated (issue 19,
        mp3-stability calibrate): was 0.035, range [0.0226391, 0.052]; moved to meet C1, C2, C3, C4, C5,
        C6, C7 (nearest pair to the nominal) | calibrated (issue 19, mp3-stability calibrate): was 0.01546,
        range [0.01, 0.0229691]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)
        | calibrated (issue 19, mp3-stability calibrate): was 0.00709, range [0.00458603, 0.0105337];
        moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  spring:
    stroke:
      value:
      - -0.025
      - 0.0
      - 0.02
      - 0.04
      - 0.06
      source: 'estimate: axle travel from 0.025 m extension (top-out) to 0.06 m bump; total 0.085 m (reference/mp3_public.yaml
        suspension_travel_m.front, bikespecs 2008, converted)'
    force:
      value:
      - 395.0
      - 530.0
      - 638.0
      - 768.0
      - 938.0
      range:
        rate_scale:
        - 0.7
        - 1.4
      source: 'estimate: one side; 530 N at stroke 0 = static front load per wheel 631 N minus wheel and
        lever weight (lever moment balance); 5.4 kN/m rising to 8.5 kN/m at the axle (~1.6 Hz for ~53
        kg sprung mass per side); range: ride frequency 1.3-1.9 Hz (rate_scale scales the table about
        its value at stroke 0)'
  damping:
    value: 330.0
    range:
    - 170.0
    - 550.0
    source: 'estimate: ~0.3 of critical at the axle (2 x 0.3 x sqrt(5.4 kN/m x 53 kg) = 320 N s/m), one
      side; range: 0.15-0.5 of critical at the axle'
four_link:
  tube_offset:
    value: 0.05596578652266383
    range:
    - 0.02
    - 0.12
    source: 'estimate: wheel mid-plane outboard of its steering tube by half a 120 mm tyre + 0.02 m hub-carrier
      clearance (single-sided hub; reference/mp3_public.yaml architecture); tube axes at y = +-0.13 m;
      range: THE MAIN UNKNOWN of the front end (not published): from a near-zero kingpin offset with the
      tube above the tyre (0.02 m) to a tube beside the tyre shoulder with clearance (0.06 m half width
      + 0.02 m tube radius + 0.04 m, i.e. 0.12 m); over this range the wobble at 30 m/s moves from 10.4
      Hz (z 0.04) to 6.7 Hz (z 0.11), simplified model (config/vehicles/CHANGES.md) | calibrated (issue
      19, mp3-stability calibrate): was 0.08, range [0.02, 0.12]; moved to meet C1, C2, C3, C4, C5, C6,
      C7 (nearest pair to the nominal)'
  upper_arm:
    mass:
      value: 2.5077830323222083
      range:
      - 1.8
      - 3.6
      source: 'estimate: pair of cast-aluminium arms (front and rear plates) ~1.3 kg each (reference/mp3_public.yaml:
        four cast-aluminium arms); range: -30/+40 % | calibrated (issue 19, mp3-stability calibrate):
        was 2.6, range [1.8, 3.6]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
    pivot:
      value:
      - 1.3016366340866845
      - 0.5604234559577244
      range:
      - - 1.27
        - 0.52
      - - 1.34
        - 0.6
      source: 'estimate: on the central frame tube (steering axis), 0.56 m high; range: +-0.04 m along
        the central tube | calibrated (issue 19, mp3-stability calibrate): was 1.302, range [1.27, 1.34];
        moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal) | calibrated (issue 19,
        mp3-stability calibrate): was 0.56, range [0.52, 0.6]; moved to meet C1, C2, C3, C4, C5, C6, C7
        (nearest pair to the nominal)'
    inertia:
      value:
        ixx: 0.026979392497415742
        iyy: 0.003996947036654184
        izz: 0.026979392497415742
        ixz: 0.0
      range:
        ixx:
        - 0.018
        - 0.038
        ixz:
        - -0.003
        - 0.003
        iyy:
        - 0.002
        - 0.007
        izz:
        - 0.018
        - 0.038
      source: 'estimate: bar 0.34 m along y (m L^2/12 = 0.025) + section; plates 0.08 m apart fore-aft
        give iyy; range: mass range, arm span 0.30-0.38 m | calibrated (issue 19, mp3-stability calibrate):
        was 0.027, range [0.018, 0.038]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the
        nominal) | calibrated (issue 19, mp3-stability calibrate): was 0.004, range [0.00266667, 0.00562963];
        moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal) | calibrated (issue 19,
        mp3-stability calibrate): was 0.027, range [0.018, 0.038]; moved to meet C1, C2, C3, C4, C5, C6,
        C7 (nearest pair to the nominal) | calibrated (issue 19, mp3-stability calibrate): was 0, range
        [0, 0]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  lower_arm:
    mass:
      value: 2.4829221970352573
      range:
      - 1.8
      - 3.6
      source: 'estimate: as the upper arm; range: as the upper arm | calibrated (issue 19, mp3-stability
        calibrate): was 2.6, range [1.8, 3.6]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair
        to the nominal)'
    pivot:
      value:
      - 1.3896582491313914
      - 0.3804422000854199
      range:
      - - 1.36
        - 0.34
      - - 1.42
        - 0.42
      source: 'estimate: on the central frame tube (steering axis), 0.18 m below the upper arm; range:
        +-0.04 m along the central tube | calibrated (issue 19, mp3-stability calibrate): was 1.39, range
        [1.36, 1.42]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal) | calibrated
        (issue 19, mp3-stability calibrate): was 0.38, range [0.34, 0.42]; moved to meet C1, C2, C3, C4,
        C5, C6, C7 (nearest pair to the nominal)'
    inertia:
      value:
        ixx: 0.02697939249741573
        iyy: 0.003996947036654182
        izz: 0.02697939249741573
        ixz: 0.0
      range:
        ixx:
        - 0.018
        - 0.038
        ixz:
        - -0.003
        - 0.003
        iyy:
        - 0.002
        - 0.007
        izz:
        - 0.018
        - 0.038
      source: 'estimate: as the upper arm; range: as the upper arm | calibrated (issue 19, mp3-stability
        calibrate): was 0.027, range [0.018, 0.038]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest
        pair to the nominal) | calibrated (issue 19, mp3-stability calibrate): was 0.004, range [0.00266667,
        0.00562963]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal) | calibrated
        (issue 19, mp3-stability calibrate): was 0.027, range [0.018, 0.038]; moved to meet C1, C2, C3,
        C4, C5, C6, C7 (nearest pair to the nominal) | calibrated (issue 19, mp3-stability calibrate):
        was 0, range [0, 0]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  tube:
    mass:
      value: 1.4052299871889748
      range:
      - 1.0
      - 2.2
      source: 'estimate: outer (non-steering) tube joining the arm ends, with its bearings; range: -33/+47
        % | calibrated (issue 19, mp3-stability calibrate): was 1.5, range [1, 2.2]; moved to meet C1,
        C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
    com:
      value:
      - 1.3457560880024138
      - 0.47028140223617065
      range:
      - - 1.32
        - 0.44
      - - 1.37
        - 0.5
      source: 'estimate: on the tube axis, half-way between the arms; range: on the tube axis, +-0.03
        m | calibrated (issue 19, mp3-stability calibrate): was 1.346, range [1.32, 1.37]; moved to meet
        C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal) | calibrated (issue 19, mp3-stability
        calibrate): was 0.47, range [0.44, 0.5]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair
        to the nominal)'
    inertia:
      value:
        ixx: 0.007019063122378166
        iyy: 0.008498865604019147
        izz: 0.00227969571496043
        ixz: 0.0030295956211974133
      range:
        ixx:
        - 0.0045
        - 0.0105
        ixz:
        - 0.0019
        - 0.0045
        iyy:
        - 0.0055
        - 0.0125
        izz:
        - 0.0015
        - 0.0034
      source: 'estimate: tube 0.26 m long (m L^2/12 = 0.0085 normal to its axis, 0.0008 about it), rotated
        by the caster; range: mass range, length 0.22-0.30 m | calibrated (issue 19, mp3-stability calibrate):
        was 0.00702, range [0.00461842, 0.0103235]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest
        pair to the nominal) | calibrated (issue 19, mp3-stability calibrate): was 0.0085, range [0.00559211,
        0.0125]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal) | calibrated (issue
        19, mp3-stability calibrate): was 0.00228, range [0.0015, 0.00335294]; moved to meet C1, C2, C3,
        C4, C5, C6, C7 (nearest pair to the nominal) | calibrated (issue 19, mp3-stability calibrate):
        was 0.00303, range [0.00199342, 0.00445588]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest
        pair to the nominal)'
aero:
  rho:
    value: 1.2438361114413508
    range:
    - 1.1
    - 1.3
    source: 'ISA sea-level air density; range: sea level to ~1000 m, -10 to +35 deg C | calibrated (issue
      19, mp3-stability calibrate): was 1.225, range [1.1, 1.3]; moved to meet C1, C2, C3, C4, C5, C6,
      C7 (nearest pair to the nominal)'
  cd_area:
    value: 0.6370059447673576
    range:
    - 0.42
    - 0.7
    source: 'estimate: upright scooter rider behind a screen, wide front; Cossalter''s sport tourer 0.467
      m^2 (reference/cossalter.yaml aero) raised for the upright posture and the twin-wheel front; range:
      Cossalter sport tourer 0.467 m^2 to a large upright scooter with top box | calibrated (issue 19,
      mp3-stability calibrate): was 0.55, range [0.42, 0.7]; moved to meet C1, C2, C3, C4, C5, C6, C7
      (nearest pair to the nominal)'
  centre_of_pressure:
    value:
    - 0.75
    - 0.9130790319135647
    range:
    - - 0.6
      - 0.7
    - - 0.9
      - 1.0
    source: 'estimate: high, between the screen and the upright rider; Cossalter 0.35 m height is for
      a crouched sport-tourer rider; range: +-0.15 m | calibrated (issue 19, mp3-stability calibrate):
      was 0.85, range [0.7, 1]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
frame_twist:
  pivot:
    value:
    - 1.234
    - 0.7
    range:
    - - 1.19
      - 0.6
    - - 1.28
      - 0.8
    source: 'estimate: on the steering axis 0.70 m above the ground (the head''s lower bearing, where
      the front frame meets the underbone tube); range: +-0.1 m along the head'
  stiffness:
    value: 34100.0
    range:
    - 10000.0
    - 60000.0
    source: 'reference/sharp2004_compliance.yaml sharp_limebeer_2001.frame_twist_stiffness (a sport machine''s
      frame; no scooter value is published); range: estimate: 10 kN m/rad (a soft steel-tube underbone)
      to Sharp 1994''s 61.2 kN m/rad. The two-wheeler''s wobble is unstable over 9.3-25.6 m/s at 25 kN
      m/rad (docs/data_sources.md)'
  damping:
    value: 99.7
    range:
    - 35.0
    - 150.0
    source: 'reference/sharp2004_compliance.yaml sharp_limebeer_2001.frame_twist_damping; range: estimate:
      Sharp''s damping/stiffness ratio (2.9 ms) over the stiffness range, and +50 %'
rider_lean:
  pivot:
    value:
    - 0.5
    - 0.82
    range:
    - - 0.44
      - 0.76
    - - 0.56
      - 0.88
    source: 'estimate: the hips on the seat (seat ~0.78 m high); range: +-0.06 m, seat position and posture'
  stiffness:
    value: 10000.0
    range:
    - 5000.0
    - 20000.0
    source: 'reference/sharp2004_compliance.yaml sharp_limebeer_2001.rider_upper_body_roll_stiffness (a
      sports rider; taken for the scooter rider too); range: estimate: relaxed to tense rider, factor
      2 each way'
  damping:
    value: 85.2
    range:
    - 40.0
    - 170.0
    source: 'reference/sharp2004_compliance.yaml sharp_limebeer_2001.rider_upper_body_roll_damping; range:
      estimate: factor 2 each way'
  upper_body:
    mass_share:
      value: 0.5466666666666666
      range:
      - 0.45
      - 0.62
      source: 'estimate: trunk, head and arms as a share of the rider: 41 kg of the 75 kg rider (Dempster''s
        segment fractions give 0.58-0.68 with the upper arms; Sharp et al. 2004 source A 33.7 kg of a
        ~72 kg rider); a share, so that a sampled rider mass keeps the split physical (issue 19); range:
        34-46.5 kg of a 75 kg rider'
    com_offset:
      value:
      - -0.07869345938805025
      - 0.2623115312935009
      range:
      - - -0.13
        - 0.13
      - - 0.0
        - 0.39
      source: 'estimate: the upper body''s mass centre relative to the rider''s, in the rider''s radius
        of gyration sqrt((ixx + iyy + izz) / m) = 0.3812 m: 0.03 m behind and 0.10 m above it, i.e. [0.47,
        1.10] for the rider at [0.50, 1.00] (0.28 m above the hips, upright); with the legs and pelvis
        (34 kg) at [0.536, 0.879]; it scales with the rider''s size and moves with the rider''s mass centre;
        range: 0-0.05 m behind, 0.05-0.15 m above (posture)'
    inertia_share:
      value: 0.44665911664779184
      range:
      - 0.3
      - 0.6
      source: 'estimate: the upper body''s share of the rider''s inertia left after the parallel-axis
        terms of the two parts (SCHEMA.md); 0.4467 keeps its roll inertia at 1.74 kg m^2 (Sharp et al.
        2004''s upper body 1.428 kg m^2 for 33.68 kg, scaled by 41 / 33.68); issue 19: was an absolute
        tensor {1.74, 1.64, 1.12, 0}, now {1.740, 1.570, 0.678, 0.057}; range: 0.3-0.6 (both parts stay
        physical over every range here)'
