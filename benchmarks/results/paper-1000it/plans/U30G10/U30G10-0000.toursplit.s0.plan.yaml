coroute: 1
mission: U30G10-0000
solver: toursplit
seed: 0
mission_time_s: 14400.284545488998
sorties:
  - {start: R5, visits: [A21, A3, A29, A10], end: R11, ugv_route: [R5, R6, R5, N4, N3, N2, R1, R0, N7, R8, N9, N10, R11]}
  - {start: R11, visits: [A15], end: R11, ugv_route: [R11]}
  - {start: R11, visits: [A8, A7, A27, A6, A23], end: R1, ugv_route: [R11, N10, N9, R8, N7, R0, R1]}
  - {start: R1, visits: [A1, A26, A13, A25, A11, A9, A5], end: R27, ugv_route: [R1, R0, R18, N19, N20, N21, N22, N23, N24, N25, N26, R27]}
  - {start: R27, visits: [A2, A22, A28], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A19, A20, A0, A14, A4, A17], end: R17, ugv_route: [R27, N26, N25, N24, N23, N22, N21, N20, N19, R18, R0, N7, R8, N9, N10, R11, N12, R13, N14, N15, N16, R17]}
  - {start: R17, visits: [A24, A16, A18, A12], end: R17, ugv_route: [R17]}
