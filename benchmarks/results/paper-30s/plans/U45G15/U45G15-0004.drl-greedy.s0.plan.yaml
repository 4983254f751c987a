coroute: 1
mission: U45G15-0004
solver: drl-greedy
seed: 0
mission_time_s: 26011.523139083976
sorties:
  - {start: R11, visits: [A5, A37, A2, A44, A19, A11, A23, A13], end: R15, ugv_route: [R11, N12, N13, R14, R15]}
  - {start: R15, visits: [A36, A29, A22], end: R17, ugv_route: [R15, R16, R17]}
  - {start: R17, visits: [A21, A16], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A6, A39, A7, A14, A1], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A43, A24, A32, A18, A26, A41], end: R27, ugv_route: [R17, R16, R15, R14, N13, N12, R11, R10, R9, N8, R7, N0, R18, N19, R20, R21, N22, N23, N24, N25, R26, R27]}
  - {start: R27, visits: [A3, A4, A34], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A10, A31, A30, A17, A42, A35, A12], end: R26, ugv_route: [R27, R26]}
  - {start: R26, visits: [A20, A28, A38, A9, A25, A40], end: R6, ugv_route: [R26, N25, N24, N23, N22, R21, R20, N19, R18, N0, R1, N2, N3, N4, N5, R6]}
  - {start: R6, visits: [A0, A33], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A8], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A15], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A27], end: R6, ugv_route: [R6]}
