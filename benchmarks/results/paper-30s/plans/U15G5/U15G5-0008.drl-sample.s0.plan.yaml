coroute: 1
mission: U15G5-0008
solver: drl-sample
seed: 0
mission_time_s: 12916.413470153118
sorties:
  - {start: R6, visits: [A9, A7], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A10], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A4], end: R9, ugv_route: [R6, N5, N4, N3, N2, N1, N0, N7, N8, R9]}
  - {start: R9, visits: [A8, A5, A6, A1], end: R17, ugv_route: [R9, N10, N11, N12, N13, N14, N15, N16, R17]}
  - {start: R17, visits: [A13, A2, A14, A3, A11], end: R9, ugv_route: [R17, N16, N15, N14, N13, N12, N11, N10, R9]}
  - {start: R9, visits: [], end: R19, ugv_route: [R9, N8, N7, N0, N18, R19]}
  - {start: R19, visits: [A0, A12], end: R27, ugv_route: [R19, N20, N21, N22, N23, N24, N25, N26, R27]}
