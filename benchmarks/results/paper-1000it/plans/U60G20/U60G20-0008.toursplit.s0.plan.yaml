coroute: 1
mission: U60G20-0008
solver: toursplit
seed: 0
mission_time_s: 21954.37899048887
sorties:
  - {start: R7, visits: [A20, A11, A27, A42, A51, A10, A53, A13, A44, A31, A16], end: R27, ugv_route: [R7, R0, N18, R19, N20, N21, R22, R23, N24, R25, N26, R27]}
  - {start: R27, visits: [A2, A9, A23, A26, A18], end: R25, ugv_route: [R27, N26, R25]}
  - {start: R25, visits: [A22, A6, A4, A32, A12, A8], end: R10, ugv_route: [R25, N24, R23, R22, N21, N20, R19, N18, R0, R7, R8, R9, R10]}
  - {start: R10, visits: [A1, A59, A33, A57, A3, A47], end: R17, ugv_route: [R10, R11, R12, R13, N14, N15, R16, R17]}
  - {start: R17, visits: [A14], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A50, A0], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A52, A43, A34, A40, A49, A30, A46, A38], end: R16, ugv_route: [R17, R16]}
  - {start: R16, visits: [], end: R13, ugv_route: [R16, N15, N14, R13]}
  - {start: R13, visits: [A41, A37, A56, A25, A24, A35, A7, A36], end: R4, ugv_route: [R13, R12, R11, R10, R9, R8, R7, R0, R1, R2, R3, R4]}
  - {start: R4, visits: [A28, A45, A39, A21, A5], end: R6, ugv_route: [R4, N5, R6]}
  - {start: R6, visits: [A29, A19, A54, A15, A17, A55, A58, A48], end: R6, ugv_route: [R6]}
