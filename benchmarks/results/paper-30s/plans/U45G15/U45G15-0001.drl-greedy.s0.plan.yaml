coroute: 1
mission: U45G15-0001
solver: drl-greedy
seed: 0
mission_time_s: 20347.18016088079
sorties:
  - {start: R27, visits: [A42, A14, A20], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A3], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A8, A23, A7, A40, A35, A17, A36, A21], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A9, A1, A32, A33, A0, A29, A37], end: R6, ugv_route: [R27, N26, R25, R24, N23, R22, R21, N20, N19, R18, R0, N1, R2, N3, N4, R5, R6]}
  - {start: R6, visits: [A11, A5, A44, A24, A15], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A10], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A6, A2, A27, A25, A43, A13], end: R13, ugv_route: [R6, R5, N4, N3, R2, N1, R0, R7, R8, N9, N10, R11, N12, R13]}
  - {start: R13, visits: [A22, A28, A31, A19, A18, A16], end: R17, ugv_route: [R13, N14, N15, N16, R17]}
  - {start: R17, visits: [A30, A39], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A26, A12, A41, A34, A38, A4], end: R0, ugv_route: [R17, N16, N15, N14, R13, N12, R11, N10, N9, R8, R7, R0]}
