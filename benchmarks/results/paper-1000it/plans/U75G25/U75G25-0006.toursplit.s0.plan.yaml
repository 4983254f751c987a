coroute: 1
mission: U75G25-0006
solver: toursplit
seed: 0
mission_time_s: 27915.448582801197
sorties:
  - {start: R21, visits: [A49, A74], end: R19, ugv_route: [R21, R20, R19]}
  - {start: R19, visits: [A11, A63, A66, A28, A39, A34, A1, A2, A18], end: R6, ugv_route: [R19, N18, N0, R1, R2, R3, R4, R5, R6]}
  - {start: R6, visits: [A14, A21, A65, A50], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A70, A0, A29], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A35, A52], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A33, A9, A48, A44, A56, A40, A55], end: R12, ugv_route: [R6, R5, R4, R3, R2, R1, N0, R7, R8, R9, R10, N11, R12]}
  - {start: R12, visits: [A7, A20, A72, A19, A46, A16, A69, A6], end: R17, ugv_route: [R12, R13, R14, R15, R16, R17]}
  - {start: R17, visits: [A68, A53, A58, A57, A23, A67], end: R10, ugv_route: [R17, R16, R15, R14, R13, R12, N11, R10]}
  - {start: R10, visits: [A73, A54, A42, A64, A4, A71, A31, A8, A5, A3, A60], end: R25, ugv_route: [R10, R9, R8, R7, N0, N18, R19, R20, R21, R22, R23, R24, R25]}
  - {start: R25, visits: [A22, A38, A51, A43, A15, A10, A17], end: R27, ugv_route: [R25, R26, R27]}
  - {start: R27, visits: [A36, A37, A13, A47, A30, A12], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A27, A32, A61, A25], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A45, A26, A62, A24], end: R16, ugv_route: [R27, R26, R25, R24, R23, R22, R21, R20, R19, N18, N0, R7, R8, R9, R10, N11, R12, R13, R14, R15, R16]}
  - {start: R16, visits: [A59, A41], end: R17, ugv_route: [R16, R17]}
