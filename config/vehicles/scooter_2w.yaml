# Reference two-wheeler for the MP3-like three-wheeler (mp3.yaml): the paper's "two-wheeler
# with similar geometric and inertial properties" (Sponziello, Frendo, Guiggiani, SAE
# 2008-32-0062). NOT data of a real scooter and NOT Piaggio data: public data + estimates.
#
# IDENTICAL to mp3.yaml (same numbers and sources, copied; test_vehicle_params checks it):
# gravity, wheelbase, rear_wheel, rear_unit, rear_suspension, main_body, rider, aero,
# steering.caster, steering.trail, steering.damping (same TOTAL, as in the paper's baseline),
# steering.handlebar, and the lever geometry (lever_pivot, lever).
#
# The front is ONE steering wheel (the same 120/70-12 wheel as one MP3 front). How the front was
# matched to the MP3's two front assemblies + four-link + handlebar (39.2 kg):
#  - same total front mass (39.2 kg) and the same front mass centre, hence the same total mass
#    (279.0 kg), mass centre (x 0.687, z 0.588 m) and static load split (front 0.461);
#  - same total steering inertia about the steering axis (0.566 kg m^2: handlebar + both MP3
#    assemblies about their own tube axes, incl. their 0.08 m offset);
#  - the spinning front wheel is a single MP3 wheel: the front spin inertia is 0.17 kg m^2
#    instead of the MP3's 2 x 0.17 - this is the gyroscopic difference the paper discusses.
# So the "steered" fork below carries the mass of the second wheel, second lever, both MP3 steered
# parts, the four-link arms and tubes (24.7 kg), with its in-plane inertia tensor = that of those
# parts about its mass centre, plus a term along the steering axis (+0.105 kg m^2) that restores
# the MP3's lateral-offset contribution to the steer inertia. The total vehicle inertia tensor
# then differs from the MP3's only by the lateral offsets of the MP3 front parts (about +1 kg m^2
# in roll and yaw for the MP3, about 3 % of the totals).
# Front spring and damper: the single wheel carries the load of both MP3 fronts, so the rate and
# damping are doubled (same ride frequency) and the force at stroke 0 is the static load.
name: scooter_2w
architecture: two_wheeler
description: "reference two-wheeler of the MP3-like vehicle: same rear, main body, rider, geometry; one front wheel (public data + estimates)"

gravity: {value: 9.81, source: "standard gravity, rounded as in Meijaard 2007 (reference/meijaard2007_benchmark.yaml g)"}
wheelbase: {value: 1.49, source: "estimate: reference/mp3_public.yaml gives 1.547 m only for an MP3 LT with a 14-inch rear (Cycle News 2014, low confidence); the 12-inch-rear MP3 is shorter; 1.49 m taken (between that and the Tricity's 1.308 m)"}

rear_wheel:
  tyre: mp3_rear_130_70_12     # reference/mp3_public.yaml tyres.original_2006.rear (powersportsbusiness.com 2006)
  radius: {value: 0.2434, source: "estimate: nominal unloaded radius of a 130/70-12 (6 in rim radius 0.1524 m + 0.70 x 0.130 m sidewall); the tyre file mp3_rear_130_70_12 is authoritative"}
  mass: {value: 8.0, source: "estimate: 130/70-12 scooter tyre ~3.8 kg + cast 12-inch rim ~3.2 kg + 240 mm disc ~1 kg (reference/mp3_public.yaml brakes: three 240 mm discs)"}
  ixx: {value: 0.12, source: "estimate: diametral ~ iyy/2 + m w^2/12 (w ~0.13 m)"}
  iyy: {value: 0.22, source: "estimate: tyre 3.8 kg at radius of gyration ~0.20 m (0.15) + rim and disc 4.2 kg at ~0.13 m (0.07); cf. Sharp 2004 rear 17-inch wheel 0.638 (reference/sharp2004.yaml bodies.rear_wheel) scaled by m r^2"}

rear_unit:
  mass: {value: 34.0, source: "estimate: 250-300 cc scooter swinging engine unit (engine, CVT, final drive, exhaust, air box, swinging-arm link) without the wheel; about 1/6 of the 204 kg vehicle"}
  com: {value: [0.24, 0.30], source: "estimate: engine unit mass centre between the axle and the pivot, low (typical scooter layout)"}
  inertia: {value: {ixx: 0.60, iyy: 1.28, izz: 1.37, ixz: 0.05}, source: "estimate: 34 kg box 0.60 x 0.35 x 0.30 m (m(b^2+c^2)/12); small ixz for the forward-up cylinder; lateral asymmetry (CVT case on the left) neglected (symmetric schema)"}
  pivot: {value: [0.52, 0.36], source: "estimate: scooter engine-unit pivot (link to the frame) ahead of the unit, above the axle; swinging-arm length 0.54 m"}

