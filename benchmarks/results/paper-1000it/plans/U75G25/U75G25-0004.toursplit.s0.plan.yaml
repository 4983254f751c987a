coroute: 1
mission: U75G25-0004
solver: toursplit
seed: 0
mission_time_s: 25603.343324540594
sorties:
  - {start: R8, visits: [A17, A44, A7, A31, A0, A39, A51, A13, A21], end: R27, ugv_route: [R8, N7, R0, R18, R19, R20, R21, R22, R23, R24, R25, R26, R27]}
  - {start: R27, visits: [A40, A35, A65, A67, A46, A15], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A45, A38, A37, A27, A49], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A52, A60, A72, A26, A64], end: R22, ugv_route: [R27, R26, R25, R24, R23, R22]}
  - {start: R22, visits: [A59, A55, A29, A62, A5, A34, A9, A14, A61], end: R6, ugv_route: [R22, R21, R20, R19, R18, R0, N1, R2, R3, R4, R5, R6]}
  - {start: R6, visits: [A70], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A33, A53, A50, A41], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A68, A11, A69, A23, A3, A30, A20], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A57, A63, A19, A10, A2, A36, A56, A66], end: R13, ugv_route: [R6, R5, R4, R3, R2, N1, R0, N7, R8, R9, R10, R11, R12, R13]}
  - {start: R13, visits: [A18, A4, A54, A58, A48, A43], end: R17, ugv_route: [R13, R14, R15, N16, R17]}
  - {start: R17, visits: [A71, A24, A74, A73, A32], end: R12, ugv_route: [R17, N16, R15, R14, R13, R12]}
  - {start: R12, visits: [A47, A12, A42, A8, A6, A16, A28, A1, A22, A25], end: R2, ugv_route: [R12, R11, R10, R9, R8, N7, R0, N1, R2]}
