coroute: 1
mission: U15G5-0007
solver: toursplit
seed: 0
mission_time_s: 11924.186163160375
sorties:
  - {start: R6, visits: [A1], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A8, A10, A6, A7, A11], end: R16, ugv_route: [R6, N5, N4, N3, N2, N1, N0, N7, N8, N9, N10, N11, N12, N13, N14, N15, R16]}
  - {start: R16, visits: [A0, A4, A9], end: R16, ugv_route: [R16, R17, R16]}
  - {start: R16, visits: [A5, A3], end: R27, ugv_route: [R16, N15, N14, N13, N12, N11, N10, N9, N8, N7, N0, N18, N19, N20, N21, N22, N23, R24, N25, N26, R27]}
  - {start: R27, visits: [A14, A2, A12], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A13], end: R27, ugv_route: [R27]}
