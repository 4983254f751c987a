coroute: 1
mission: U45G15-0009
solver: toursplit
seed: 0
mission_time_s: 18642.982523026225
sorties:
  - {start: R4, visits: [A28, A6, A2, A36, A41], end: R12, ugv_route: [R4, N3, R2, N1, N0, N7, N8, N9, N10, N11, R12]}
  - {start: R12, visits: [A39, A32], end: R12, ugv_route: [R12]}
  - {start: R12, visits: [A10, A7, A21, A43, A24, A1], end: R17, ugv_route: [R12, N13, R14, R15, R16, R17]}
  - {start: R17, visits: [A18, A15, A40, A25], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A42, A29, A11, A37, A12], end: R14, ugv_route: [R17, R16, R15, R14]}
  - {start: R14, visits: [A31, A22, A44, A5, A20, A9, A14, A4, A34], end: R21, ugv_route: [R14, N13, R12, N11, N10, N9, N8, N7, N0, R18, N19, N20, R21]}
  - {start: R21, visits: [A33, A17, A26, A23], end: R27, ugv_route: [R21, N22, R23, R24, N25, R26, R27]}
  - {start: R27, visits: [A38, A0, A13], end: R23, ugv_route: [R27, R26, N25, R24, R23]}
  - {start: R23, visits: [A35, A19, A16, A3, A27, A30, A8], end: R5, ugv_route: [R23, N22, R21, N20, N19, R18, N0, N1, R2, N3, R4, R5, R6, R5]}
