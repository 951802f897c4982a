format: mp3_stability/mf-mc/1
name: scooter_2w_front_120_70_12
model: MF-MC (Sharp, Evangelou, Limebeer 2004; Pacejka ch. 11)
tyreside: SYMMETRIC
estimate: true
source: estimate scaled from sharp2004_front_120_70_ZR17 (see the header)
dimensions:
  unloaded_radius:
    value: 0.23639798267165665
    range:
    - 0.231
    - 0.241
    source: 'estimate: 12 in rim (0.1524 m) + 0.70 x 0.120 m sidewall = 0.2364 m; range: catalogue spread
      of 120/70-12 overall diameters (+-5 mm) | calibrated (issue 19, mp3-stability calibrate): was 0.2364,
      range [0.231, 0.241]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  crown_radius:
    value: 0.059657079837090586
    range:
    - 0.045
    - 0.065
    source: 'estimate: half the section width, as Sharp''s 0.06 m for 120 mm; range: a rounder scooter
      profile (BikeSim 0.05, Sharp-Limebeer 2001 0.049 scaled) to half width + 5 mm | calibrated (issue
      19, mp3-stability calibrate): was 0.06, range [0.045, 0.065]; moved to meet C1, C2, C3, C4, C5,
      C6, C7 (nearest pair to the nominal)'
  width:
    value: 0.12
    range:
    - 0.115
    - 0.125
    source: 'size designation 120/70-12; range: rounding'
vertical:
  fz0:
    value: 1199.4881481238883
    range:
    - 1180.0
    - 1520.0
    source: 'estimate: 2 x mp3_front_120_70_12''s 700 N: this single front carries the load of the MP3''s
      two fronts (scooter_2w static front load 1262 N = 2 x 631 N); range: 2 x that file''s range | calibrated
      (issue 19, mp3-stability calibrate): was 1400, range [1180, 1520]; moved to meet C1, C2, C3, C4,
      C5, C6, C7 (nearest pair to the nominal)'
  radial_stiffness:
    value: 230000.0
    range:
    - 180000.0
    - 280000.0
    source: 'estimate: 2 x mp3_front_120_70_12 (same static deflection at twice the load); range: 2 x
      that range'
  radial_damping:
    value: 400.0
    range:
    - 200.0
    - 800.0
    source: 'estimate: 2 x mp3_front_120_70_12 (two tyres in parallel); range x0.5-x2'
lateral:
  Cy:
    value: 0.83266
    range:
    - 0.749394
    - 0.93921
  pDy1:
    value: 1.3
    range:
    - 1.1524
    - 1.43
  pDy2:
    value: 0.0
    range:
    - -0.01794
    - 0.0
  pDy3:
    value: 0.0
    range:
    - -0.06531
    - 0.0
  pEy1:
    value: -1.2556
    range:
    - -2.2227
    - -0.94635
  pEy2:
    value: -3.2068
    range:
    - -3.52748
    - -0.09845
  pEy4:
    value: -3.9975
    range:
    - -4.39725
    - -1.6416
  pKy1:
    value: 16.769772435249475
    range:
    - 15.791
    - 26.601
    source: 'calibrated (issue 19, mp3-stability calibrate): was 22.841, range [15.791, 26.601]; moved
      to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  pKy2:
    value: 2.360304313080367
    range:
    - 1.0167
    - 2.37358
    source: 'calibrated (issue 19, mp3-stability calibrate): was 2.1578, range [1.0167, 2.37358]; moved
      to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  pKy3:
    value: 2.1837576387658633
    range:
    - 1.4604
    - 2.75638
    source: 'calibrated (issue 19, mp3-stability calibrate): was 2.5058, range [1.4604, 2.75638]; moved
      to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  pKy4:
    value: -0.08088
    range:
    - -0.088968
    - 0.669
  pKy5:
    value: -0.22882
    range:
    - -0.251702
    - 0.18708
  Cg:
    value: 0.86765
    range:
    - 0.50732
    - 0.954415
  pKy6:
    value: 0.6953045090780525
    range:
    - 0.45512
    - 0.7667
    source: 'calibrated (issue 19, mp3-stability calibrate): was 0.69677, range [0.45512, 0.7667]; moved
      to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  pKy7:
    value: -0.03076213601368119
    range:
    - -0.033847
    - 0.013293
    source: 'calibrated (issue 19, mp3-stability calibrate): was -0.03077, range [-0.033847, 0.013293];
      moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  Eg:
    value: -15.815
    range:
    - -19.99
    - -4.7481
  source: 'estimate by similarity: unchanged sharp2004_front_120_70_ZR17 value (config/reference/sharp2004.yaml
    tyres_mf_mc); range: span of the three de Vries-Pacejka (1998) tyres fitted by Sharp/Evangelou (120/70,
    180/55, 160/70 ZR17), widened to at least +-10 %'
