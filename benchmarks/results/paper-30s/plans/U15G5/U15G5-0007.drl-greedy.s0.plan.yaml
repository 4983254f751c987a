coroute: 1
mission: U15G5-0007
solver: drl-greedy
seed: 0
mission_time_s: 12204.56417200667
sorties:
  - {start: R6, visits: [A1], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A8, A10, A6, A7, A5, A11, A9], end: R17, ugv_route: [R6, N5, N4, N3, N2, N1, N0, N7, N8, N9, N10, N11, N12, N13, N14, N15, R16, R17]}
  - {start: R17, visits: [A0, A4], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A3], end: R24, ugv_route: [R17, R16, N15, N14, N13, N12, N11, N10, N9, N8, N7, N0, N18, N19, N20, N21, N22, N23, R24]}
  - {start: R24, visits: [A13, A12], end: R27, ugv_route: [R24, N25, N26, R27]}
  - {start: R27, visits: [A2, A14], end: R27, ugv_route: [R27]}
