coroute: 1
mission: U15G5-0003
solver: drl-greedy
seed: 0
mission_time_s: 10721.209319578344
sorties:
  - {start: R6, visits: [A5, A9], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A3, A7, A12, A0], end: R21, ugv_route: [R6, N5, N4, N3, R2, N1, N0, N18, N19, N20, R21]}
  - {start: R21, visits: [A13, A10], end: R27, ugv_route: [R21, N22, N23, N24, N25, N26, R27]}
  - {start: R27, visits: [A14, A8, A1, A11, A4], end: R17, ugv_route: [R27, N26, N25, N24, N23, N22, R21, N20, N19, N18, N0, N7, N8, N9, N10, N11, N12, N13, N14, N15, N16, R17]}
  - {start: R17, visits: [A6], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A2], end: R17, ugv_route: [R17]}
