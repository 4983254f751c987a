coroute: 1
mission: U75G25-0001
solver: toursplit
seed: 0
mission_time_s: 25537.63888561317
sorties:
  - {start: R18, visits: [A64, A59, A47, A55, A25, A15, A72], end: R24, ugv_route: [R18, R19, R20, R21, R22, R23, R24]}
  - {start: R24, visits: [A27, A5, A30, A57, A40, A33, A28, A3, A65], end: R17, ugv_route: [R24, R23, R22, R21, R20, R19, R18, R0, R7, R8, R9, R10, R11, R12, R13, R14, R15, R16, R17]}
  - {start: R17, visits: [A22, A39, A29], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A52, A18, A0, A49, A34, A51], end: R14, ugv_route: [R17, R16, R15, R14]}
  - {start: R14, visits: [A7, A44], end: R16, ugv_route: [R14, R15, R16]}
  - {start: R16, visits: [A19, A43, A16, A36], end: R27, ugv_route: [R16, R15, R14, R13, R12, R11, R10, R9, R8, R7, R0, R18, R19, R20, R21, R22, R23, R24, R25, N26, R27]}
  - {start: R27, visits: [A60, A10], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A38, A17, A48, A2], end: R2, ugv_route: [R27, N26, R25, R24, R23, R22, R21, R20, R19, R18, R0, R1, R2]}
  - {start: R2, visits: [A54, A35, A11, A53], end: R6, ugv_route: [R2, N3, R4, N5, R6]}
  - {start: R6, visits: [A24, A20, A46, A73, A74, A8, A14, A69, A67], end: R1, ugv_route: [R6, N5, R4, N3, R2, R1]}
  - {start: R1, visits: [A6, A62, A26, A66, A45, A1, A32, A12, A70, A63], end: R11, ugv_route: [R1, R0, R7, R8, R9, R10, R11]}
  - {start: R11, visits: [A50, A61, A4, A23, A71, A37, A31, A13, A41, A9], end: R6, ugv_route: [R11, R10, R9, R8, R7, R0, R1, R2, N3, R4, N5, R6]}
  - {start: R6, visits: [A58, A68, A56, A21, A42], end: R6, ugv_route: [R6]}
