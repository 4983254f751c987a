coroute: 1
mission: U15G5-0000
solver: drl-sample
seed: 0
mission_time_s: 14904.226863202908
sorties:
  - {start: R27, visits: [A10], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A11, A14], end: R22, ugv_route: [R27, N26, N25, N24, N23, R22]}
  - {start: R22, visits: [A7, A6, A1], end: R6, ugv_route: [R22, N21, N20, N19, N18, N0, N1, N2, N3, N4, N5, R6]}
  - {start: R6, visits: [A0], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A2, A4], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A9, A12, A8, A5], end: R17, ugv_route: [R6, N5, N4, N3, N2, N1, N0, N7, N8, N9, N10, N11, N12, N13, N14, N15, R16, R17]}
  - {start: R17, visits: [A13], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A3], end: R17, ugv_route: [R17]}
