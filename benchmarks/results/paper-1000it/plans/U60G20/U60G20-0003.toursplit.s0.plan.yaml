coroute: 1
mission: U60G20-0003
solver: toursplit
seed: 0
mission_time_s: 21256.41637787164
sorties:
  - {start: R10, visits: [A29, A44, A39, A17, A12, A35, A45, A59], end: R6, ugv_route: [R10, R9, R8, R7, R0, R1, R2, R3, N4, N5, R6]}
  - {start: R6, visits: [A13, A25, A10, A8, A27, A11, A26, A43], end: R3, ugv_route: [R6, N5, N4, R3]}
  - {start: R3, visits: [A55, A34, A3, A40, A54, A33, A31, A9, A16, A20], end: R13, ugv_route: [R3, R2, R1, R0, R7, R8, R9, R10, R11, R12, R13]}
  - {start: R13, visits: [A24, A50, A51, A56, A5, A21, A52], end: R17, ugv_route: [R13, R14, N15, N16, R17]}
  - {start: R17, visits: [A30, A46, A22], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A1], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A7, A38, A23, A14, A6, A2, A36, A0, A18, A15], end: R9, ugv_route: [R17, N16, N15, R14, R13, R12, R11, R10, R9]}
  - {start: R9, visits: [A37, A32, A53, A41], end: R19, ugv_route: [R9, R8, R7, R0, R18, R19]}
  - {start: R19, visits: [A19, A58, A4], end: R27, ugv_route: [R19, N20, N21, R22, N23, R24, N25, R26, R27]}
  - {start: R27, visits: [A48, A57, A42, A49], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A28, A47], end: R27, ugv_route: [R27]}
