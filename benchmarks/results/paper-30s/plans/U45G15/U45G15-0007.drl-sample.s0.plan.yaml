coroute: 1
mission: U45G15-0007
solver: drl-sample
seed: 0
mission_time_s: 20611.40305690461
sorties:
  - {start: R4, visits: [A5, A21, A39, A38, A44, A19, A23], end: R10, ugv_route: [R4, N3, N2, R1, N0, R7, N8, N9, R10]}
  - {start: R10, visits: [A3, A17, A43, A29, A34], end: R17, ugv_route: [R10, R11, N12, N13, R14, R15, R16, R17]}
  - {start: R17, visits: [A13, A32, A18, A4, A28], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A41, A16, A2], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A42], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A40, A22, A11, A14, A24, A30, A9, A35], end: R6, ugv_route: [R17, R16, R15, R14, N13, N12, R11, R10, N9, N8, R7, N0, R1, N2, N3, R4, N5, R6]}
  - {start: R6, visits: [A27, A8, A6, A31, A12, A36, A7], end: R23, ugv_route: [R6, N5, R4, N3, N2, R1, N0, R18, R19, N20, N21, N22, R23]}
  - {start: R23, visits: [A10, A0, A37, A15], end: R27, ugv_route: [R23, N24, R25, N26, R27]}
  - {start: R27, visits: [A33, A20, A25, A26, A1], end: R23, ugv_route: [R27, N26, R25, N24, R23]}
