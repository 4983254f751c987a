coroute: 1
mission: U30G10-0004
solver: toursplit
seed: 0
mission_time_s: 20241.09964330956
sorties:
  - {start: R22, visits: [A19, A27, A0, A11, A21, A8], end: R27, ugv_route: [R22, R23, N24, R25, R26, R27]}
  - {start: R27, visits: [A17, A29, A18, A14], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A26, A20, A15], end: R23, ugv_route: [R27, R26, R25, N24, R23]}
  - {start: R23, visits: [A4, A22, A1, A25], end: R6, ugv_route: [R23, R22, N21, R20, N19, N18, N0, N1, N2, N3, N4, N5, R6]}
  - {start: R6, visits: [A10, A16], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A3], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A5, A12, A9, A24], end: R12, ugv_route: [R6, N5, N4, N3, N2, N1, N0, N7, N8, N9, N10, N11, R12]}
  - {start: R12, visits: [A6, A23], end: R17, ugv_route: [R12, N13, R14, N15, N16, R17]}
  - {start: R17, visits: [A7], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A13, A2, A28], end: R17, ugv_route: [R17]}
