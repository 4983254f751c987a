coroute: 1
mission: U45G15-0005
solver: toursplit
seed: 0
mission_time_s: 21416.41505546684
sorties:
  - {start: R0, visits: [A26, A16, A4, A20, A5], end: R17, ugv_route: [R0, R7, N8, R9, R10, N11, N12, R13, R14, N15, N16, R17]}
  - {start: R17, visits: [A8, A1], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A27], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A40, A36, A37], end: R10, ugv_route: [R17, N16, N15, R14, R13, N12, N11, R10]}
  - {start: R10, visits: [A42, A39, A31, A38], end: R1, ugv_route: [R10, R9, N8, R7, R0, R1]}
  - {start: R1, visits: [A28, A21, A18, A10, A41, A33], end: R6, ugv_route: [R1, N2, N3, N4, N5, R6]}
  - {start: R6, visits: [A23, A13, A30], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A11, A43, A9, A29, A32], end: R21, ugv_route: [R6, N5, N4, N3, N2, R1, R0, N18, N19, R20, R21]}
  - {start: R21, visits: [A35, A14, A12, A44], end: R27, ugv_route: [R21, N22, R23, N24, R25, R26, R27]}
  - {start: R27, visits: [A2, A22, A34, A15, A6], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A19], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A3, A25, A24, A17, A0, A7], end: R21, ugv_route: [R27, R26, R25, N24, R23, N22, R21]}
