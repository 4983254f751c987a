coroute: 1
mission: U60G20-0004
solver: toursplit
seed: 0
mission_time_s: 24732.22148343912
sorties:
  - {start: R1, visits: [A11, A18, A14], end: R23, ugv_route: [R1, N0, R18, R19, N20, R21, R22, R23]}
  - {start: R23, visits: [A34, A55, A32, A13, A19], end: R6, ugv_route: [R23, R22, R21, N20, R19, R18, N0, R1, N2, N3, R4, R5, R6]}
  - {start: R6, visits: [A38, A27, A3, A43, A25], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A46, A16, A1, A0, A29, A21, A24, A54, A51, A35, A5], end: R10, ugv_route: [R6, R5, R4, N3, N2, R1, N0, R7, R8, N9, R10]}
  - {start: R10, visits: [A39, A20, A17, A4, A9, A42, A59, A12], end: R27, ugv_route: [R10, N9, R8, R7, N0, R18, R19, N20, R21, R22, R23, R24, N25, N26, R27]}
  - {start: R27, visits: [A50, A44, A47, A45, A10, A52, A58, A41, A6], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A36, A40, A26, A37, A49], end: R17, ugv_route: [R27, N26, N25, R24, R23, R22, R21, N20, R19, R18, N0, R7, R8, N9, R10, R11, R12, R13, R14, R15, N16, R17]}
  - {start: R17, visits: [A33, A28, A30], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A22], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A48, A8], end: R7, ugv_route: [R17, N16, R15, R14, R13, R12, R11, R10, N9, R8, R7]}
  - {start: R7, visits: [A2, A56, A53, A23, A15, A7, A31, A57], end: R24, ugv_route: [R7, N0, R18, R19, N20, R21, R22, R23, R24]}
