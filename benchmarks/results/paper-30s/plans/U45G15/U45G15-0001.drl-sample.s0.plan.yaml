coroute: 1
mission: U45G15-0001
solver: drl-sample
seed: 0
mission_time_s: 19171.09574462624
sorties:
  - {start: R27, visits: [A3, A42, A1, A32, A0], end: R5, ugv_route: [R27, N26, R25, R24, N23, R22, R21, N20, N19, R18, R0, N1, R2, N3, N4, R5]}
  - {start: R5, visits: [A6, A44, A11, A5, A24, A15], end: R6, ugv_route: [R5, R6]}
  - {start: R6, visits: [A37, A29, A10, A33, A9], end: R27, ugv_route: [R6, R5, N4, N3, R2, N1, R0, R18, N19, N20, R21, R22, N23, R24, R25, N26, R27]}
  - {start: R27, visits: [A14, A20], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A21, A8, A36, A17, A23, A7, A40, A35, A34, A41], end: R11, ugv_route: [R27, N26, R25, R24, N23, R22, R21, N20, N19, R18, R0, R7, R8, N9, N10, R11]}
  - {start: R11, visits: [A31, A28, A22, A25, A43, A38, A4], end: R7, ugv_route: [R11, N10, N9, R8, R7]}
  - {start: R7, visits: [A2, A27, A13, A19], end: R17, ugv_route: [R7, R8, N9, N10, R11, N12, R13, N14, N15, N16, R17]}
  - {start: R17, visits: [A18, A16, A39, A30, A26, A12], end: R17, ugv_route: [R17]}
