coroute: 1
mission: U45G15-0008
solver: drl-sample
seed: 0
mission_time_s: 22587.026457101172
sorties:
  - {start: R27, visits: [A15, A35, A7], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A31, A6, A17, A19, A24, A12, A27, A2], end: R19, ugv_route: [R27, N26, N25, R24, N23, R22, N21, N20, R19]}
  - {start: R19, visits: [A43, A32, A30, A20], end: R6, ugv_route: [R19, R18, N0, R1, N2, R3, R4, N5, R6]}
  - {start: R6, visits: [A10, A25, A13, A26], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A28, A29, A36, A40, A42, A8], end: R4, ugv_route: [R6, N5, R4]}
  - {start: R4, visits: [A14, A33, A34], end: R6, ugv_route: [R4, N5, R6]}
  - {start: R6, visits: [A18, A41, A22, A5], end: R17, ugv_route: [R6, N5, R4, R3, N2, R1, N0, R7, N8, N9, R10, R11, N12, R13, N14, R15, N16, R17]}
  - {start: R17, visits: [A21, A38, A44, A11], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A1, A16, A23, A0, A4], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A9, A37, A3], end: R11, ugv_route: [R17, N16, R15, N14, R13, N12, R11]}
  - {start: R11, visits: [A39], end: R10, ugv_route: [R11, R10]}
