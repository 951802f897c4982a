# ESTIMATE - MP3-like 130/70-12 tyre, motorcycle Magic Formula (MF-MC). NOT measured data.
# Built from the Sharp, Evangelou & Limebeer (2004) 120/70 ZR17 FRONT coefficient set
# (config/tyres/sharp2004_front_120_70_ZR17.yaml) by load and size similarity; every changed
# number is flagged with 'estimate' and its reasoning. Format: config/tyres/README.md.
# Similarity rule: MF-MC coefficients are dimensionless (loads normalised by fz0, trail by the
# radius), so keeping them and moving fz0 to this tyre's static load keeps the normalised
# cornering/camber stiffness and friction of the 120/70 ZR17 at its nominal load. Scooter
# tyres of this size are built differently (bias-ply, lower speed rating): treat the result as
# a plausible sport-scooter tyre, not as a Piaggio/Pirelli/Michelin characterisation.
format: mp3_stability/mf-mc/1
name: mp3_rear_130_70_12
model: MF-MC (Sharp, Evangelou, Limebeer 2004; Pacejka ch. 11)
tyreside: SYMMETRIC
estimate: true
source: "estimate scaled from sharp2004_front_120_70_ZR17 (see the header)"
dimensions:
  unloaded_radius: {value: 0.2434, estimate: "12 in rim (0.1524 m) + 0.70 x 0.130 m sidewall = 0.2434 m"}
  crown_radius: {value: 0.065, estimate: "half the section width, as Sharp's 0.06 m for 120 mm"}
  width: {value: 0.13, source: "size designation 130/70-12"}
vertical:
  fz0: {value: 1400.0, estimate: "half of about 290 kg (MP3 250-class with rider): 0.5 x 290 x 9.81 = 1422 N, rounded to 1400 N"}
  radial_stiffness: {value: 122000.0, estimate: "Sharp 130 kN/m x sqrt(R0 ratio 0.811 x width ratio 1.083) = 122 kN/m"}
  radial_damping: {value: 200.0, estimate: "as the Sharp 2004 files (transcription C's estimate)"}
lateral: {Cy: 0.83266, pDy1: 1.3, pDy2: 0.0, pDy3: 0.0, pEy1: -1.2556, pEy2: -3.2068, pEy4: -3.9975,
          pKy1: 22.841, pKy2: 2.1578, pKy3: 2.5058, pKy4: -0.08088, pKy5: -0.22882,
          Cg: 0.86765, pKy6: 0.69677, pKy7: -0.03077, Eg: -15.815,
          note: "unchanged Sharp 2004 front values (estimate by similarity, see the header)"}
longitudinal: {Cx: 1.6064, pDx1: 1.3806, pDx2: -0.041429, pEx1: 0.0263, pEx2: 0.27056,
               pEx3: -0.076882, pEx4: 1.1268, pKx1: 25.939, pKx2: -4.2327, pKx3: 0.33686,
               note: "unchanged Sharp 2004 front values (estimate by similarity)"}
combined: {rBx1: 13.476, rBx2: 11.354, Cxa: 1.1231, rBy1: 7.7856, rBy2: 8.1697, rBy3: -0.05914,
           Cyk: 1.0533, note: "unchanged Sharp 2004 values (estimate by similarity)"}
aligning: {Ct: 1.0917, qBz1: 10.486, qBz2: -0.0011536, qBz5: -0.68973, qBz6: 1.0411, qBz9: 27.445,
           qBz10: -1.0792, qDz1: 0.19796, qDz2: 0.065629, qDz3: 0.2199, qDz4: 0.21866, qDz8: 0.3682,
           qDz9: 0.1218, qDz10: 0.25439, qDz11: -0.17873, qEz1: -0.91586, qEz2: 0.11625,
           qEz3: -0.0024085, qEz5: 1.4387, qHz3: -0.0037886, qHz4: -0.01557,
           note: "unchanged Sharp 2004 front values; the trail scales with unloaded_radius (estimate)"}
relaxation:
  c1: {value: 5.5033e-6, estimate: "Sharp's c1 x 0.6375: the relaxation length at fz0 is Sharp's at its fz0 (0.159 m at 0 m/s) times the radius ratio, sigma ~ contact length ~ R0"}
  c2: {value: 2.3746e-8, estimate: "Sharp's c2 x 0.6375 (same rule as c1)"}
  c3: {value: 5.3478e-10, estimate: "Sharp's c3 x 0.6375 (same rule as c1)"}
  longitudinal_carcass_stiffness: {value: 549000.0, estimate: "sigma_kappa = Kxk/C_Fx at fz0 equal to the Sharp file's (0.0815 m) times the radius ratio"}
rolling:
  qSy1: {value: 0.012, estimate: "rolling resistance coefficient 0.010-0.015 of scooter tyres at road pressure"}
