coroute: 1
mission: U60G20-0000
solver: toursplit
seed: 0
mission_time_s: 26507.968403276514
sorties:
  - {start: R24, visits: [A25, A18, A39, A44, A34, A17, A3], end: R3, ugv_route: [R24, N23, N22, N21, R20, R19, N18, R0, R1, R2, R3]}
  - {start: R3, visits: [A19, A53, A15, A48, A28, A52], end: R5, ugv_route: [R3, R4, R5]}
  - {start: R5, visits: [A5, A37, A16, A6], end: R6, ugv_route: [R5, R6]}
  - {start: R6, visits: [A54, A38, A40, A23, A27, A12, A32], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A0, A45, A58], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A50, A13, A22], end: R13, ugv_route: [R6, R5, R4, R3, R2, R1, R0, R7, R8, N9, N10, R11, N12, R13]}
  - {start: R13, visits: [A24, A4, A1, A42], end: R17, ugv_route: [R13, R14, R15, R16, R17]}
  - {start: R17, visits: [A35, A8, A30, A29], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A9, A26, A7, A57, A33, A41], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A56], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A46, A2, A14, A11], end: R13, ugv_route: [R17, R16, R15, R14, R13]}
  - {start: R13, visits: [A51, A59], end: R24, ugv_route: [R13, N12, R11, N10, N9, R8, R7, R0, N18, R19, R20, N21, N22, N23, R24]}
  - {start: R24, visits: [A43, A20, A55, A10, A47, A21, A49], end: R26, ugv_route: [R24, N25, R26, R27, R26]}
  - {start: R26, visits: [A31, A36], end: R24, ugv_route: [R26, N25, R24]}
