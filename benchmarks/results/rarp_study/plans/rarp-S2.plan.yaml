coroute: 1
mission: rarp-S2
solver: toursplit
seed: 0
mission_time_s: 573.5644771730077
sorties:
  - {start: R3, visits: [A4, A2], end: R4, ugv_route: [R3, R4]}
  - {start: R4, visits: [A7], end: R3, ugv_route: [R4, R3]}
  - {start: R3, visits: [A8], end: R6, ugv_route: [R3, R2, R5, R6]}
  - {start: R6, visits: [A3], end: R2, ugv_route: [R6, R5, R2]}
  - {start: R2, visits: [A1, A0, A6, A5], end: R8, ugv_route: [R2, N7, R8]}
  - {start: R8, visits: [A9], end: R8, ugv_route: [R8]}
