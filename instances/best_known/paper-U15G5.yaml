family: paper
size: U15G5
about: 'Best-known plans of coroute.generate.paper(size, seed); instance name -> mission time, proven lower bound and how
  it was found (solver: who found the plan; bound_by: who proved the bound). Written by benchmarks/bench_exact.py; an entry
  is never replaced by a worse one.'
instances:
  U15G5-0000:
    mission_time_s: 14259.473819656803
    mission_time_min: 237.65789699428007
    lower_bound_s: 14259.473819656803
    status: optimal
    solver: exact
    bound_by: exact
    version: exact-2 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.0
    runtime_s: 0.738
    time_limit_s: 600.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-13T17:02:02Z'
    plan:
    - start: R27
      visits:
      - A10
      end: R22
      ugv_route: []
    - start: R22
      visits:
      - A9
      - A8
      - A5
      - A12
      - A4
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A2
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A0
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A1
      - A6
      - A7
      end: R22
      ugv_route: []
    - start: R22
      visits:
      - A11
      - A14
      - A3
      end: R16
      ugv_route: []
    - start: R16
      visits:
      - A13
      end: R17
      ugv_route: []
  U15G5-0001:
    mission_time_s: 13837.563306796326
    mission_time_min: 230.62605511327212
    lower_bound_s: 13837.563306796326
    status: optimal
    solver: exact
    bound_by: exact
    version: exact-2 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.0
    runtime_s: 0.185
    time_limit_s: 600.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-13T17:02:02Z'
    plan:
    - start: R6
      visits:
      - A10
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A3
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A0
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A8
      - A11
      end: R12
      ugv_route: []
    - start: R12
      visits:
      - R27
      - A2
      - A13
      - A12
      - A5
      end: R13
      ugv_route:
      - R12
      - R17
      - R13
    - start: R13
      visits:
      - A6
      - A1
      - A9
      end: R17
      ugv_route:
      - R13
      - R12
      - R17
    - start: R17
      visits:
      - A14
      - A4
      - A7
      end: R17
      ugv_route:
      - R17
      - R13
      - R12
      - R17
  U15G5-0002:
    mission_time_s: 13820.214896018173
    mission_time_min: 230.33691493363622
    lower_bound_s: 13820.214896018173
    status: optimal
    solver: exact
    bound_by: exact
    version: exact-2 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.0
    runtime_s: 0.419
    time_limit_s: 600.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-13T17:02:02Z'
    plan:
    - start: R27
      visits:
      - A0
      end: R27
      ugv_route:
      - R27
      - R22
      - R27
    - start: R27
      visits:
      - A9
      - A1
      end: R22
      ugv_route: []
    - start: R22
      visits:
      - A13
      - A6
      - A14
      - A2
      - A4
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A7
      end: R7
      ugv_route: []
    - start: R7
      visits:
      - A12
      end: R17
      ugv_route: []
    - start: R17
      visits:
      - A11
      - A5
      end: R17
      ugv_route: []
    - start: R17
      visits:
      - A3
      - A8
      - A10
      end: R17
      ugv_route: []
  U15G5-0003:
    mission_time_s: 9816.249232610178
    mission_time_min: 163.6041538768363
    lower_bound_s: 9816.249232610176
    status: optimal
    solver: exact
    bound_by: exact
    version: exact-2 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.0
    runtime_s: 2.043
    time_limit_s: 600.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-13T17:02:02Z'
    plan:
    - start: R6
      visits:
      - A9
      - A5
      end: R6
      ugv_route:
      - R6
      - R2
      - R6
    - start: R6
      visits:
      - A3
      - A7
      - A12
      - A11
      - A4
      - A1
      end: R21
      ugv_route:
      - R6
      - R2
      - R21
    - start: R21
      visits:
      - A10
      - A13
      - A0
      end: R21
      ugv_route:
      - R21
      - R27
      - R21
    - start: R21
      visits:
      - A8
      - A14
      - A2
      end: R17
      ugv_route: []
    - start: R17
      visits:
      - A6
      end: R17
      ugv_route: []
  U15G5-0004:
    mission_time_s: 12944.672210341474
    mission_time_min: 215.74453683902456
    lower_bound_s: 12944.672210341472
    status: optimal
    solver: exact
    bound_by: exact
    version: exact-2 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.0
    runtime_s: 0.577
    time_limit_s: 600.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-13T17:02:02Z'
    plan:
    - start: R19
      visits:
      - A10
      - A6
      - A2
      end: R17
      ugv_route: []
    - start: R17
      visits:
      - A13
      end: R17
      ugv_route: []
    - start: R17
      visits:
      - A12
      - A0
      end: R17
      ugv_route: []
    - start: R17
      visits:
      - A5
      - R6
      - A1
      - A8
      end: R19
      ugv_route: []
    - start: R19
      visits:
      - A3
      - A7
      - A9
      end: R27
      ugv_route:
      - R19
      - R25
      - R27
    - start: R27
      visits:
      - A14
      - A11
      - A4
      end: R27
      ugv_route:
      - R27
      - R25
      - R27
  U15G5-0005:
    mission_time_s: 11627.32937104235
    mission_time_min: 193.78882285070583
    lower_bound_s: 11627.32937104235
    status: optimal
    solver: exact
    bound_by: exact
    version: exact-2 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.0
    runtime_s: 0.215
    time_limit_s: 600.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-13T17:02:02Z'
    plan:
    - start: R27
      visits:
      - A10
      - A12
      - A6
      end: R27
      ugv_route:
      - R27
      - R22
      - R27
    - start: R27
      visits:
      - A5
      - A9
      - A13
      end: R22
      ugv_route: []
    - start: R22
      visits:
      - A1
      - A4
      end: R6
      ugv_route:
      - R22
      - R18
      - R6
    - start: R6
      visits:
      - A7
      - A0
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A11
      - A8
      - A3
      end: R17
      ugv_route: []
    - start: R17
      visits:
      - A2
      - A14
      end: R17
      ugv_route: []
  U15G5-0006:
    mission_time_s: 14371.96295965684
    mission_time_min: 239.53271599428066
    lower_bound_s: 14371.96295965684
    status: optimal
    solver: exact
    bound_by: exact
    version: exact-2 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.0
    runtime_s: 0.263
    time_limit_s: 600.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-13T17:02:02Z'
    plan:
    - start: R11
      visits:
      - A10
      - A0
      end: R17
      ugv_route:
      - R11
      - R14
      - R17
    - start: R17
      visits:
      - A1
      end: R14
      ugv_route: []
    - start: R14
      visits:
      - A7
      - A13
      - A9
      end: R27
      ugv_route: []
    - start: R27
      visits:
      - A4
      end: R27
      ugv_route: []
    - start: R27
      visits:
      - A2
      - A3
      - A8
      - A5
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A6
      - A14
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A12
      - A11
      end: R6
      ugv_route: []
  U15G5-0007:
    mission_time_s: 11780.92311014846
    mission_time_min: 196.34871850247433
    lower_bound_s: 11780.92311014846
    status: optimal
    solver: exact
    bound_by: exact
    version: exact-2 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.0
    runtime_s: 0.811
    time_limit_s: 600.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-13T17:02:02Z'
    plan:
    - start: R6
      visits:
      - A1
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A6
      - A10
      - A7
      - A8
      end: R24
      ugv_route: []
    - start: R24
      visits:
      - A13
      end: R27
      ugv_route: []
    - start: R27
      visits:
      - A12
      - A14
      - A2
      end: R27
      ugv_route:
      - R27
      - R24
      - R27
    - start: R27
      visits:
      - A3
      - A5
      - A11
      end: R16
      ugv_route: []
    - start: R16
      visits:
      - A9
      - A4
      - A0
      end: R17
      ugv_route: []
  U15G5-0008:
    mission_time_s: 12533.283576038486
    mission_time_min: 208.88805960064144
    lower_bound_s: 12533.283576038486
    status: optimal
    solver: exact
    bound_by: exact
    version: exact-2 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.0
    runtime_s: 0.496
    time_limit_s: 600.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-13T17:02:02Z'
    plan:
    - start: R6
      visits:
      - A10
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A9
      - A7
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A4
      end: R9
      ugv_route: []
    - start: R9
      visits:
      - A11
      - A3
      - A14
      - A2
      - A13
      end: R17
      ugv_route: []
    - start: R17
      visits:
      - A1
      - A6
      - A5
      - A8
      end: R19
      ugv_route:
      - R17
      - R9
      - R19
    - start: R19
      visits:
      - A0
      - A12
      end: R27
      ugv_route: []
  U15G5-0009:
    mission_time_s: 11421.233883047134
    mission_time_min: 190.35389805078557
    lower_bound_s: 11421.233883047134
    status: optimal
    solver: exact
    bound_by: exact
    version: exact-2 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.0
    runtime_s: 0.874
    time_limit_s: 600.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-13T17:02:02Z'
    plan:
    - start: R11
      visits:
      - A10
      - A9
      - A8
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A7
      - A4
      - A13
      end: R23
      ugv_route: []
    - start: R23
      visits:
      - A5
      - A12
      end: R23
      ugv_route:
      - R23
      - R27
      - R23
    - start: R23
      visits:
      - A1
      - A0
      - A11
      - A6
      end: R17
      ugv_route: []
    - start: R17
      visits:
      - A14
      - A2
      - A3
      end: R17
      ugv_route: []
  U15G5-0010:
    mission_time_s: 15084.717613714633
    mission_time_min: 251.41196022857721
    lower_bound_s: 15084.717613714633
    status: optimal
    solver: exact
    bound_by: exact
    version: exact-2 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.0
    runtime_s: 0.6
    time_limit_s: 600.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-13T17:02:02Z'
    plan:
    - start: R6
      visits:
      - A12
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A9
      - A0
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A11
      - A3
      - A4
      end: R20
      ugv_route: []
    - start: R20
      visits:
      - A6
      - R17
      - A14
      - A13
      end: R25
      ugv_route:
      - R20
      - R27
      - R25
    - start: R25
      visits:
      - A8
      end: R27
      ugv_route: []
    - start: R27
      visits:
      - A10
      - A5
      - A1
      end: R27
      ugv_route:
      - R27
      - R25
      - R27
    - start: R27
      visits:
      - A7
      - A2
      end: R27
      ugv_route:
      - R27
      - R25
      - R27
  U15G5-0011:
    mission_time_s: 9350.117213824338
    mission_time_min: 155.8352868970723
    lower_bound_s: 9350.117213824338
    status: optimal
    solver: exact
    bound_by: exact
    version: exact-2 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.0
    runtime_s: 1.647
    time_limit_s: 600.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-13T17:02:02Z'
    plan:
    - start: R17
      visits:
      - A4
      - A11
      end: R17
      ugv_route: []
    - start: R17
      visits:
      - A6
      - A7
      - A0
      - A8
      - A9
      - A3
      - A2
      end: R17
      ugv_route: []
    - start: R17
      visits:
      - A14
      - A1
      - A13
      end: R3
      ugv_route: []
    - start: R3
      visits:
      - R6
      - A10
      - A5
      - A12
      end: R26
      ugv_route:
      - R3
      - R27
      - R26
  U15G5-0012:
    mission_time_s: 9069.07668194849
    mission_time_min: 151.15127803247483
    lower_bound_s: 9069.07668194849
    status: optimal
    solver: exact
    bound_by: exact
    version: exact-2 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.0
    runtime_s: 2.985
    time_limit_s: 600.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-13T17:02:02Z'
    plan:
    - start: R27
      visits:
      - A0
      - A1
      - A7
      - A3
      end: R27
      ugv_route: []
    - start: R27
      visits:
      - A6
      - A5
      - A14
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A13
      - A4
      - A9
      - A10
      - A8
      end: R15
      ugv_route:
      - R6
      - R7
      - R15
    - start: R15
      visits:
      - A2
      - A11
      - A12
      end: R17
      ugv_route: []
  U15G5-0013:
    mission_time_s: 12857.816293416574
    mission_time_min: 214.29693822360957
    lower_bound_s: 12857.816293416574
    status: optimal
    solver: exact
    bound_by: exact
    version: exact-2 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.0
    runtime_s: 0.228
    time_limit_s: 600.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-13T17:02:02Z'
    plan:
    - start: R17
      visits:
      - A10
      - A13
      - A14
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A3
      - A12
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A11
      - A8
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A6
      - A0
      end: R23
      ugv_route: []
    - start: R23
      visits:
      - A7
      - A2
      - A9
      - A4
      end: R27
      ugv_route:
      - R23
      - R26
      - R27
    - start: R27
      visits:
      - A5
      - A1
      end: R27
      ugv_route:
      - R27
      - R26
      - R23
      - R27
  U15G5-0014:
    mission_time_s: 14194.637848799499
    mission_time_min: 236.57729747999164
    lower_bound_s: 14194.637848799499
    status: optimal
    solver: exact
    bound_by: exact
    version: exact-2 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.0
    runtime_s: 2.054
    time_limit_s: 600.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-13T17:02:02Z'
    plan:
    - start: R3
      visits:
      - A0
      - A10
      end: R22
      ugv_route: []
    - start: R22
      visits:
      - A6
      end: R27
      ugv_route: []
    - start: R27
      visits:
      - A12
      - A7
      end: R27
      ugv_route:
      - R27
      - R22
      - R27
    - start: R27
      visits:
      - A8
      - A1
      - A9
      end: R6
      ugv_route:
      - R27
      - R22
      - R6
    - start: R6
      visits:
      - A13
      - A14
      end: R3
      ugv_route: []
    - start: R3
      visits:
      - A3
      - A4
      - A5
      - A11
      end: R17
      ugv_route: []
    - start: R17
      visits:
      - A2
      end: R17
      ugv_route: []
  U15G5-0015:
    mission_time_s: 11248.111096814668
    mission_time_min: 187.46851828024447
    lower_bound_s: 11248.111096814668
    status: optimal
    solver: exact
    bound_by: exact
    version: exact-2 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.0
    runtime_s: 1.019
    time_limit_s: 600.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-13T17:02:02Z'
    plan:
    - start: R17
      visits:
      - A11
      - A8
      - A5
      end: R17
      ugv_route: []
    - start: R17
      visits:
      - A6
      - A13
      - A0
      - A12
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A10
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A7
      - A14
      - A4
      - A2
      - A1
      - A9
      end: R24
      ugv_route:
      - R6
      - R19
      - R24
    - start: R24
      visits:
      - A3
      end: R27
      ugv_route: []
  U15G5-0016:
    mission_time_s: 13701.143849048938
    mission_time_min: 228.35239748414898
    lower_bound_s: 13701.143849048936
    status: optimal
    solver: exact
    bound_by: exact
    version: exact-2 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.0
    runtime_s: 0.625
    time_limit_s: 600.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-13T17:02:02Z'
    plan:
    - start: R6
      visits:
      - A1
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A14
      - A8
      - A2
      end: R15
      ugv_route:
      - R6
      - R13
      - R15
    - start: R15
      visits:
      - A11
      - A12
      - A7
      end: R17
      ugv_route:
      - R15
      - R13
      - R17
    - start: R17
      visits:
      - A5
      - A10
      - A4
      - A13
      end: R13
      ugv_route:
      - R17
      - R15
      - R13
    - start: R13
      visits:
      - A3
      - A0
      - A9
      end: R27
      ugv_route: []
    - start: R27
      visits:
      - A6
      end: R27
      ugv_route: []
  U15G5-0017:
    mission_time_s: 9296.810939896342
    mission_time_min: 154.94684899827237
    lower_bound_s: 9296.810939896342
    status: optimal
    solver: exact
    bound_by: exact
    version: exact-2 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.0
    runtime_s: 0.489
    time_limit_s: 600.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-13T17:02:02Z'
    plan:
    - start: R23
      visits:
      - A4
      - A7
      - A14
      - A12
      end: R27
      ugv_route:
      - R23
      - R19
      - R27
    - start: R27
      visits:
      - A13
      end: R27
      ugv_route: []
    - start: R27
      visits:
      - A8
      - R17
      - A5
      end: R19
      ugv_route: []
    - start: R19
      visits:
      - A10
      - A9
      - A3
      - A0
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A2
      - A6
      - A11
      - A1
      end: R6
      ugv_route: []
  U15G5-0018:
    mission_time_s: 12479.25758274767
    mission_time_min: 207.98762637912785
    lower_bound_s: 12479.25758274767
    status: optimal
    solver: exact
    bound_by: exact
    version: exact-2 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.0
    runtime_s: 1.501
    time_limit_s: 600.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-13T17:02:02Z'
    plan:
    - start: R6
      visits:
      - A12
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A9
      - A5
      - A13
      end: R23
      ugv_route: []
    - start: R23
      visits:
      - A8
      end: R23
      ugv_route:
      - R23
      - R27
      - R23
    - start: R23
      visits:
      - A11
      - A1
      - A4
      - A2
      - A14
      end: R10
      ugv_route: []
    - start: R10
      visits:
      - A7
      - A10
      - A6
      end: R17
      ugv_route: []
    - start: R17
      visits:
      - A3
      - A0
      end: R17
      ugv_route: []
  U15G5-0019:
    mission_time_s: 8962.453031332492
    mission_time_min: 149.37421718887487
    lower_bound_s: 8962.453031332492
    status: optimal
    solver: exact
    bound_by: exact
    version: exact-2 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.0
    runtime_s: 3.282
    time_limit_s: 600.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-13T17:02:02Z'
    plan:
    - start: R11
      visits:
      - A14
      - R17
      - A5
      - A6
      end: R11
      ugv_route:
      - R11
      - R15
      - R11
    - start: R11
      visits:
      - A7
      - A4
      - A1
      - A0
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A13
      - A11
      end: R11
      ugv_route: []
    - start: R11
      visits:
      - A3
      - A12
      - A10
      - A2
      - A9
      - A8
      end: R27
      ugv_route: []
