coroute: 1
mission: U30G10-0005
solver: toursplit
seed: 0
mission_time_s: 14614.815678806779
sorties:
  - {start: R19, visits: [A4, A15, A9, A25, A20, A28], end: R16, ugv_route: [R19, R18, R0, N7, N8, N9, N10, R11, N12, R13, N14, N15, R16]}
  - {start: R16, visits: [A5, A1], end: R17, ugv_route: [R16, R17]}
  - {start: R17, visits: [A16, A7, A8, A17, A13, A19], end: R11, ugv_route: [R17, R16, N15, N14, R13, N12, R11]}
  - {start: R11, visits: [A6, A10, A26, R27], end: R25, ugv_route: [R11, N10, N9, N8, N7, R0, R18, R19, N20, N21, N22, N23, N24, R25]}
  - {start: R25, visits: [A11, A22, A0, A23, A24, A29], end: R6, ugv_route: [R25, N24, N23, N22, N21, N20, R19, R18, R0, N1, N2, N3, N4, N5, R6]}
  - {start: R6, visits: [A3, A14], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A12, A2, A21, A18, A27], end: R11, ugv_route: [R6, N5, N4, N3, N2, N1, R0, N7, N8, N9, N10, R11]}