rear_suspension:
  unit_point: {value: [-0.02, 0.31], source: "estimate: twin shock lower mount on the transmission case just behind and above the axle"}
  body_point: {value: [0.06, 0.64], source: "estimate: upper mount on the frame under the seat; unit length 0.340 m, inclined 14 deg, motion ratio (unit stroke / axle travel) 0.987"}
  spring:
    stroke: {value: [-0.03, 0.0, 0.02, 0.04, 0.06, 0.078], source: "estimate: unit stroke from 0.03 m extension (top-out) to 0.078 m bump; total 0.108 m = 0.110 m wheel travel x 0.987 (reference/mp3_public.yaml suspension_travel_m.rear, bikespecs 2008, converted)"}
    force: {value: [741.0, 1234.0, 1563.0, 1923.0, 2343.0, 2811.0], source: "estimate: both shocks together; 1234 N at stroke 0 = static rear load 1476 N held by the unit (moment balance of rear unit + wheel about the pivot); rate 16.4 kN/m rising to 26 kN/m (progressive), i.e. a wheel rate of 16 kN/m ~ 1.7 Hz for ~140 kg sprung mass over the rear"}
  damping: {value: 950.0, source: "estimate: ~0.3 of critical at the wheel (2 x 0.3 x sqrt(16 kN/m x 140 kg) = 900 N s/m) / motion ratio^2; cf. Sharp 2004 rear unit 11650 N s/m through a 0.55 linkage (reference/sharp2004.yaml)"}

main_body:
  mass: {value: 122.8, source: "estimate: 204 kg vehicle (reference/mp3_public.yaml mass_kg.MP3_250, 'weighs 450 pounds', wet/dry unclear) minus the wheels, rear unit and front assemblies listed here (81.2 kg): frame, central tube, bodywork, fuel, battery, tilt-lock hydraulics"}
  com: {value: [0.74, 0.50], source: "estimate: chosen so that the kerb vehicle is close to 50/50 (front-heavy tilting front; Tricity 125 and Niken are reported 50/50, reference/mp3_public.yaml) and the laden front share is 0.46"}
  inertia: {value: {ixx: 8.5, iyy: 19.0, izz: 14.0, ixz: -1.0}, source: "estimate: Sharp 2004 main frame (165 kg: 11.1 / 22.0 / 15.0, reference/sharp2004.yaml bodies.main_frame) scaled by mass (0.74), pitch and yaw raised for the long scooter body; ixz < 0 for the high front cowl"}

rider:
  mass: {value: 75.0, source: "estimate: 75 kg rider (common design rider; Cossalter Table 7.2 has 75 kg = 270 - 195, reference/cossalter.yaml masses_kg)"}
  com: {value: [0.50, 1.00], source: "estimate: seated upright scooter rider; seat ~0.78 m high, rider mass centre ~0.22 m above the seat, 0.5 m ahead of the rear axle"}
  inertia: {value: {ixx: 4.8, iyy: 4.5, izz: 1.6, ixz: 0.4}, source: "estimate: seated rider about its own centre: Sharp 2004 upper body (33.7 kg: 1.43 / 1.35 / 0.92, reference/sharp2004.yaml) plus ~41 kg legs and pelvis 0.15 m lower, parallel-axis combined; ixz > 0 for legs forward-low, head up-rear (z-up axes)"}

steering:
  caster: {value: 0.4537856, source: "estimate: 26 deg, between Cossalter's sport tourer 26.8 deg (reference/cossalter.yaml) and Sharp 2004's 24 deg (reference/sharp2004.yaml); usual scooter range 25-28 deg. Not public for the MP3 (reference/mp3_public.yaml gaps)"}
  trail: {value: 0.085, source: "estimate: scooters with 12-inch wheels have smaller trail than the 0.0965-0.105 m of sport bikes (Sharp 2004, Cossalter); not public for the MP3"}
  damping: {value: 1.0, source: "estimate: Cossalter Table 7.2 steering damping 1.0 N m s/rad (reference/cossalter.yaml); scooters have no steering damper. Same TOTAL value as scooter_2w, as in the paper's baseline (Figs. 6-7); the paper's Figs. 8-9 use 2x (each of the two steering systems with the two-wheeler's damping): override steering_damping=2x"}
  handlebar:
    mass: {value: 6.0, source: "estimate: handlebar with controls, mirrors and the central steering column and its linkage to the two steering tubes"}
    com: {value: [1.165, 0.82], source: "estimate: close to the central steering axis (axis at x = 1.575 - z tan(caster)), high"}
    inertia: {value: {ixx: 0.22, iyy: 0.12, izz: 0.16, ixz: 0.03}, source: "estimate: 3 kg bar 0.70 m wide (m L^2/12 = 0.12 about x and z) + 3 kg column along the axis"}

