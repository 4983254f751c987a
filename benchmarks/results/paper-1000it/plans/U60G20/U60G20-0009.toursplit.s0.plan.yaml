coroute: 1
mission: U60G20-0009
solver: toursplit
seed: 0
mission_time_s: 19837.062227750546
sorties:
  - {start: R11, visits: [A10, A58, A42, A21, A50, A56, A51, A36, A53, A2], end: R6, ugv_route: [R11, N10, R9, N8, N7, R0, R1, N2, R3, N4, N5, R6]}
  - {start: R6, visits: [A47, A5, A0, A17], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A40, A6, A29, A8, A1, A32, A22, A30], end: R24, ugv_route: [R6, N5, N4, R3, N2, R1, R0, R18, R19, R20, R21, R22, R23, R24]}
  - {start: R24, visits: [A55, A23, A45, A33, A25, A35, A31, A14, A16], end: R15, ugv_route: [R24, R23, R22, R21, R20, R19, R18, R0, N7, N8, R9, N10, R11, R12, R13, R14, R15]}
  - {start: R15, visits: [A59, A3, A41, A28], end: R17, ugv_route: [R15, N16, R17]}
  - {start: R17, visits: [A19, A54, A57], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A20, A46, A37, A7, A34, A15, A18, A24, A48, A43, A27], end: R18, ugv_route: [R17, N16, R15, R14, R13, R12, R11, N10, R9, N8, N7, R0, R18]}
  - {start: R18, visits: [A38, A44, A12, A49, A26, A39, A4, A9, A11], end: R27, ugv_route: [R18, R19, R20, R21, R22, R23, R24, R25, N26, R27]}
  - {start: R27, visits: [A52, A13], end: R27, ugv_route: [R27]}
