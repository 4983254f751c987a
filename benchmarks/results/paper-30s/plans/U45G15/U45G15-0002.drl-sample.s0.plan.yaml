coroute: 1
mission: U45G15-0002
solver: drl-sample
seed: 0
mission_time_s: 23306.84053966389
sorties:
  - {start: R17, visits: [A40, A27, A11, A30, A39, A26], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A6, A23, A0, A15, A44], end: R16, ugv_route: [R17, R16]}
  - {start: R16, visits: [A42, A9, A1, A37], end: R27, ugv_route: [R16, N15, R14, N13, R12, N11, R10, N9, R8, N7, N0, N18, N19, R20, R21, R22, R23, N24, N25, N26, R27]}
  - {start: R27, visits: [A13, A21, A32, A28], end: R23, ugv_route: [R27, N26, N25, N24, R23]}
  - {start: R23, visits: [A25, A38, A18], end: R27, ugv_route: [R23, N24, N25, N26, R27]}
  - {start: R27, visits: [A3, A8, A2, A22, A20, A4], end: R1, ugv_route: [R27, N26, N25, N24, R23, R22, R21, R20, N19, N18, N0, R1]}
  - {start: R1, visits: [A16, A10, A17, A34, A14, A35, A24, A29], end: R5, ugv_route: [R1, N2, R3, N4, R5]}
  - {start: R5, visits: [A7, A33], end: R6, ugv_route: [R5, R6]}
  - {start: R6, visits: [A19], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A43, A12, A5, A31], end: R8, ugv_route: [R6, R5, N4, R3, N2, R1, N0, N7, R8]}
  - {start: R8, visits: [A36, A41], end: R3, ugv_route: [R8, N7, N0, R1, N2, R3]}
