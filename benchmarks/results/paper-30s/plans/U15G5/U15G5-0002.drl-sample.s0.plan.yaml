coroute: 1
mission: U15G5-0002
solver: drl-sample
seed: 0
mission_time_s: 15223.353125520247
sorties:
  - {start: R27, visits: [A0, A9], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A14, A2, A6, A13], end: R22, ugv_route: [R27, N26, N25, N24, N23, R22]}
  - {start: R22, visits: [A1, A8, A3], end: R17, ugv_route: [R22, N21, N20, N19, N18, N0, R7, N8, N9, N10, N11, N12, N13, N14, N15, N16, R17]}
  - {start: R17, visits: [A11, A5], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A12], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A10], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A7, A4], end: R6, ugv_route: [R17, N16, N15, N14, N13, N12, N11, N10, N9, N8, R7, N0, N1, N2, N3, N4, N5, R6]}
