coroute: 1
mission: U75G25-0008
solver: toursplit
seed: 0
mission_time_s: 29910.537299657448
sorties:
  - {start: R10, visits: [A48, A72, A43], end: R16, ugv_route: [R10, R11, R12, R13, N14, R15, R16]}
  - {start: R16, visits: [A17, A11, A45, A55, A19, A14], end: R17, ugv_route: [R16, R17]}
  - {start: R17, visits: [A12, A53, A8, A9, A3], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A51, A60], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A49, A32, A46, A18], end: R15, ugv_route: [R17, R16, R15]}
  - {start: R15, visits: [A47, A66, A44, A7, A1], end: R24, ugv_route: [R15, N14, R13, R12, R11, R10, R9, R8, R7, R0, R18, R19, R20, R21, R22, R23, R24]}
  - {start: R24, visits: [A26], end: R25, ugv_route: [R24, R25]}
  - {start: R25, visits: [A24, A35, A69, A64, A63], end: R27, ugv_route: [R25, R26, R27]}
  - {start: R27, visits: [A23, A6, A59, A54, A16, A29], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A27, A39, A41, A62], end: R23, ugv_route: [R27, R26, R25, R24, R23]}
  - {start: R23, visits: [A71, A74, A37, A4, A61, A15, A31, A10], end: R19, ugv_route: [R23, R22, R21, R20, R19, R18, R0, R1, R0, R18, R19]}
  - {start: R19, visits: [A57, A25, A5, A40, A21, A58, A52], end: R6, ugv_route: [R19, R18, R0, R1, R2, N3, N4, R5, R6]}
  - {start: R6, visits: [A50], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A2, A20, A13, A68, A36, A33, A56, A22], end: R9, ugv_route: [R6, R5, N4, N3, R2, R1, R0, R7, R8, R9]}
  - {start: R9, visits: [A73, A65, A38, A67, A70, A28, A30, A0, A42, A34], end: R12, ugv_route: [R9, R10, R11, R12]}