longitudinal:
  Cx:
    value: 1.6064
    range:
    - 1.44576
    - 1.76704
  pDx1:
    value: 1.3806
    range:
    - 1.2017
    - 1.51866
  pDx2:
    value: -0.041429
    range:
    - -0.0922
    - -0.0372861
  pEx1:
    value: 0.0263
    range:
    - 0.02367
    - 0.02893
  pEx2:
    value: 0.27056
    range:
    - 0.243504
    - 0.297616
  pEx3:
    value: -0.076882
    range:
    - -0.0845702
    - -0.0691938
  pEx4:
    value: 1.1268
    range:
    - 1.01412
    - 1.23948
  pKx1:
    value: 26.04838592260755
    range:
    - 23.3451
    - 28.5329
    source: 'calibrated (issue 19, mp3-stability calibrate): was 25.939, range [23.3451, 28.5329]; moved
      to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  pKx2:
    value: -4.234209982299178
    range:
    - -4.65597
    - -3.80943
    source: 'calibrated (issue 19, mp3-stability calibrate): was -4.2327, range [-4.65597, -3.80943];
      moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  pKx3:
    value: 0.3365930932334749
    range:
    - 0.303174
    - 0.370546
    source: 'calibrated (issue 19, mp3-stability calibrate): was 0.33686, range [0.303174, 0.370546];
      moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  source: 'estimate by similarity: unchanged sharp2004_front_120_70_ZR17 value (config/reference/sharp2004.yaml
    tyres_mf_mc); range: span of the three de Vries-Pacejka (1998) tyres fitted by Sharp/Evangelou (120/70,
    180/55, 160/70 ZR17), widened to at least +-10 %'
combined:
  rBx1:
    value: 13.476
    range:
    - 12.1284
    - 14.8236
  rBx2:
    value: 11.354
    range:
    - 10.2186
    - 12.4894
  Cxa:
    value: 1.1231
    range:
    - 1.01079
    - 1.23541
  rBy1:
    value: 7.7856
    range:
    - 7.00704
    - 8.56416
  rBy2:
    value: 8.1697
    range:
    - 7.35273
    - 8.98667
  rBy3:
    value: -0.05914
    range:
    - -0.065054
    - -0.053226
  Cyk:
    value: 1.0533
    range:
    - 0.94797
    - 1.15863
  source: 'estimate by similarity: unchanged sharp2004_front_120_70_ZR17 value (config/reference/sharp2004.yaml
    tyres_mf_mc); range: span of the three de Vries-Pacejka (1998) tyres fitted by Sharp/Evangelou (120/70,
    180/55, 160/70 ZR17), widened to at least +-10 %'
