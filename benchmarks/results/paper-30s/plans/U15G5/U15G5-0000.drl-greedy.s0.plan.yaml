coroute: 1
mission: U15G5-0000
solver: drl-greedy
seed: 0
mission_time_s: 16384.335369180662
sorties:
  - {start: R27, visits: [A10], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A7, A6, A9], end: R22, ugv_route: [R27, N26, N25, N24, N23, R22]}
  - {start: R22, visits: [A11, A14, A3], end: R17, ugv_route: [R22, N21, N20, N19, N18, N0, N7, N8, N9, N10, N11, N12, N13, N14, N15, R16, R17]}
  - {start: R17, visits: [A13], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A5, A8, A12, A4], end: R6, ugv_route: [R17, R16, N15, N14, N13, N12, N11, N10, N9, N8, N7, N0, N1, N2, N3, N4, N5, R6]}
  - {start: R6, visits: [A2], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A1], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A0], end: R6, ugv_route: [R6]}
