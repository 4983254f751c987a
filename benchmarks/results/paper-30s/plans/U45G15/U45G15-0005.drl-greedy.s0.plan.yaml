coroute: 1
mission: U45G15-0005
solver: drl-greedy
seed: 0
mission_time_s: 24381.217755912803
sorties:
  - {start: R0, visits: [A31, A32, A44, A14, A35, A19], end: R26, ugv_route: [R0, N18, N19, R20, R21, N22, R23, N24, R25, R26]}
  - {start: R26, visits: [A22, A34, A6, A2], end: R27, ugv_route: [R26, R27]}
  - {start: R27, visits: [A15, A12], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A3, A25, A24, A17, A0, A7], end: R21, ugv_route: [R27, R26, R25, N24, R23, N22, R21]}
  - {start: R21, visits: [A29, A9, A43, A11], end: R6, ugv_route: [R21, R20, N19, N18, R0, R1, N2, N3, N4, N5, R6]}
  - {start: R6, visits: [A30, A13, A23, A33, A10, A41], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A18, A21, A28, A26, A38, A39, A16, A42], end: R14, ugv_route: [R6, N5, N4, N3, N2, R1, R0, R7, N8, R9, R10, N11, N12, R13, R14]}
  - {start: R14, visits: [A20, A5, A4], end: R17, ugv_route: [R14, N15, N16, R17]}
  - {start: R17, visits: [A1, A8, A36], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A27, A37], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A40], end: R17, ugv_route: [R17]}
