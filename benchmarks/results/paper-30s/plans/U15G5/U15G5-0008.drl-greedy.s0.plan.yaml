coroute: 1
mission: U15G5-0008
solver: drl-greedy
seed: 0
mission_time_s: 13843.97991740824
sorties:
  - {start: R6, visits: [A9, A7], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A10], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A4], end: R19, ugv_route: [R6, N5, N4, N3, N2, N1, N0, N18, R19]}
  - {start: R19, visits: [A0, A12], end: R27, ugv_route: [R19, N20, N21, N22, N23, N24, N25, N26, R27]}
  - {start: R27, visits: [A3, A14, A2, A13, A1], end: R17, ugv_route: [R27, N26, N25, N24, N23, N22, N21, N20, R19, N18, N0, N7, N8, R9, N10, N11, N12, N13, N14, N15, N16, R17]}
  - {start: R17, visits: [A6], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A11, A8, A5], end: R9, ugv_route: [R17, N16, N15, N14, N13, N12, N11, N10, R9]}
