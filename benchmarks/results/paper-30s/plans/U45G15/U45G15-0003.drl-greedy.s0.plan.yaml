coroute: 1
mission: U45G15-0003
solver: drl-greedy
seed: 0
mission_time_s: 18943.46948509817
sorties:
  - {start: R2, visits: [A39, A12, A41, A9, A16, A0, A19], end: R6, ugv_route: [R2, R3, R4, N5, R6]}
  - {start: R6, visits: [A32, A40, A18, A3, A15], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A33, A29, A25, A35, A4, A37, A23, A31], end: R12, ugv_route: [R6, N5, R4, R3, R2, R1, R0, N7, R8, N9, N10, R11, R12]}
  - {start: R12, visits: [A8, A6, A26, A44, A30, A28, A27], end: R13, ugv_route: [R12, R13]}
  - {start: R13, visits: [A36, A22, A10, A1], end: R17, ugv_route: [R13, N14, N15, R16, R17]}
  - {start: R17, visits: [A2], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A38, A21, A17, A20, A13, A42], end: R27, ugv_route: [R17, R16, N15, N14, R13, R12, R11, N10, N9, R8, N7, R0, N18, R19, N20, N21, N22, N23, R24, N25, N26, R27]}
  - {start: R27, visits: [A5, A14, A11, A34, A7, A43, A24], end: R1, ugv_route: [R27, N26, N25, R24, N23, N22, N21, N20, R19, N18, R0, R1]}
