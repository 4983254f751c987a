coroute: 1
mission: U75G25-0000
solver: toursplit
seed: 0
mission_time_s: 28572.57554498734
sorties:
  - {start: R1, visits: [A54, A59, A32, A33, A20, A4], end: R9, ugv_route: [R1, R0, R7, N8, R9, R10, R9]}
  - {start: R9, visits: [A39, A12, A72, A60, A68, A26, A70, A45, A42], end: R5, ugv_route: [R9, N8, R7, R0, R1, R2, R3, R4, R5]}
  - {start: R5, visits: [A67, A16, A3, A58, A17, A50, A8, A0, A44, A73, A51], end: R27, ugv_route: [R5, R4, R3, R2, R1, R0, R18, R19, R20, R21, R22, R23, R24, N25, R26, R27]}
  - {start: R27, visits: [A41, A28, A57], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A18, A29, A19, A34, A63, A37, A1, A22, A65], end: R26, ugv_route: [R27, R26]}
  - {start: R26, visits: [A53, A56, A9, A7], end: R26, ugv_route: [R26]}
  - {start: R26, visits: [A31, A55, A52, A74, A48, A24, A27, A62], end: R14, ugv_route: [R26, N25, R24, R23, R22, R21, R20, R19, R18, R0, R7, N8, R9, R10, R11, R12, R13, R14]}
  - {start: R14, visits: [A61, A15], end: R17, ugv_route: [R14, R15, N16, R17]}
  - {start: R17, visits: [A25, A30, A2], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A11, A46, A49, A43], end: R12, ugv_route: [R17, N16, R15, R14, R13, R12]}
  - {start: R12, visits: [A69, A35, A38, A23], end: R6, ugv_route: [R12, R11, R10, R9, N8, R7, R0, R1, R2, R3, R4, R5, R6]}
  - {start: R6, visits: [A40, A36, A13], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A5, A14, A64], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A47, A6, A10, A71, A21, A66], end: R20, ugv_route: [R6, R5, R4, R3, R2, R1, R0, R18, R19, R20]}
