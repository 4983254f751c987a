coroute: 1
mission: U75G25-0002
solver: toursplit
seed: 0
mission_time_s: 26375.283201854905
sorties:
  - {start: R11, visits: [A12, A68, A16, A7, A30, A21, A23], end: R17, ugv_route: [R11, R12, R13, R14, R15, R16, R17]}
  - {start: R17, visits: [A27], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A58, A74, A18, A63, A13], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A32, A19, A67, A64], end: R12, ugv_route: [R17, R16, R15, R14, R13, R12]}
  - {start: R12, visits: [A41, A26, A20, A28, A49, A3, A38], end: R27, ugv_route: [R12, R11, N10, R9, R8, N7, R0, R18, R19, R20, R21, N22, R23, R24, R25, R26, R27]}
  - {start: R27, visits: [A59], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A54, A55, A70, A48, A35, A61, A1, A69, A71, A22, A45, A29, A6, A65], end: R9, ugv_route: [R27, R26, R25, R24, R23, N22, R21, R20, R19, R18, R0, N7, R8, R9]}
  - {start: R9, visits: [A10, A37, A46, A57, A33, A72, A51, A52], end: R6, ugv_route: [R9, R8, N7, R0, R1, R2, R3, R4, R5, R6]}
  - {start: R6, visits: [A60, A9, A66], end: R6, ugv_route: [R6, R5, R6]}
  - {start: R6, visits: [A24, A5, A0, A39, A73, A62], end: R4, ugv_route: [R6, R5, R4]}
  - {start: R4, visits: [A56, A44, A4, A43, A40, A34, A15, A14, A47], end: R21, ugv_route: [R4, R3, R2, R1, R0, R18, R19, R20, R21]}
  - {start: R21, visits: [A8, A2, A50, A11, A53, A42], end: R27, ugv_route: [R21, N22, R23, R24, R25, R26, R27]}
  - {start: R27, visits: [A36, A31, A25, A17], end: R27, ugv_route: [R27]}
