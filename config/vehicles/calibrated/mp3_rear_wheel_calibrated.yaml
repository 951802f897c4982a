format: mp3_stability/mf-mc/1
name: mp3_rear_130_70_12
model: MF-MC (Sharp, Evangelou, Limebeer 2004; Pacejka ch. 11)
tyreside: SYMMETRIC
estimate: true
source: estimate scaled from sharp2004_rear_180_55_ZR17 (see the header)
dimensions:
  unloaded_radius:
    value: 0.2434
    range:
    - 0.238
    - 0.248
    source: 'estimate: 12 in rim (0.1524 m) + 0.70 x 0.130 m sidewall = 0.2434 m; range: catalogue spread
      of 130/70-12 overall diameters (+-5 mm)'
  crown_radius:
    value: 0.06486649623985376
    range:
    - 0.05
    - 0.07
    source: 'estimate: half the section width (as Sharp 2004 front 0.06/120 mm, rear 0.09/180 mm); range:
      rounder profile to half width + 5 mm | calibrated (issue 19, mp3-stability calibrate): was 0.065,
      range [0.05, 0.07]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  width:
    value: 0.13
    range:
    - 0.125
    - 0.135
    source: 'size designation 130/70-12; range: rounding'
vertical:
  fz0:
    value: 1363.7332672790178
    range:
    - 1300.0
    - 1650.0
    source: 'estimate: half of about 290 kg (MP3 250-class with rider): 0.5 x 290 x 9.81 = 1422 N, rounded
      to 1400 N; the shipped vehicles load it with 1476 N; range: static rear load with a 55-100 kg rider
      | calibrated (issue 19, mp3-stability calibrate): was 1400, range [1300, 1650]; moved to meet C1,
      C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  radial_stiffness:
    value: 122000.0
    range:
    - 95000.0
    - 150000.0
    source: 'estimate: Sharp front 130 kN/m x sqrt(R0 ratio 0.811 x width ratio 1.083) = 122 kN/m; range:
      inflation pressure 1.8-2.8 bar'
  radial_damping:
    value: 200.0
    range:
    - 100.0
    - 400.0
    source: 'estimate: as the Sharp 2004 files; range x0.5-x2'
lateral:
  Cy:
    value: 0.9
    range:
    - 0.81
    - 0.99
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
    value: -2.2227
    range:
    - -2.44497
    - -0.94635
  pEy2:
    value: -1.669
    range:
    - -3.2068
    - -0.09845
  pEy4:
    value: -4.288
    range:
    - -4.7168
    - -1.6416
  pKy1:
    value: 14.21190117421892
    range:
    - 14.2119
    - 26.601
    source: 'calibrated (issue 19, mp3-stability calibrate): was 15.791, range [14.2119, 26.601]; moved
      to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  pKy2:
    value: 1.0167007590213737
    range:
    - 1.0167
    - 2.1578
    source: 'calibrated (issue 19, mp3-stability calibrate): was 1.6935, range [1.0167, 2.1578]; moved
      to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  pKy3:
    value: 1.988867292498027
    range:
    - 1.31436
    - 2.5058
    source: 'calibrated (issue 19, mp3-stability calibrate): was 1.4604, range [1.31436, 2.5058]; moved
      to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  pKy4:
    value: 0.669
    range:
    - -0.08088
    - 0.7359
  pKy5:
    value: 0.18708
    range:
    - -0.24064
    - 0.205788
  Cg:
    value: 0.61397
    range:
    - 0.50732
    - 0.86765
  pKy6:
    value: 0.40998476445225257
    range:
    - 0.409608
    - 0.7667
    source: 'calibrated (issue 19, mp3-stability calibrate): was 0.45512, range [0.409608, 0.7667]; moved
      to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  pKy7:
    value: 0.012809288006327336
    range:
    - -0.03077
    - 0.0146223
    source: 'calibrated (issue 19, mp3-stability calibrate): was 0.013293, range [-0.03077, 0.0146223];
      moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  Eg:
    value: -19.99
    range:
    - -21.989
    - -4.7481
  source: 'estimate by similarity: unchanged sharp2004_rear_180_55_ZR17 value (config/reference/sharp2004.yaml
    tyres_mf_mc); range: span of the three de Vries-Pacejka (1998) tyres fitted by Sharp/Evangelou (120/70,
    180/55, 160/70 ZR17), widened to at least +-10 %'
