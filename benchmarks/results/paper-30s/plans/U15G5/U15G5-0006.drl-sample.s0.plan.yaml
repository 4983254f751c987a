coroute: 1
mission: U15G5-0006
solver: drl-sample
seed: 0
mission_time_s: 14582.652505455502
sorties:
  - {start: R11, visits: [A10, A0], end: R17, ugv_route: [R11, N12, N13, R14, N15, N16, R17]}
  - {start: R17, visits: [A1], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A7, A13, A9], end: R27, ugv_route: [R17, N16, N15, R14, N13, N12, R11, N10, N9, N8, N7, N0, N18, N19, N20, N21, N22, N23, N24, N25, N26, R27]}
  - {start: R27, visits: [A4], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A2, A3, A8, A5], end: R6, ugv_route: [R27, N26, N25, N24, N23, N22, N21, N20, N19, N18, N0, N1, N2, N3, N4, N5, R6]}
  - {start: R6, visits: [A11, A12, A6], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A14], end: R6, ugv_route: [R6]}
