coroute: 1
mission: U60G20-0001
solver: toursplit
seed: 0
mission_time_s: 23462.801189810085
sorties:
  - {start: R13, visits: [], end: R13, ugv_route: [R13]}
  - {start: R13, visits: [], end: R16, ugv_route: [R13, N14, N15, R16]}
  - {start: R16, visits: [A19, A5, A46], end: R17, ugv_route: [R16, R17]}
  - {start: R17, visits: [A25, A54, A9, A33, A15], end: R12, ugv_route: [R17, R16, N15, N14, R13, R12]}
  - {start: R12, visits: [A13, A31, A57, A6, A26, A39], end: R6, ugv_route: [R12, N11, R10, R9, N8, N7, R0, N1, R2, N3, R4, R5, R6]}
  - {start: R6, visits: [A4, A35, A53, A27, A45, A49, A50, A55], end: R9, ugv_route: [R6, R5, R4, N3, R2, N1, R0, N7, N8, R9]}
  - {start: R9, visits: [A2, A1, A24, A29, A38, A56, A11, A18, A12], end: R27, ugv_route: [R9, N8, N7, R0, R18, R19, R20, R21, R22, R23, R24, N25, R26, R27]}
  - {start: R27, visits: [A3, A21, A30, A17, A20, A36], end: R24, ugv_route: [R27, R26, N25, R24]}
  - {start: R24, visits: [A58, A42], end: R22, ugv_route: [R24, R23, R22]}
  - {start: R22, visits: [A32, A47, A7, A37, A14, A28, A48, A8, A23, A43], end: R6, ugv_route: [R22, R21, R20, R19, R18, R0, N1, R2, N3, R4, R5, R6]}
  - {start: R6, visits: [A16, A41], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A10, A0, A22, A52, A40], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A59, A34, A44, A51], end: R6, ugv_route: [R6]}
