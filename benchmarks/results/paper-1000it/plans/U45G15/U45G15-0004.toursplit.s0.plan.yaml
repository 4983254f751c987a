coroute: 1
mission: U45G15-0004
solver: toursplit
seed: 0
mission_time_s: 21681.46537196933
sorties:
  - {start: R11, visits: [A9, A38, A28, A20, A12, A42, A35], end: R21, ugv_route: [R11, R10, R9, N8, R7, N0, R18, N19, R20, R21]}
  - {start: R21, visits: [A41, A26, A3, A4], end: R26, ugv_route: [R21, N22, N23, N24, N25, R26, R27, R26]}
  - {start: R26, visits: [A34, A10, A31, A17, A30, A27], end: R6, ugv_route: [R26, N25, N24, N23, N22, R21, R20, N19, R18, N0, R1, N2, N3, N4, N5, R6]}
  - {start: R6, visits: [A8, A33], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A0], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A15, A40, A25], end: R9, ugv_route: [R6, N5, N4, N3, N2, R1, N0, R7, N8, R9]}
  - {start: R9, visits: [A13, A23, A11, A19, A44, A2, A37, A5], end: R14, ugv_route: [R9, R10, R11, N12, N13, R14, R15, R16, R15, R14]}
  - {start: R14, visits: [A24, A32, A43, A18, A1, A7, A14], end: R17, ugv_route: [R14, R15, R16, R17]}
  - {start: R17, visits: [A39, A6, A29], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A21, A16, A22, A36], end: R17, ugv_route: [R17]}
