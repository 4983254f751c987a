coroute: 1
mission: U15G5-0008
solver: toursplit
seed: 0
mission_time_s: 12533.283576038486
sorties:
  - {start: R6, visits: [A7, A9], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A10], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A4], end: R9, ugv_route: [R6, N5, N4, N3, N2, N1, N0, N7, N8, R9]}
  - {start: R9, visits: [A11, A3, A14, A2, A13], end: R17, ugv_route: [R9, N10, N11, N12, N13, N14, N15, N16, R17]}
  - {start: R17, visits: [A1, A6, A5, A8], end: R19, ugv_route: [R17, N16, N15, N14, N13, N12, N11, N10, R9, N8, N7, N0, N18, R19]}
  - {start: R19, visits: [A0, A12], end: R27, ugv_route: [R19, N20, N21, N22, N23, N24, N25, N26, R27]}