front_wheel:
  tyre: mp3_front_120_70_12    # the same wheel and tyre as one MP3 front wheel
  radius: {value: 0.2364, source: "estimate: nominal unloaded radius of a 120/70-12 (0.1524 m + 0.70 x 0.120 m); the tyre file mp3_front_120_70_12 is authoritative"}
  mass: {value: 7.0, source: "estimate: 120/70-12 tyre ~3.4 kg + 12-inch rim ~2.6 kg + 240 mm disc ~1 kg (reference/mp3_public.yaml brakes)"}
  ixx: {value: 0.095, source: "estimate: diametral ~ iyy/2 + m w^2/12 (w ~0.12 m)"}
  iyy: {value: 0.17, source: "estimate: tyre 3.4 kg at ~0.195 m (0.13) + rim and disc 3.6 kg at ~0.11 m (0.04); cf. Sharp 2004 front 17-inch 0.484 (reference/sharp2004.yaml), Meijaard benchmark front 0.28 (reference/meijaard2007_benchmark.yaml IFyy)"}

front_suspension:
  type: lever                  # the same Vespa-style lever as one MP3 front assembly
  lever_pivot: {value: [1.60, 0.27], source: "estimate: Vespa-style trailing link, pivot 0.11 m ahead of and 0.034 m above the axle (lever 0.115 m, 17 deg); 0.085 m axle travel = 42 deg of lever rotation"}
  lever:
    mass: {value: 1.5, source: "estimate: cast aluminium link with axle"}
    com: {value: [1.545, 0.253], source: "estimate: half-way between pivot and axle"}
    inertia: {value: {ixx: 0.00081, iyy: 0.00305, izz: 0.00284, ixz: -0.00068}, source: "estimate: 1.5 kg bar 0.14 m along the pivot-axle line (m L^2/12 = 0.00245, direction 17 deg up forward) + 0.0006 for its section"}
  steered:
    mass: {value: 24.7, source: "matched to mp3.yaml: front mass 39.2 kg (2 x (wheel 7.0 + lever 1.5 + steered 4.0) + arms 2 x 2.6 + tubes 2 x 1.5 + handlebar 6.0) minus this vehicle's wheel, lever and handlebar"}
    com: {value: [1.431, 0.3453], source: "matched to mp3.yaml: places the front mass centre (hence the vehicle's) where the MP3's is"}
    inertia: {value: {ixx: 0.5043, iyy: 0.6502, izz: 0.3865, ixz: 0.1485}, source: "matched to mp3.yaml: in-plane tensor of the replaced MP3 parts about this mass centre (parallel axis in x-z) + 0.105 a a^T along the steering axis a, so that the steer inertia equals the MP3's 0.566 kg m^2; principal moments 0.286, 0.605, 0.650"}
  spring:
    stroke: {value: [-0.025, 0.0, 0.02, 0.04, 0.06], source: "estimate: axle travel from 0.025 m extension (top-out) to 0.06 m bump; total 0.085 m (reference/mp3_public.yaml suspension_travel_m.front, bikespecs 2008, converted)"}
    force: {value: [864.0, 1134.0, 1350.0, 1610.0, 1950.0], source: "estimate: 1134 N at stroke 0 = static front load 1262 N minus wheel and lever weight (lever moment balance); twice the rate of one MP3 side (10.8 kN/m rising to 17 kN/m at the axle), same ride frequency"}
  damping: {value: 660.0, source: "estimate: twice one MP3 side (mp3.yaml front_suspension.damping 330 N s/m), same damping ratio"}

aero:
  rho: {value: 1.225, source: "ISA sea-level air density"}
  cd_area: {value: 0.55, source: "estimate: upright scooter rider behind a screen, wide front; Cossalter's sport tourer 0.467 m^2 (reference/cossalter.yaml aero) raised for the upright posture and the twin-wheel front"}
  centre_of_pressure: {value: [0.75, 0.85], source: "estimate: high, between the screen and the upright rider; Cossalter 0.35 m height is for a crouched sport-tourer rider"}
