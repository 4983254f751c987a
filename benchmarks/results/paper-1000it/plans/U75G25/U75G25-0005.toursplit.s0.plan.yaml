coroute: 1
mission: U75G25-0005
solver: toursplit
seed: 0
mission_time_s: 22146.47459127888
sorties:
  - {start: R19, visits: [A28, A8, A27, A11, A59, A37, A74, A25, A14, A45, A34], end: R11, ugv_route: [R19, R18, R0, R7, N8, R9, R10, R11, R12, R13, R14, R13, R12, R11]}
  - {start: R11, visits: [], end: R10, ugv_route: [R11, R10]}
  - {start: R10, visits: [A17, A53, A33, A5, A46, A64, A48], end: R6, ugv_route: [R10, R9, N8, R7, R0, R1, R2, R3, R4, R5, R6]}
  - {start: R6, visits: [A47, A6, A26, A10], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A56, A30, A36, A16, A2, A9, A70, A21, A62, A7], end: R5, ugv_route: [R6, R5]}
  - {start: R5, visits: [A41, A57, A63, A69], end: R3, ugv_route: [R5, R4, R3]}
  - {start: R3, visits: [A61, A51, A71, A29, A31, A49, A38, A32, A0], end: R27, ugv_route: [R3, R2, R1, R0, R18, R19, R20, R21, N22, R23, R24, R25, R26, R27]}
  - {start: R27, visits: [A23], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A22, A72, A52, A67, A66], end: R17, ugv_route: [R27, R26, R25, R24, R23, N22, R21, R20, R19, R18, R0, R7, N8, R9, R10, R11, R12, R13, R14, R15, N16, R17]}
  - {start: R17, visits: [A3, A4, A50, A40], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A44, A43, A73, A18, A12, A58, A54, A1, A65], end: R18, ugv_route: [R17, N16, R15, R14, R13, R12, R11, R10, R9, N8, R7, R0, R18]}
  - {start: R18, visits: [A24, A20, A35, A42, A13, A55, A19, A15, A39, A68, A60], end: R25, ugv_route: [R18, R19, R20, R21, N22, R23, R24, R25]}
