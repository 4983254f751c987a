coroute: 1
mission: U15G5-0002
solver: toursplit
seed: 0
mission_time_s: 13820.214896018173
sorties:
  - {start: R27, visits: [A0], end: R27, ugv_route: [R27, N26, N25, N24, N23, R22, N23, N24, N25, N26, R27]}
  - {start: R27, visits: [A9, A1], end: R22, ugv_route: [R27, N26, N25, N24, N23, R22]}
  - {start: R22, visits: [A13, A6, A14, A2, A4], end: R6, ugv_route: [R22, N21, N20, N19, N18, N0, N1, N2, N3, N4, N5, R6]}
  - {start: R6, visits: [A7], end: R7, ugv_route: [R6, N5, N4, N3, N2, N1, N0, R7]}
  - {start: R7, visits: [A12], end: R17, ugv_route: [R7, N8, N9, N10, N11, N12, N13, N14, N15, N16, R17]}
  - {start: R17, visits: [A11, A5], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A10, A8, A3], end: R17, ugv_route: [R17]}
