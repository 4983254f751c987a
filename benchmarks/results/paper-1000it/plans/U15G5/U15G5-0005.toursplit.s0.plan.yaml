coroute: 1
mission: U15G5-0005
solver: toursplit
seed: 0
mission_time_s: 12403.168358880386
sorties:
  - {start: R27, visits: [A6, A12, A10], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A4, A1], end: R22, ugv_route: [R27, N26, N25, N24, N23, R22]}
  - {start: R22, visits: [A5, A9, A13, A14], end: R17, ugv_route: [R22, N21, N20, N19, R18, N0, N7, N8, N9, N10, N11, N12, N13, N14, N15, N16, R17]}
  - {start: R17, visits: [A2], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A3, A8, A11], end: R6, ugv_route: [R17, N16, N15, N14, N13, N12, N11, N10, N9, N8, N7, N0, N1, N2, N3, N4, N5, R6]}
  - {start: R6, visits: [A7, A0], end: R6, ugv_route: [R6]}
