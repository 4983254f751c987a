coroute: 1
mission: U45G15-0008
solver: toursplit
seed: 0
mission_time_s: 20387.592755486206
sorties:
  - {start: R27, visits: [A35, A15, A7], end: R24, ugv_route: [R27, N26, N25, R24]}
  - {start: R24, visits: [A24, A31, A6, A19, A17, A4, A0], end: R17, ugv_route: [R24, N23, R22, N21, N20, R19, R18, N0, R7, N8, N9, R10, R11, N12, R13, N14, R15, N16, R17]}
  - {start: R17, visits: [A23, A16, A1, A11], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A44, A21, A38, A5], end: R15, ugv_route: [R17, N16, R15]}
  - {start: R15, visits: [A22, A9, A18, A41, A37, A3], end: R10, ugv_route: [R15, N14, R13, N12, R11, R10]}
  - {start: R10, visits: [A39, A12, A27, A2, A43, A33], end: R6, ugv_route: [R10, N9, N8, R7, N0, R1, N2, R3, R4, N5, R6]}
  - {start: R6, visits: [A20, A30, A32, A34, A14], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A26, A10, A25, A13], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A28, A29, A36, A40, A8, A42], end: R4, ugv_route: [R6, N5, R4]}
