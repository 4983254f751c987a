coroute: 1
mission: U45G15-0009
solver: drl-sample
seed: 0
mission_time_s: 19748.78027500611
sorties:
  - {start: R4, visits: [A2, A6, A36, A41, A10], end: R12, ugv_route: [R4, N3, R2, N1, N0, N7, N8, N9, N10, N11, R12]}
  - {start: R12, visits: [A37, A11, A29, A42, A12, A31], end: R16, ugv_route: [R12, N13, R14, R15, R16]}
  - {start: R16, visits: [A25, A40, A15, A18], end: R17, ugv_route: [R16, R17]}
  - {start: R17, visits: [A1, A21, A43, A24, A22], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A7, A44, A5, A20, A9, A14, A4, A34], end: R21, ugv_route: [R17, R16, R15, R14, N13, R12, N11, N10, N9, N8, N7, N0, R18, N19, N20, R21]}
  - {start: R21, visits: [A35, A19, A3, A13, A0, A17], end: R26, ugv_route: [R21, N22, R23, R24, N25, R26]}
  - {start: R26, visits: [A38, A26, A23], end: R27, ugv_route: [R26, R27]}
  - {start: R27, visits: [A33, A16, A27, A30], end: R5, ugv_route: [R27, R26, N25, R24, R23, N22, R21, N20, N19, R18, N0, N1, R2, N3, R4, R5]}
  - {start: R5, visits: [A28, A39, A32, A8], end: R6, ugv_route: [R5, R6]}
