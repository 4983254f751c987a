coroute: 1
mission: U15G5-0001
solver: drl-sample
seed: 0
mission_time_s: 14698.015528994816
sorties:
  - {start: R6, visits: [A10], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A0], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A8, A11, A6], end: R17, ugv_route: [R6, N5, N4, N3, N2, N1, N0, N7, N8, N9, N10, N11, R12, R13, N14, N15, N16, R17]}
  - {start: R17, visits: [A14, A4, A7], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A1, A9], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A5, A12, A13, A2], end: R27, ugv_route: [R17, N16, N15, N14, R13, R12, N11, N10, N9, N8, N7, N0, N18, N19, N20, N21, N22, N23, N24, N25, N26, R27]}
  - {start: R27, visits: [A3], end: R27, ugv_route: [R27]}
