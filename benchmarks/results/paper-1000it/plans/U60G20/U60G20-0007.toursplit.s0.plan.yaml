coroute: 1
mission: U60G20-0007
solver: toursplit
seed: 0
mission_time_s: 20695.40398515361
sorties:
  - {start: R9, visits: [A8, A27, A14, A54, A4, A7, A42, A47, A37], end: R6, ugv_route: [R9, R8, R7, R0, N1, N2, R3, N4, R5, R6]}
  - {start: R6, visits: [A46, A1, A19], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A25, A12], end: R3, ugv_route: [R6, R5, N4, R3]}
  - {start: R3, visits: [A45, A3, A29, A58, A49, A10, A6], end: R3, ugv_route: [R3, N2, N1, R0, R7, R8, R7, R0, N1, N2, R3]}
  - {start: R3, visits: [A5, A43, A52, A59, A56, A32, A39, A28, A16, A18, A21], end: R14, ugv_route: [R3, N2, N1, R0, R7, R8, R9, N10, R11, R12, R13, R14]}
  - {start: R14, visits: [A9, A31, A23, A40, A2, A55, A44], end: R17, ugv_route: [R14, R15, N16, R17]}
  - {start: R17, visits: [A20, A57], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A48, A51, A33, A41, A36, A17, A35], end: R23, ugv_route: [R17, N16, R15, R14, R13, R12, R11, N10, R9, R8, R7, R0, N18, R19, R20, R21, N22, R23]}
  - {start: R23, visits: [], end: R25, ugv_route: [R23, N24, R25]}
  - {start: R25, visits: [A34, A38, A53, A13, A30, A11, A15, A50], end: R27, ugv_route: [R25, N24, R23, N22, R21, N22, R23, N24, R25, R26, R27]}
  - {start: R27, visits: [A22, A26, A0, A24], end: R27, ugv_route: [R27]}
