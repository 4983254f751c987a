coroute: 1
mission: U30G10-0001
solver: toursplit
seed: 0
mission_time_s: 12444.81555312808
sorties:
  - {start: R22, visits: [A9, A7], end: R6, ugv_route: [R22, N21, N20, N19, N18, R0, N1, N2, R3, N4, N5, R6]}
  - {start: R6, visits: [A11, A0, A16, A18], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A15, A22, A21, A19, A13, A20, A27, A2], end: R11, ugv_route: [R6, N5, N4, R3, N2, N1, R0, N7, N8, R9, N10, R11]}
  - {start: R11, visits: [A23, A6, A5, A17, A12], end: R17, ugv_route: [R11, N12, N13, N14, N15, R16, R17]}
  - {start: R17, visits: [A10, A4, A26, A14, A28], end: R0, ugv_route: [R17, R16, N15, N14, N13, N12, R11, N10, R9, N8, N7, R0]}
  - {start: R0, visits: [A29, A24, A3, A25, A1, A8], end: R27, ugv_route: [R0, N18, N19, N20, N21, R22, N23, N24, N25, R26, R27]}
