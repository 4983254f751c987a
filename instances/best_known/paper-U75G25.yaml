family: paper
size: U75G25
about: 'Best-known plans of coroute.generate.paper(size, seed); instance name -> mission time, proven lower bound and how
  it was found (solver: who found the plan; bound_by: who proved the bound). Written by benchmarks/bench_exact.py; an entry
  is never replaced by a worse one.'
instances:
  U75G25-0000:
    mission_time_s: 27089.532641242895
    mission_time_min: 451.4922106873816
    lower_bound_s: 25709.437079561874
    status: timeout
    solver: toursplit
    bound_by: exact
    version: exact-3 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.1
    runtime_s: 1205.029
    time_limit_s: 1200.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-25T08:42:45Z'
    plan:
    - start: R1
      visits:
      - A20
      - A3
      - A33
      - A32
      - A66
      - A59
      - A54
      - A67
      end: R6
      ugv_route:
      - R1
      - R2
      - R3
      - R4
      - R5
      - R6
    - start: R6
      visits:
      - A64
      - A13
      - A36
      - A40
      end: R6
      ugv_route:
      - R6
    - start: R6
      visits:
      - A5
      - A14
      end: R6
      ugv_route:
      - R6
    - start: R6
      visits:
      - A47
      - A6
      - A10
      - A71
      - A21
      end: R22
      ugv_route:
      - R6
      - R5
      - R4
      - R3
      - R2
      - R1
      - R0
      - R18
      - R19
      - R20
      - R21
      - R22
    - start: R22
      visits:
      - A58
      - A17
      - A50
      - A8
      - A0
      - A44
      - A73
      - A56
      - A9
      - A7
      - A53
      end: R26
      ugv_route:
      - R22
      - R23
      - R24
      - N25
      - R26
      - R27
      - R26
    - start: R26
      visits:
      - A18
      - A29
      - A19
      - A34
      - A63
      - A37
      - A1
      - A22
      - A65
      end: R27
      ugv_route:
      - R26
      - R27
    - start: R27
      visits:
      - A41
      - A28
      - A57
      end: R27
      ugv_route:
      - R27
    - start: R27
      visits:
      - A51
      - A31
      - A55
      - A52
      - A74
      - A48
      - A24
      - A27
      - A62
      end: R14
      ugv_route:
      - R27
      - R26
      - N25
      - R24
      - R23
      - R22
      - R21
      - R20
      - R19
      - R18
      - R0
      - R7
      - N8
      - R9
      - R10
      - R11
      - R12
      - R13
      - R14
    - start: R14
      visits:
      - A15
      - A61
      end: R17
      ugv_route:
      - R14
      - R15
      - N16
      - R17
    - start: R17
      visits:
      - A25
      - A30
      - A2
      end: R17
      ugv_route:
      - R17
    - start: R17
      visits:
      - A11
      - A46
      - A49
      - A43
      - A69
      - A39
      end: R11
      ugv_route:
      - R17
      - N16
      - R15
      - R14
      - R13
      - R12
      - R11
    - start: R11
      visits:
      - A12
      - A60
      - A26
      - A68
      - A35
      - A38
      - A23
      - A42
      end: R3
      ugv_route:
      - R11
      - R10
      - R9
      - N8
      - R7
      - R0
      - R1
      - R2
      - R3
    - start: R3
      visits:
      - A16
      - A45
      - A70
      - A72
      - A4
      end: R9
      ugv_route:
      - R3
      - R2
      - R1
      - R0
      - R7
      - N8
      - R9
    bound_version: exact-4 (coroute 0.1.0)
    bound_time_limit_s: 1200.0
    bound_date: '2026-12-25T09:08:19Z'
