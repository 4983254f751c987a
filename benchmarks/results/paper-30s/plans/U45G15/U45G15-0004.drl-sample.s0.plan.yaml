coroute: 1
mission: U45G15-0004
solver: drl-sample
seed: 0
mission_time_s: 22571.29814127556
sorties:
  - {start: R11, visits: [A37, A2, A44, A19, A11, A23, A13, A5], end: R15, ugv_route: [R11, N12, N13, R14, R15]}
  - {start: R15, visits: [A36, A21, A16, A22, A39], end: R17, ugv_route: [R15, R16, R17]}
  - {start: R17, visits: [A29, A6], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A7, A14, A1, A43, A24, A32, A9], end: R10, ugv_route: [R17, R16, R15, R14, N13, N12, R11, R10]}
  - {start: R10, visits: [A25, A40, A15, A33], end: R6, ugv_route: [R10, R9, N8, R7, N0, R1, N2, N3, N4, N5, R6]}
  - {start: R6, visits: [A0], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A8], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A27, A35, A42, A30, A10, A31, A34], end: R26, ugv_route: [R6, N5, N4, N3, N2, R1, N0, R18, N19, R20, R21, N22, N23, N24, N25, R26]}
  - {start: R26, visits: [A26, A3, A18, A41, A4], end: R27, ugv_route: [R26, R27]}
  - {start: R27, visits: [A17, A12, A20, A28, A38], end: R21, ugv_route: [R27, R26, N25, N24, N23, N22, R21]}
