coroute: 1
mission: U45G15-0001
solver: toursplit
seed: 0
mission_time_s: 16656.16146301991
sorties:
  - {start: R27, visits: [A3, A20, A42], end: R27, ugv_route: [R27, N26, R25, R24, R25, N26, R27]}
  - {start: R27, visits: [A14, A1, A9], end: R24, ugv_route: [R27, N26, R25, R24]}
  - {start: R24, visits: [A21, A36, A8, A17, A23, A7, A40, A35, A34, A41], end: R11, ugv_route: [R24, N23, R22, R21, N20, N19, R18, R0, R7, R8, N9, N10, R11]}
  - {start: R11, visits: [A13, A39, A30, A26, A12], end: R17, ugv_route: [R11, N12, R13, N14, N15, N16, R17]}
  - {start: R17, visits: [A16, A18, A19, A31, A28, A22, A25, A43, A38, A4], end: R0, ugv_route: [R17, N16, N15, N14, R13, N12, R11, N10, N9, R8, R7, R0]}
  - {start: R0, visits: [A27, A2], end: R6, ugv_route: [R0, N1, R2, N3, N4, R5, R6]}
  - {start: R6, visits: [A15, A24, A5, A44, A11, A6], end: R6, ugv_route: [R6, R5, N4, N3, R2, N3, N4, R5, R6]}
  - {start: R6, visits: [A37, A29, A10, A33, A32, A0], end: R2, ugv_route: [R6, R5, N4, N3, R2, N1, R0, R18, R0, N1, R2]}