longitudinal:
  Cx:
    value: 1.606328524591307
    range:
    - 1.44576
    - 1.76704
    source: 'calibrated (issue 19, mp3-stability calibrate): was 1.6064, range [1.44576, 1.76704]; moved
      to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  pDx1:
    value: 1.3546312828928786
    range:
    - 1.2017
    - 1.49028
    source: 'calibrated (issue 19, mp3-stability calibrate): was 1.3548, range [1.2017, 1.49028]; moved
      to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  pDx2:
    value: -0.060295
    range:
    - -0.0922
    - -0.041429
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
    value: 25.904530743454437
    range:
    - 23.3451
    - 28.5329
    source: 'calibrated (issue 19, mp3-stability calibrate): was 25.939, range [23.3451, 28.5329]; moved
      to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  pKx2:
    value: -4.2331927016546524
    range:
    - -4.65597
    - -3.80943
    source: 'calibrated (issue 19, mp3-stability calibrate): was -4.2327, range [-4.65597, -3.80943];
      moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  pKx3:
    value: 0.3367862807411103
    range:
    - 0.303174
    - 0.370546
    source: 'calibrated (issue 19, mp3-stability calibrate): was 0.33686, range [0.303174, 0.370546];
      moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  source: 'estimate by similarity: unchanged sharp2004_rear_180_55_ZR17 value (config/reference/sharp2004.yaml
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
    value: 7.793469116783424
    range:
    - 7.00704
    - 8.56416
    source: 'calibrated (issue 19, mp3-stability calibrate): was 7.7856, range [7.00704, 8.56416]; moved
      to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  rBy2:
    value: 8.168136435319955
    range:
    - 7.35273
    - 8.98667
    source: 'calibrated (issue 19, mp3-stability calibrate): was 8.1697, range [7.35273, 8.98667]; moved
      to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  rBy3:
    value: -0.05912868144299287
    range:
    - -0.065054
    - -0.053226
    source: 'calibrated (issue 19, mp3-stability calibrate): was -0.05914, range [-0.065054, -0.053226];
      moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  Cyk:
    value: 1.054375850984206
    range:
    - 0.94797
    - 1.15863
    source: 'calibrated (issue 19, mp3-stability calibrate): was 1.0533, range [0.94797, 1.15863]; moved
      to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  source: 'estimate by similarity: unchanged sharp2004_rear_180_55_ZR17 value (config/reference/sharp2004.yaml
    tyres_mf_mc); range: span of the three de Vries-Pacejka (1998) tyres fitted by Sharp/Evangelou (120/70,
    180/55, 160/70 ZR17), widened to at least +-10 %'
