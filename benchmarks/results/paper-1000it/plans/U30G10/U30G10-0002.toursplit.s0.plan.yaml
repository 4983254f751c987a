coroute: 1
mission: U30G10-0002
solver: toursplit
seed: 0
mission_time_s: 15848.592785053377
sorties:
  - {start: R21, visits: [A13, A25, A7], end: R27, ugv_route: [R21, N22, N23, N24, N25, N26, R27]}
  - {start: R27, visits: [A21, A24, A3], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A26, A28, A8, A14, A16, A27], end: R7, ugv_route: [R27, N26, N25, N24, N23, N22, R21, N20, N19, N18, N0, R7]}
  - {start: R7, visits: [A11, A6, A15, A23], end: R17, ugv_route: [R7, N8, N9, R10, N11, R12, N13, N14, N15, R16, R17]}
  - {start: R17, visits: [A29], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A12, A2, A5, A1, A22], end: R10, ugv_route: [R17, R16, N15, N14, N13, R12, N11, R10]}
  - {start: R10, visits: [A0, A20, A9, A17, A10, A18], end: R6, ugv_route: [R10, N9, N8, R7, N0, N1, R2, N3, N4, R5, R6]}
  - {start: R6, visits: [A4, A19], end: R6, ugv_route: [R6]}
