coroute: 1
mission: U45G15-0009
solver: drl-greedy
seed: 0
mission_time_s: 20471.521149821972
sorties:
  - {start: R4, visits: [A6, A36, A41, A37, A12, A31], end: R15, ugv_route: [R4, N3, R2, N1, N0, N7, N8, N9, N10, N11, R12, N13, R14, R15]}
  - {start: R15, visits: [A42, A11, A29, A25], end: R17, ugv_route: [R15, R16, R17]}
  - {start: R17, visits: [A40, A15, A43, A24], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A18, A1, A22, A10, A32, A39, A28], end: R6, ugv_route: [R17, R16, R15, R14, N13, R12, N11, N10, N9, N8, N7, N0, N1, R2, N3, R4, R5, R6]}
  - {start: R6, visits: [A2], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A8, A30, A27, A3, A16, A19, A35], end: R21, ugv_route: [R6, R5, R4, N3, R2, N1, N0, R18, N19, N20, R21]}
  - {start: R21, visits: [A13, A0, A17], end: R27, ugv_route: [R21, N22, R23, R24, N25, R26, R27]}
  - {start: R27, visits: [A38, A26, A23, A20, A9], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A5, A21, A7, A44], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A33, A14, A4, A34], end: R23, ugv_route: [R27, R26, N25, R24, R23]}
