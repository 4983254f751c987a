coroute: 1
mission: U15G5-0003
solver: drl-sample
seed: 0
mission_time_s: 10234.917035906445
sorties:
  - {start: R6, visits: [A5, A9], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A3, A7, A12, A11, A4, A6], end: R17, ugv_route: [R6, N5, N4, N3, R2, N1, N0, N7, N8, N9, N10, N11, N12, N13, N14, N15, N16, R17]}
  - {start: R17, visits: [A2, A1, A8, A14], end: R27, ugv_route: [R17, N16, N15, N14, N13, N12, N11, N10, N9, N8, N7, N0, N18, N19, N20, R21, N22, N23, N24, N25, N26, R27]}
  - {start: R27, visits: [A10, A13, A0], end: R21, ugv_route: [R27, N26, N25, N24, N23, N22, R21]}
