coroute: 1
mission: U75G25-0003
solver: toursplit
seed: 0
mission_time_s: 26984.20725476654
sorties:
  - {start: R27, visits: [A53, A69, A48, A55, A12, A38, A10, A74], end: R25, ugv_route: [R27, R26, R25]}
  - {start: R25, visits: [A17, A40, A39, A72, A29], end: R27, ugv_route: [R25, R26, R27]}
  - {start: R27, visits: [A5, A60, A67, A54], end: R23, ugv_route: [R27, R26, R25, N24, R23]}
  - {start: R23, visits: [A52, A49, A31, A41, A43, A23, A59, A47], end: R20, ugv_route: [R23, R22, N21, R20]}
  - {start: R20, visits: [A32, A63, A73, A9, A3, A57, A27, A0, A8], end: R6, ugv_route: [R20, R19, R18, R0, R1, R2, R3, R4, N5, R6]}
  - {start: R6, visits: [A68, A44], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A58, A26, A51, A6], end: R4, ugv_route: [R6, N5, R4]}
  - {start: R4, visits: [A66, A34, A36, A2, A42, A65, A14], end: R14, ugv_route: [R4, R3, R2, R1, R0, R7, R8, R9, R10, R11, R12, R13, R14]}
  - {start: R14, visits: [A1, A30, A61, A50, A62, A11, A64], end: R17, ugv_route: [R14, R15, R16, R17]}
  - {start: R17, visits: [A16, A15, A20, A35, A25], end: R16, ugv_route: [R17, R16]}
  - {start: R16, visits: [A56, A46, A28, A18, A13, A7, A19, A45], end: R17, ugv_route: [R16, R17]}
  - {start: R17, visits: [A21, A22, A33, A24, A70, A4, A37, A71], end: R19, ugv_route: [R17, R16, R15, R14, R13, R12, R11, R10, R9, R8, R7, R0, R18, R19]}