aligning:
  Ct:
    value: 1.0917
    range:
    - 0.98253
    - 1.3153
  qBz1:
    value: 10.486
    range:
    - 9.4374
    - 11.5346
  qBz2:
    value: -0.0011536
    range:
    - -0.00126896
    - 4.3004
  qBz5:
    value: -0.68973
    range:
    - -0.76784
    - -0.34033
  qBz6:
    value: 1.0411
    range:
    - -0.13202
    - 1.14521
  qBz9:
    value: 27.445
    range:
    - 10.118
    - 30.1895
  qBz10:
    value: -1.0792
    range:
    - -1.18712
    - -0.35549
  qDz1:
    value: 0.19620392402562076
    range:
    - 0.178164
    - 0.26331
    source: 'calibrated (issue 19, mp3-stability calibrate): was 0.19796, range [0.178164, 0.26331]; moved
      to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  qDz2:
    value: 0.06463826396759564
    range:
    - 0.030987
    - 0.0721919
    source: 'calibrated (issue 19, mp3-stability calibrate): was 0.065629, range [0.030987, 0.0721919];
      moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  qDz3:
    value: 0.2199
    range:
    - -0.62013
    - 0.24189
  qDz4:
    value: 0.21866
    range:
    - -0.15941
    - 0.98524
  qDz8:
    value: 0.37768638116204456
    range:
    - 0.23
    - 0.50453
    source: 'twisting-torque (camber) coefficient of the residual moment (normalised by the crown radius);
      range down to Cossalter''s linear twisting coefficient k_t/rc = 0.015/0.064 = 0.23 (config/reference/cossalter.yaml
      tyres, front) and up to the span of the three de Vries-Pacejka tyres: the audit of issue 13 (config/vehicles/CHANGES.md)
      | calibrated (issue 19, mp3-stability calibrate): was 0.3682, range [0.23, 0.50453]; moved to meet
      C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  qDz9:
    value: 0.11418583919710469
    range:
    - 0.0
    - 0.36312
    source: 'calibrated (issue 19, mp3-stability calibrate): was 0.1218, range [0, 0.36312]; moved to
      meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  qDz10:
    value: 0.25439
    range:
    - -0.19168
    - 0.279829
  qDz11:
    value: -0.17873
    range:
    - -0.40709
    - 0.0
  qEz1:
    value: -0.91586
    range:
    - -3.9247
    - -0.19924
  qEz2:
    value: 0.11625
    range:
    - -0.017638
    - 10.809
  qEz3:
    value: -0.0024085
    range:
    - -0.00264935
    - 0.0
  qEz5:
    value: 1.4387
    range:
    - 0.9836
    - 3.6511
  qHz3:
    value: -0.0037886
    range:
    - -0.04908
    - -0.00340974
  qHz4:
    value: -0.01557
    range:
    - -0.017127
    - 0.0
  source: 'estimate by similarity: unchanged sharp2004_front_120_70_ZR17 value (config/reference/sharp2004.yaml
    tyres_mf_mc); range: span of the three de Vries-Pacejka (1998) tyres fitted by Sharp/Evangelou (120/70,
    180/55, 160/70 ZR17), widened to at least +-10 %'
relaxation:
  c1:
    value: 6.298814229915444e-06
    range:
    - 5.3053e-06
    - 7.1936e-06
    source: 'estimate: sigma_alpha(fz0, 20 m/s) = 0.70 R0, the median of seven published motorcycle values
      of sigma/R0: Sharp 2004 front 0.59 / rear 0.70 (speed law at fz0, 20 m/s), BikeSim Big Sports 0.70
      / 0.67, Sharp-Limebeer 2001 0.78 / 0.78, Sharp 1971 0.80 (config/reference/sharp2004.yaml, sharp1971.yaml);
      load dependence through Kya and speed dependence of Sharp 2004''s law (c2/c1, c3/c1 of the Sharp
      front set) kept; with fz0 doubled these c are half of mp3_front_120_70_12, so sigma is the same
      and Kya twice: this tyre equals the MP3 pair at equal load per unit load; range: sigma/R0 0.59-0.80,
      the spread of those values | calibrated (issue 19, mp3-stability calibrate): was 6.2944e-06, range
      [5.3053e-06, 7.1936e-06]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  c2:
    value: 2.003348664250791e-08
    range:
    - -2.7159e-08
    - 2.7159e-08
    source: 'estimate: Sharp''s c2 x the same factor as c1; range: sign disagreement of the front transcriptions
      (C +, D -) applied to both signs | calibrated (issue 19, mp3-stability calibrate): was 2.7159e-08,
      range [-2.7159e-08, 2.7159e-08]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  c3:
    value: 5.708100383901472e-10
    range:
    - 3.0582e-10
    - 9.1747e-10
    source: 'estimate: Sharp''s c3 x the same factor as c1; range +-50 % (speed law measured on one tyre)
      | calibrated (issue 19, mp3-stability calibrate): was 6.1165e-10, range [3.0582e-10, 9.1747e-10];
      moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  longitudinal_carcass_stiffness:
    value: 566000.0
    range:
    - 400000.0
    - 740000.0
    source: 'estimate: 2 x mp3_front_120_70_12 (same sigma_kappa at twice the load); range +-30 %'
rolling:
  qSy1:
    value: 0.011959222569543486
    range:
    - 0.008
    - 0.018
    source: 'estimate: rolling resistance coefficient of scooter tyres at road pressure; range: 0.008
      (radial, high pressure) to 0.018 (bias, low pressure) | calibrated (issue 19, mp3-stability calibrate):
      was 0.012, range [0.008, 0.018]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
