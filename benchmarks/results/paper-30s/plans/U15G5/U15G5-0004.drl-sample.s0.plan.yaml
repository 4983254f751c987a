coroute: 1
mission: U15G5-0004
solver: drl-sample
seed: 0
mission_time_s: 14040.018302631577
sorties:
  - {start: R19, visits: [A3, A7, A9, A14], end: R27, ugv_route: [R19, N20, N21, N22, N23, N24, R25, N26, R27]}
  - {start: R27, visits: [A11, A4], end: R25, ugv_route: [R27, N26, R25]}
  - {start: R25, visits: [A10, A6, A2], end: R17, ugv_route: [R25, N24, N23, N22, N21, N20, R19, N18, N0, N7, N8, N9, N10, N11, N12, N13, N14, N15, N16, R17]}
  - {start: R17, visits: [A13], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A0, A12], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A5, A8, A1], end: R6, ugv_route: [R17, N16, N15, N14, N13, N12, N11, N10, N9, N8, N7, N0, N1, N2, N3, N4, N5, R6]}