aligning:
  Ct:
    value: 1.3153
    range:
    - 1.0917
    - 1.44683
  qBz1:
    value: 10.041
    range:
    - 9.0369
    - 11.0451
  qBz2:
    value: -1.6065e-08
    range:
    - -0.0011536
    - 4.3004
  qBz5:
    value: -0.76784
    range:
    - -0.844624
    - -0.34033
  qBz6:
    value: 0.73422
    range:
    - -0.13202
    - 1.0411
  qBz9:
    value: 16.39
    range:
    - 10.118
    - 27.445
  qBz10:
    value: -0.35549
    range:
    - -1.0792
    - -0.319941
  qDz1:
    value: 0.2617828119406334
    range:
    - 0.19796
    - 0.289641
    source: 'calibrated (issue 19, mp3-stability calibrate): was 0.26331, range [0.19796, 0.289641]; moved
      to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  qDz2:
    value: 0.03084351087325286
    range:
    - 0.0278883
    - 0.065629
    source: 'calibrated (issue 19, mp3-stability calibrate): was 0.030987, range [0.0278883, 0.065629];
      moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  qDz3:
    value: -0.62013
    range:
    - -0.682143
    - 0.2199
  qDz4:
    value: 0.98524
    range:
    - -0.15941
    - 1.08376
  qDz8:
    value: 0.5088277854677676
    range:
    - 0.23
    - 0.554983
    source: 'twisting-torque (camber) coefficient of the residual moment (normalised by the crown radius);
      range down to Cossalter''s linear twisting coefficient k_t/rc = 0.018/0.078 = 0.23 (config/reference/cossalter.yaml
      tyres, rear) and up to the span of the three de Vries-Pacejka tyres: the audit of issue 13 (config/vehicles/CHANGES.md)
      | calibrated (issue 19, mp3-stability calibrate): was 0.50453, range [0.23, 0.554983]; moved to
      meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  qDz9:
    value: 0.36671958786711784
    range:
    - 0.0
    - 0.399432
    source: 'calibrated (issue 19, mp3-stability calibrate): was 0.36312, range [0, 0.399432]; moved to
      meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  qDz10:
    value: -0.19168
    range:
    - -0.210848
    - 0.25439
  qDz11:
    value: -0.40709
    range:
    - -0.447799
    - 0.0
  qEz1:
    value: -0.19924
    range:
    - -3.9247
    - -0.179316
  qEz2:
    value: -0.017638
    range:
    - -0.0194018
    - 10.809
  qEz3:
    value: 0.0
    range:
    - -0.0024085
    - 0.0
  qEz5:
    value: 3.6511
    range:
    - 0.9836
    - 4.01621
  qHz3:
    value: -0.028448
    range:
    - -0.04908
    - -0.0037886
  qHz4:
    value: -0.0098618
    range:
    - -0.01557
    - 0.0
  source: 'estimate by similarity: unchanged sharp2004_rear_180_55_ZR17 value (config/reference/sharp2004.yaml
    tyres_mf_mc); range: span of the three de Vries-Pacejka (1998) tyres fitted by Sharp/Evangelou (120/70,
    180/55, 160/70 ZR17), widened to at least +-10 %'
relaxation:
  c1:
    value: 8.658386642385576e-06
    range:
    - 7.269e-06
    - 9.8562e-06
    source: 'estimate: sigma_alpha(fz0, 20 m/s) = 0.70 R0, the median of seven published motorcycle values
      of sigma/R0: Sharp 2004 front 0.59 / rear 0.70 (speed law at fz0, 20 m/s), BikeSim Big Sports 0.70
      / 0.67, Sharp-Limebeer 2001 0.78 / 0.78, Sharp 1971 0.80 (config/reference/sharp2004.yaml, sharp1971.yaml);
      load dependence through Kya and speed dependence of Sharp 2004''s law (c2/c1, c3/c1 of the Sharp
      rear set) kept; range: sigma/R0 0.59-0.80, the spread of those values | calibrated (issue 19, mp3-stability
      calibrate): was 8.6242e-06, range [7.269e-06, 9.8562e-06]; moved to meet C1, C2, C3, C4, C5, C6,
      C7 (nearest pair to the nominal)'
  c2:
    value: -1.1689024659892475e-08
    range:
    - -1.1859e-08
    - 1.1859e-08
    source: 'estimate: Sharp''s c2 x the same factor as c1; range: +-|c2| (the sign of c2 is not settled
      for the front set, C + / D -; the same allowance here) | calibrated (issue 19, mp3-stability calibrate):
      was -1.1859e-08, range [-1.1859e-08, 1.1859e-08]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest
      pair to the nominal)'
  c3:
    value: 1.7286954454504887e-09
    range:
    - 8.4425e-10
    - 2.5327e-09
    source: 'estimate: Sharp''s c3 x the same factor as c1; range +-50 % (speed law measured on one tyre)
      | calibrated (issue 19, mp3-stability calibrate): was 1.6885e-09, range [8.4425e-10, 2.5327e-09];
      moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
  longitudinal_carcass_stiffness:
    value: 453000.0
    range:
    - 320000.0
    - 590000.0
    source: 'estimate: sigma_kappa = Kxk/C_Fx at fz0 equal to the Sharp rear file''s (0.104 m) times the
      radius ratio 0.773; range +-30 %'
rolling:
  qSy1:
    value: 0.011997770947819703
    range:
    - 0.008
    - 0.018
    source: 'estimate: rolling resistance coefficient of scooter tyres at road pressure; range: 0.008
      (radial, high pressure) to 0.018 (bias, low pressure) | calibrated (issue 19, mp3-stability calibrate):
      was 0.012, range [0.008, 0.018]; moved to meet C1, C2, C3, C4, C5, C6, C7 (nearest pair to the nominal)'
