coroute: 1
mission: U60G20-0002
solver: toursplit
seed: 0
mission_time_s: 25160.026428255453
sorties:
  - {start: R20, visits: [A19, A58, A32, A9, A45, A54], end: R27, ugv_route: [R20, N21, R22, N23, R24, R25, N26, R27]}
  - {start: R27, visits: [A38, A15, A18, A7], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A57, A48, A51, A36, A43], end: R22, ugv_route: [R27, N26, R25, R24, N23, R22]}
  - {start: R22, visits: [A12, A24, A41, A34, A8, A40, A50, A16], end: R1, ugv_route: [R22, N21, R20, N19, R18, N0, R1, R2, R3, R4, R3, R2, R1]}
  - {start: R1, visits: [A53, A23, A49, A29, A1, A30, A55], end: R14, ugv_route: [R1, N0, R7, R8, N9, N10, R11, R12, N13, R14, R15, R16, R15, R14]}
  - {start: R14, visits: [A39, A2, A33, A14, A25, A42, A26, A52], end: R17, ugv_route: [R14, R15, R16, R17]}
  - {start: R17, visits: [A56, A27, A10], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A35], end: R15, ugv_route: [R17, R16, R15]}
  - {start: R15, visits: [A59, A37, A4, A20, A21, A6, A0], end: R3, ugv_route: [R15, R14, N13, R12, R11, N10, N9, R8, R7, N0, R1, R2, R3]}
  - {start: R3, visits: [A17, A31], end: R6, ugv_route: [R3, R4, R5, R6]}
  - {start: R6, visits: [A47, A22, A13, A46], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A11, A28], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A5, A44, A3], end: R6, ugv_route: [R6]}
