coroute: 1
mission: U75G25-0007
solver: toursplit
seed: 0
mission_time_s: 24836.85821096573
sorties:
  - {start: R7, visits: [A66, A70, A46], end: R9, ugv_route: [R7, R8, R9]}
  - {start: R9, visits: [A19, A56, A27, A31, A51, A53], end: R17, ugv_route: [R9, R10, R11, N12, R13, R14, R15, R16, R17]}
  - {start: R17, visits: [A25, A0, A50, A13], end: R15, ugv_route: [R17, R16, R15]}
  - {start: R15, visits: [A72, A59, A69, A5, A21, A18, A63, A8, A41, A55], end: R23, ugv_route: [R15, R14, R13, N12, R11, R10, R9, R8, R7, R0, R18, R19, R20, R21, R22, R23]}
  - {start: R23, visits: [A15, A49, A16, A68, A73, A45, A33], end: R4, ugv_route: [R23, R22, R21, R20, R19, R18, R0, N1, R2, R3, R4]}
  - {start: R4, visits: [A39, A24, A32, A14, A52, A62], end: R5, ugv_route: [R4, R5, R6, R5]}
  - {start: R5, visits: [], end: R4, ugv_route: [R5, R4]}
  - {start: R4, visits: [], end: R3, ugv_route: [R4, R3]}
  - {start: R3, visits: [A11, A54, A58, A47, A17, A1, A61, A10, A30, A64, A35, A2, A4], end: R11, ugv_route: [R3, R2, N1, R0, R7, R8, R9, R10, R11, N12, R13, R14, R13, N12, R11]}
  - {start: R11, visits: [A20, A34, A74, A37, A9, A23, A22], end: R25, ugv_route: [R11, R10, R9, R8, R7, R0, R18, R19, R20, R21, R22, R23, N24, R25]}
  - {start: R25, visits: [A42, A44, A65], end: R27, ugv_route: [R25, R26, R27]}
  - {start: R27, visits: [A38], end: R26, ugv_route: [R27, R26]}
  - {start: R26, visits: [A40, A26, A12, A36, A48, A71, A7, A3], end: R0, ugv_route: [R26, R25, N24, R23, R22, R21, R20, R19, R18, R0]}
  - {start: R0, visits: [A6, A57], end: R2, ugv_route: [R0, N1, R2]}
  - {start: R2, visits: [A43, A28, A60, A29, A67], end: R6, ugv_route: [R2, R3, R4, R5, R6]}
