coroute: 1
mission: U30G10-0008
solver: toursplit
seed: 0
mission_time_s: 14965.519232375533
sorties:
  - {start: R7, visits: [A17, A18, A25, A8, A26], end: R17, ugv_route: [R7, R8, N9, N10, N11, N12, N13, R14, N15, N16, R17]}
  - {start: R17, visits: [A4, A14, A12, A2], end: R14, ugv_route: [R17, N16, N15, R14]}
  - {start: R14, visits: [A29, A24, A22, A1, A27, A23, A28, A21, A9], end: R27, ugv_route: [R14, N13, N12, N11, N10, N9, R8, R7, N0, R18, N19, N20, N21, N22, R23, R24, N25, N26, R27]}
  - {start: R27, visits: [A0, A20, A16, A19, A15], end: R18, ugv_route: [R27, N26, N25, R24, R23, N22, N21, N20, N19, R18]}
  - {start: R18, visits: [A13, A5, A7, A11], end: R6, ugv_route: [R18, N0, N1, N2, N3, R4, N5, R6]}
  - {start: R6, visits: [A10, A6], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A3], end: R6, ugv_route: [R6]}
