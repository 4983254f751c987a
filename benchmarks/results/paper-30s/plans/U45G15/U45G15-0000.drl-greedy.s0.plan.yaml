coroute: 1
mission: U45G15-0000
solver: drl-greedy
seed: 0
mission_time_s: 20819.841506865665
sorties:
  - {start: R4, visits: [A2, A20, A44, A15], end: R6, ugv_route: [R4, R5, R6]}
  - {start: R6, visits: [A18, A19, A25, A37, A30, A1], end: R5, ugv_route: [R6, R5]}
  - {start: R5, visits: [A33, A27, A43, A3, A7, A10, A42], end: R3, ugv_route: [R5, R4, R3]}
  - {start: R3, visits: [A31, A38, A11, A34, A14, A40, A17], end: R12, ugv_route: [R3, N2, R1, R0, N7, N8, R9, R10, N11, R12]}
  - {start: R12, visits: [A26, A24, A28, A13, A5, A41, A32, A35, A12], end: R27, ugv_route: [R12, N11, R10, R9, N8, N7, R0, N18, N19, R20, N21, R22, N23, R24, N25, N26, R27]}
  - {start: R27, visits: [A9, A22], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A23, A39, A21, A29], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A36, A8, A4, A6, A16], end: R17, ugv_route: [R27, N26, N25, R24, N23, R22, N21, R20, N19, N18, R0, N7, N8, R9, R10, N11, R12, N13, N14, N15, R16, R17]}
  - {start: R17, visits: [A0], end: R17, ugv_route: [R17]}
