coroute: 1
mission: U75G25-0009
solver: toursplit
seed: 0
mission_time_s: 25250.300753448933
sorties:
  - {start: R17, visits: [A56, A45, A57, A60, A2], end: R14, ugv_route: [R17, N16, R15, R14]}
  - {start: R14, visits: [A0, A70], end: R5, ugv_route: [R14, R13, N12, R11, R10, R9, R8, R7, R0, R1, R2, N3, R4, R5]}
  - {start: R5, visits: [A54, A28, A25, A71, A36, A49, A4, A41, A34], end: R14, ugv_route: [R5, R4, N3, R2, R1, R0, R7, R8, R9, R10, R11, N12, R13, R14]}
  - {start: R14, visits: [A26, A22, A67, A17, A9], end: R17, ugv_route: [R14, R15, N16, R17]}
  - {start: R17, visits: [A69, A66, A61, A38, A20, A35, A11], end: R11, ugv_route: [R17, N16, R15, R14, R13, N12, R11]}
  - {start: R11, visits: [A72, A14], end: R1, ugv_route: [R11, R10, R9, R8, R7, R0, R1]}
  - {start: R1, visits: [A15, A24, A73, A12, A16, A33], end: R6, ugv_route: [R1, R2, N3, R4, R5, R6]}
  - {start: R6, visits: [A52, A40, A7, A44, A13, A74, A30], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A51, A29, A3, A21, A31, A1, A48, A46], end: R19, ugv_route: [R6, R5, R4, N3, R2, R1, R0, R18, R19]}
  - {start: R19, visits: [A65, A10, A5, A32, A37, A59, A62, A43, A42, A23, A39, A68], end: R26, ugv_route: [R19, R20, R21, R22, R23, R24, R25, R26, R27, R26]}
  - {start: R26, visits: [A47, A58, A63, A53, A6, A27], end: R27, ugv_route: [R26, R27]}
  - {start: R27, visits: [A50, A19, A8, A55, A64, A18], end: R21, ugv_route: [R27, R26, R25, R24, R23, R22, R21]}
