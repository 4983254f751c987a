coroute: 1
mission: U30G10-0006
solver: toursplit
seed: 0
mission_time_s: 14197.929213656502
sorties:
  - {start: R8, visits: [A21, A16, A9], end: R17, ugv_route: [R8, R9, N10, R11, N12, N13, N14, N15, N16, R17]}
  - {start: R17, visits: [A7], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A23, A22, A24, A15, A12], end: R8, ugv_route: [R17, N16, N15, N14, N13, N12, R11, N10, R9, R8]}
  - {start: R8, visits: [A5, A26, A3], end: R6, ugv_route: [R8, N7, N0, R18, N0, N1, N2, N3, N4, N5, R6]}
  - {start: R6, visits: [A8, A6, A27, A11, A25, A0], end: R18, ugv_route: [R6, N5, N4, N3, N2, N1, N0, R18]}
  - {start: R18, visits: [A29, A17, A13, A10, A20], end: R27, ugv_route: [R18, N19, N20, N21, R22, R23, N24, R25, N26, R27]}
  - {start: R27, visits: [A2, A4, A1, A19, A28, A18, A14], end: R22, ugv_route: [R27, N26, R25, N24, R23, R22]}
