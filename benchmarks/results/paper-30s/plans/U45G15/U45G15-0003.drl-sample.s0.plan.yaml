coroute: 1
mission: U45G15-0003
solver: drl-sample
seed: 0
mission_time_s: 18217.59870051685
sorties:
  - {start: R2, visits: [A39, A12, A41, A9, A16, A0, A19], end: R6, ugv_route: [R2, R3, R4, N5, R6]}
  - {start: R6, visits: [A32, A40, A18, A3, A15], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A33, A29, A25, A35, A4, A37, A23, A31], end: R1, ugv_route: [R6, N5, R4, R3, R2, R1]}
  - {start: R1, visits: [A24, A43, A34, A11, A7, A14, A5], end: R27, ugv_route: [R1, R0, N18, R19, N20, N21, N22, N23, R24, N25, N26, R27]}
  - {start: R27, visits: [A42], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A13, A20, A17, A21, A38, A1, A36, A22, A27, A28], end: R11, ugv_route: [R27, N26, N25, R24, N23, N22, N21, N20, R19, N18, R0, N7, R8, N9, N10, R11]}
  - {start: R11, visits: [A30, A8, A6, A26, A44], end: R17, ugv_route: [R11, R12, R13, N14, N15, R16, R17]}
  - {start: R17, visits: [A2], end: R16, ugv_route: [R17, R16]}
  - {start: R16, visits: [A10], end: R17, ugv_route: [R16, R17]}
