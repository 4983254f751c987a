coroute: 1
mission: U45G15-0005
solver: drl-sample
seed: 0
mission_time_s: 22930.618408937284
sorties:
  - {start: R0, visits: [A13, A30, A43, A11, A33, A23], end: R6, ugv_route: [R0, R1, N2, N3, N4, N5, R6]}
  - {start: R6, visits: [A10, A41, A18, A21, A28, A16, A26, A38], end: R1, ugv_route: [R6, N5, N4, N3, N2, R1]}
  - {start: R1, visits: [A31, A29, A9, A32, A14, A35], end: R25, ugv_route: [R1, R0, N18, N19, R20, R21, N22, R23, N24, R25]}
  - {start: R25, visits: [A44, A12, A6, A2], end: R27, ugv_route: [R25, R26, R27]}
  - {start: R27, visits: [A22, A3], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A34, A15], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A25, A24, A17, A19, A7, A0, A39], end: R10, ugv_route: [R27, R26, R25, N24, R23, N22, R21, R20, N19, N18, R0, R7, N8, R9, R10]}
  - {start: R10, visits: [A42, A4, A20, A5], end: R17, ugv_route: [R10, N11, N12, R13, R14, N15, N16, R17]}
  - {start: R17, visits: [A1, A8, A36], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A40, A37], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A27], end: R17, ugv_route: [R17]}
