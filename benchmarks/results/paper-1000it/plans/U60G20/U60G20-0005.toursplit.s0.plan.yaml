coroute: 1
mission: U60G20-0005
solver: toursplit
seed: 0
mission_time_s: 27135.04416019567
sorties:
  - {start: R7, visits: [A59, A9, A37, A8, A4], end: R6, ugv_route: [R7, R0, R1, N2, R3, R4, R5, R6]}
  - {start: R6, visits: [A40, A28, A10, A45], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A14, A43, A53, A36], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A3, A23, A21], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A48, A25, A17, A24, A35], end: R18, ugv_route: [R6, R5, R4, R3, N2, R1, R0, R18]}
  - {start: R18, visits: [A38, A2, A47, A58, A0, A56, A46, A12, A5, A52, A13, A1, A34], end: R15, ugv_route: [R18, R0, R7, R8, R9, R10, N11, R12, R13, N14, R15]}
  - {start: R15, visits: [A22, A6, A51, A20, A54], end: R17, ugv_route: [R15, N16, R17]}
  - {start: R17, visits: [A39, A50, A27], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A32, A16, A11, A49], end: R15, ugv_route: [R17, N16, R15]}
  - {start: R15, visits: [A55, A44, A19, A29, A41, A30, A7], end: R26, ugv_route: [R15, N14, R13, R12, N11, R10, R9, R8, R7, R0, R18, R19, N20, R21, N22, R23, N24, N25, R26]}
  - {start: R26, visits: [A26], end: R27, ugv_route: [R26, R27]}
  - {start: R27, visits: [A42], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A18, A57, A31, A33, A15], end: R1, ugv_route: [R27, R26, N25, N24, R23, N22, R21, N20, R19, R18, R0, R1]}
