coroute: 1
mission: U30G10-0007
solver: toursplit
seed: 0
mission_time_s: 14613.117254451028
sorties:
  - {start: R27, visits: [A29, A16, A9], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A11, A4, A5, A21, A7, A23], end: R22, ugv_route: [R27, N26, N25, N24, N23, R22]}
  - {start: R22, visits: [A13, A10, A3], end: R6, ugv_route: [R22, R21, R20, R19, N18, N0, N1, N2, N3, N4, N5, R6]}
  - {start: R6, visits: [A27, A17, A20], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A19, A8, A2, A14, A15, A24, A6], end: R13, ugv_route: [R6, N5, N4, N3, N2, N1, N0, N7, N8, N9, N10, N11, N12, R13]}
  - {start: R13, visits: [A22, A0, A12, A28, A26, A1], end: R17, ugv_route: [R13, R14, R15, N16, R17]}
  - {start: R17, visits: [A18, A25], end: R17, ugv_route: [R17]}
