coroute: 1
mission: U30G10-0009
solver: toursplit
seed: 0
mission_time_s: 18112.25056205668
sorties:
  - {start: R22, visits: [A27, A7, A1, A28, A10, A24], end: R15, ugv_route: [R22, N21, N20, R19, R18, N0, R7, N8, R9, N10, N11, N12, N13, N14, R15]}
  - {start: R15, visits: [A18], end: R17, ugv_route: [R15, N16, R17]}
  - {start: R17, visits: [A13, A0, A22, A29, A19, A3, A8], end: R2, ugv_route: [R17, N16, R15, N14, N13, N12, N11, N10, R9, N8, R7, N0, N1, R2]}
  - {start: R2, visits: [A16, A6, A5, A17, A25, A15], end: R6, ugv_route: [R2, N3, N4, N5, R6]}
  - {start: R6, visits: [A11], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A2, A20, A23, A21, A12], end: R27, ugv_route: [R6, N5, N4, N3, R2, N1, N0, R18, R19, N20, N21, R22, N23, N24, N25, N26, R27]}
  - {start: R27, visits: [A9, A14], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A4, A26], end: R27, ugv_route: [R27]}
