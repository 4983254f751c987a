coroute: 1
mission: U15G5-0005
solver: drl-greedy
seed: 0
mission_time_s: 12657.373815859066
sorties:
  - {start: R27, visits: [A10, A12, A6, A5], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A9, A14, A13], end: R18, ugv_route: [R27, N26, N25, N24, N23, R22, N21, N20, N19, R18]}
  - {start: R18, visits: [A1, A4], end: R18, ugv_route: [R18]}
  - {start: R18, visits: [A0, A7], end: R6, ugv_route: [R18, N0, N1, N2, N3, N4, N5, R6]}
  - {start: R6, visits: [A11, A8, A3], end: R17, ugv_route: [R6, N5, N4, N3, N2, N1, N0, N7, N8, N9, N10, N11, N12, N13, N14, N15, N16, R17]}
  - {start: R17, visits: [A2], end: R17, ugv_route: [R17]}
