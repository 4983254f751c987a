coroute: 1
mission: U15G5-0001
solver: toursplit
seed: 0
mission_time_s: 14055.503452039637
sorties:
  - {start: R6, visits: [A0], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A3], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A10], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A8, A11], end: R12, ugv_route: [R6, N5, N4, N3, N2, N1, N0, N7, N8, N9, N10, N11, R12, R13, R12]}
  - {start: R12, visits: [R27, A2, A13, A12, A5], end: R13, ugv_route: [R12, R13]}
  - {start: R13, visits: [A6, A1, A9], end: R17, ugv_route: [R13, N14, N15, N16, R17]}
  - {start: R17, visits: [A7, A4, A14], end: R17, ugv_route: [R17]}
