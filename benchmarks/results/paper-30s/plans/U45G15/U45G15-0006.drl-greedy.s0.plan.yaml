coroute: 1
mission: U45G15-0006
solver: drl-greedy
seed: 0
mission_time_s: 22094.900915284135
sorties:
  - {start: R6, visits: [A5, A37, A4, A42, A21, A2], end: R4, ugv_route: [R6, R5, R4]}
  - {start: R4, visits: [A30, A20], end: R6, ugv_route: [R4, R5, R6]}
  - {start: R6, visits: [A22, A6, A32, A3, A36, A41], end: R8, ugv_route: [R6, R5, R4, N3, N2, N1, N0, R7, R8]}
  - {start: R8, visits: [A18, A44, A11, A39, A40, A8, A16], end: R6, ugv_route: [R8, R7, N0, N1, N2, N3, R4, R5, R6]}
  - {start: R6, visits: [A34, A38, A19, A0], end: R27, ugv_route: [R6, R5, R4, N3, N2, N1, N0, N18, R19, N20, N21, R22, N23, R24, N25, R26, R27]}
  - {start: R27, visits: [A24, A35, A10, A26, A12], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A15, A28, A43, A13, A27, A17, A9], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A14, A1, A31, A29, A25], end: R16, ugv_route: [R27, R26, N25, R24, N23, R22, N21, N20, R19, N18, N0, R7, R8, R9, R10, N11, N12, N13, R14, N15, R16]}
  - {start: R16, visits: [A33, A7], end: R17, ugv_route: [R16, R17]}
  - {start: R17, visits: [A23], end: R17, ugv_route: [R17]}
