coroute: 1
mission: U45G15-0007
solver: drl-greedy
seed: 0
mission_time_s: 23770.74556879881
sorties:
  - {start: R4, visits: [A35, A44, A17, A19, A3, A23], end: R4, ugv_route: [R4]}
  - {start: R4, visits: [A21, A38, A39, A9, A5, A27, A30, A24, A14], end: R6, ugv_route: [R4, N5, R6]}
  - {start: R6, visits: [A8, A6, A31, A10, A37], end: R27, ugv_route: [R6, N5, R4, N3, N2, R1, N0, R18, R19, N20, N21, N22, R23, N24, R25, N26, R27]}
  - {start: R27, visits: [A0, A12, A36, A7, A1], end: R25, ugv_route: [R27, N26, R25]}
  - {start: R25, visits: [A15, A33, A20, A26, A25], end: R27, ugv_route: [R25, N26, R27]}
  - {start: R27, visits: [A11, A22, A40, A4, A18, A2, A28], end: R17, ugv_route: [R27, N26, R25, N24, R23, N22, N21, N20, R19, R18, N0, R7, N8, N9, R10, R11, N12, N13, R14, R15, R16, R17]}
  - {start: R17, visits: [A42], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A13, A32], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A41, A16, A29, A34], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A43], end: R11, ugv_route: [R17, R16, R15, R14, N13, N12, R11]}
