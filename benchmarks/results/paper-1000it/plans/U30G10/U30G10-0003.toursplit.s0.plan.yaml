coroute: 1
mission: U30G10-0003
solver: toursplit
seed: 0
mission_time_s: 17618.872208222216
sorties:
  - {start: R6, visits: [A22, A29, A25], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A26, A17, A6, A28], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A5], end: R1, ugv_route: [R6, R5, R4, R3, N2, R1]}
  - {start: R1, visits: [A20, A13, A21, A1, A18, A9, A0], end: R17, ugv_route: [R1, N0, N7, N8, N9, N10, N11, N12, N13, N14, N15, R16, R17]}
  - {start: R17, visits: [A24, A23, A8], end: R16, ugv_route: [R17, R16]}
  - {start: R16, visits: [A27, A15, A19], end: R21, ugv_route: [R16, N15, N14, N13, N12, N11, N10, N9, N8, N7, N0, N18, N19, N20, R21]}
  - {start: R21, visits: [A2, A16, A7, A11, A10, A12, A3, A4], end: R27, ugv_route: [R21, N22, R23, N24, N25, N26, R27]}
  - {start: R27, visits: [A14], end: R27, ugv_route: [R27]}
