coroute: 1
mission: U60G20-0006
solver: toursplit
seed: 0
mission_time_s: 19156.923638326534
sorties:
  - {start: R16, visits: [A8, A58, A10, A17, A47, A12], end: R17, ugv_route: [R16, R17]}
  - {start: R17, visits: [A9, A25, A35, A26, A4, A40, A36, A33], end: R13, ugv_route: [R17, R16, R15, R14, R13, R12, R13]}
  - {start: R13, visits: [A42, A39, A32, A13, A15, A5, A27, A16, A0], end: R9, ugv_route: [R13, R12, R11, R10, R9]}
  - {start: R9, visits: [A37, A14, A41, A53, A38, A11, A45, A31, A29, A49, A56], end: R25, ugv_route: [R9, R8, N7, N0, R18, R19, N20, R21, N22, N23, R24, R25]}
  - {start: R25, visits: [A18], end: R27, ugv_route: [R25, N26, R27]}
  - {start: R27, visits: [A48, A23, A3, A30, A24, A19], end: R24, ugv_route: [R27, N26, R25, R24]}
  - {start: R24, visits: [A51, A55, A57], end: R3, ugv_route: [R24, N23, N22, R21, N20, R19, R18, N0, N1, N2, R3]}
  - {start: R3, visits: [A20, A46, A52, A1, A54, A22, A6, A21, A44], end: R6, ugv_route: [R3, R4, R5, R6]}
  - {start: R6, visits: [A7, A43, A59, A28, A2, A50, A34], end: R6, ugv_route: [R6]}
