# Tables 1 and 2 of Le, Hansel, Peters, Chalvatzaki, "Hierarchical Policy Blending as Optimal
# Transport", L4DC 2023 (its tables tab:static_toy and
# tab:dynamic_toy), transcribed as printed. 100 seeds per row. SUC and SAFE in %, D2G in px
# (mean, std), TS in steps (mean, std).
#
# Note on Table 1's "HiPBI (h = 5)" row: it sits between h = 25 and the HiPBOT rows and scores
# 64 % on the box, which h = 5 could not (HiPBOT h = 5 scores 0 %); Table 2 prints "h=5$0$" for
# its h = 50 rows. It is most likely h = 50 with the same typo. Transcribed as printed, with
# `likely_horizon: 50`.
table1_static:
  - {method: rmpflow, horizon: null,
     box: {suc: 0, safe: 100, d2g: [198.8, 0.7], ts: [500.0, 0.0]},
     maze: {suc: 73, safe: 99, d2g: [161.5, 296.7], ts: [338.7, 100.8]}}
  - {method: hipbi, horizon: 25,
     box: {suc: 0, safe: 100, d2g: [198.9, 0.5], ts: [500.0, 0.0]},
     maze: {suc: 77, safe: 93, d2g: [148.2, 284.5], ts: [331.3, 98.9]}}
  - {method: hipbi, horizon: 5, likely_horizon: 50,
     box: {suc: 64, safe: 100, d2g: [82.1, 79.9], ts: [354.3, 169.7]},
     maze: {suc: 77, safe: 97, d2g: [151.1, 284.1], ts: [323.2, 99.3]}}
  - {method: hipbot, horizon: 5,
     box: {suc: 0, safe: 100, d2g: [176.2, 1.2], ts: [500.0, 0.0]},
     maze: {suc: 72, safe: 96, d2g: [200.0, 334.2], ts: [386.2, 234.2]}}
  - {method: hipbot, horizon: 10,
     box: {suc: 93, safe: 100, d2g: [17.2, 6.7], ts: [132.9, 10.1]},
     maze: {suc: 82, safe: 100, d2g: [138.5, 300.6], ts: [401.0, 281.6]}}

# Dynamic worlds, "10-pixel velocity levels"; S = synchronous, A = asynchronous execution.
table2_dynamic:
  - {method: rmpflow, horizon: null, mode: null,
     box: {suc: 0, safe: 100, d2g: [198.9, 1.5], ts: [500.0, 0.0]},
     maze: {suc: 77, safe: 89, d2g: [161.5, 620.0], ts: [330.7, 191.3]}}
  - {method: hipbi, horizon: 25, mode: S,
     box: {suc: 2, safe: 100, d2g: [189.3, 44.7], ts: [490.9, 81.8]},
     maze: {suc: 98, safe: 99, d2g: [20.3, 172.7], ts: [247.6, 55.8]}}
  - {method: hipbi, horizon: 50, mode: S,
     box: {suc: 61, safe: 100, d2g: [49.5, 75.6], ts: [276.6, 251.2]},
     maze: {suc: 99, safe: 99, d2g: [17.5, 162.6], ts: [247.5, 47.6]}}
  - {method: hipbi, horizon: 75, mode: S,
     box: {suc: 100, safe: 100, d2g: [7.3, 5.9], ts: [131.9, 18.0]},
     maze: {suc: 99, safe: 99, d2g: [19.0, 171.7], ts: [252.1, 47.3]}}
  - {method: hipbot, horizon: 5, mode: S,
     box: {suc: 0, safe: 100, d2g: [199.3, 1.1], ts: [500.0, 0.0]},
     maze: {suc: 99, safe: 99, d2g: [26.1, 108.8], ts: [315.9, 129.5]}}
  - {method: hipbot, horizon: 10, mode: S,
     box: {suc: 100, safe: 100, d2g: [25.8, 0.6], ts: [143.9, 22.8]},
     maze: {suc: 99, safe: 99, d2g: [22.0, 72.9], ts: [294.2, 108.1]}}
  - {method: hipbot, horizon: 15, mode: S,
     box: {suc: 100, safe: 100, d2g: [16.4, 4.1], ts: [127.3, 18.2]},
     maze: {suc: 98, safe: 98, d2g: [30.8, 104.5], ts: [312.9, 145.6]}}
  - {method: hipbi, horizon: 25, mode: A,
     box: {suc: 7, safe: 100, d2g: [178.6, 71.1], ts: [477.1, 120.3]},
     maze: {suc: 83, safe: 84, d2g: [116.2, 386.3], ts: [294.2, 131.4]}}
  - {method: hipbi, horizon: 50, mode: A,
     box: {suc: 73, safe: 100, d2g: [40.1, 76.9], ts: [324.3, 169.7]},
     maze: {suc: 85, safe: 87, d2g: [100.0, 357.9], ts: [293.4, 123.7]}}
  - {method: hipbi, horizon: 75, mode: A,
     box: {suc: 100, safe: 100, d2g: [8.5, 6.0], ts: [205.8, 35.3]},
     maze: {suc: 86, safe: 87, d2g: [106.1, 376.5], ts: [297.3, 122.1]}}
  - {method: hipbot, horizon: 5, mode: A,
     box: {suc: 0, safe: 100, d2g: [199.1, 1.1], ts: [500.0, 0.0]},
     maze: {suc: 94, safe: 94, d2g: [55.1, 170.5], ts: [321.9, 176.2]}}
  - {method: hipbot, horizon: 10, mode: A,
     box: {suc: 100, safe: 100, d2g: [22.2, 4.2], ts: [147.9, 20.3]},
     maze: {suc: 99, safe: 99, d2g: [20.5, 99.6], ts: [286.0, 80.9]}}
  - {method: hipbot, horizon: 15, mode: A,
     box: {suc: 100, safe: 100, d2g: [17.5, 3.3], ts: [126.4, 18.2]},
     maze: {suc: 94, safe: 94, d2g: [59.8, 203.4], ts: [330.6, 188.3]}}

# Reported planning rates (section 4.1): HiPBOT (h = 10) about 30 Hz, HiPBI (h = 50) about 2 Hz.
planning_rates_hz: {hipbot_h10: 30, hipbi_h50: 2}
