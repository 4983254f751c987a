coroute: 1
mission: U45G15-0000
solver: drl-sample
seed: 0
mission_time_s: 17524.559278384942
sorties:
  - {start: R4, visits: [A2, A44, A20, A15], end: R6, ugv_route: [R4, R5, R6]}
  - {start: R6, visits: [A19, A18, A25, A37], end: R5, ugv_route: [R6, R5]}
  - {start: R5, visits: [A30, A33, A27, A43, A3, A7, A42], end: R1, ugv_route: [R5, R4, R3, N2, R1]}
  - {start: R1, visits: [A41, A9, A22], end: R27, ugv_route: [R1, R0, N18, N19, R20, N21, R22, N23, R24, N25, N26, R27]}
  - {start: R27, visits: [A29, A23, A39, A21, A35, A12], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A32, A10, A5, A13, A28, A24, A38, A1, A31, A26], end: R10, ugv_route: [R27, N26, N25, R24, N23, R22, N21, R20, N19, N18, R0, N7, N8, R9, R10]}
  - {start: R10, visits: [A11, A34, A14, A40, A17], end: R17, ugv_route: [R10, N11, R12, N13, N14, N15, R16, R17]}
  - {start: R17, visits: [A16, A6, A0, A36, A8, A4], end: R12, ugv_route: [R17, R16, N15, N14, N13, R12]}
