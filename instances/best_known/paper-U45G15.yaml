family: paper
size: U45G15
about: 'Best-known plans of coroute.generate.paper(size, seed); instance name -> mission time, proven lower bound and how
  it was found (solver: who found the plan; bound_by: who proved the bound). Written by benchmarks/bench_exact.py; an entry
  is never replaced by a worse one.'
instances:
  U45G15-0000:
    mission_time_s: 14848.252136373494
    mission_time_min: 247.47086893955824
    lower_bound_s: 14848.252136373496
    status: optimal
    solver: exact
    bound_by: exact
    version: exact-4 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.1
    runtime_s: 51.987
    time_limit_s: 600.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-25T09:11:03Z'
    plan:
    - start: R4
      visits:
      - A30
      - A1
      - A31
      - A44
      - A20
      - A15
      end: R6
      ugv_route:
      - R4
      - R5
      - R6
    - start: R6
      visits:
      - A19
      - A18
      - A2
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A37
      - A25
      - A33
      - A27
      - A43
      - A3
      - A7
      - A10
      - A5
      - A13
      end: R22
      ugv_route: []
    - start: R22
      visits:
      - A32
      - A12
      - A35
      - A21
      - A39
      - A23
      - A29
      end: R27
      ugv_route:
      - R22
      - R20
      - R24
      - R27
    - start: R27
      visits:
      - A22
      - A9
      - A42
      - A41
      end: R1
      ugv_route:
      - R27
      - R24
      - R0
      - R1
    - start: R1
      visits:
      - A24
      - A38
      - A11
      - A34
      - A14
      - A40
      - A17
      - A26
      end: R9
      ugv_route:
      - R1
      - R20
      - R10
      - R9
    - start: R9
      visits:
      - A28
      - A4
      - A8
      - A36
      - A0
      - A6
      - A16
      end: R17
      ugv_route:
      - R9
      - R16
      - R17
  U45G15-0001:
    mission_time_s: 16320.069386911116
    mission_time_min: 272.0011564485186
    lower_bound_s: 16214.33701773281
    status: timeout
    solver: toursplit
    bound_by: exact
    version: exact-4 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.1
    runtime_s: 593.266
    time_limit_s: 600.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-25T09:11:55Z'
    plan:
    - start: R27
      visits:
      - A3
      - A42
      - A20
      end: R27
      ugv_route:
      - R27
    - start: R27
      visits:
      - A14
      - A1
      - A9
      end: R24
      ugv_route:
      - R27
      - N26
      - R25
      - R24
    - start: R24
      visits:
      - A21
      - A36
      - A8
      - A17
      - A23
      - A7
      - A40
      - A35
      - A34
      - A41
      end: R11
      ugv_route:
      - R24
      - N23
      - R22
      - R21
      - N20
      - N19
      - R18
      - R0
      - R7
      - R8
      - N9
      - N10
      - R11
    - start: R11
      visits:
      - A13
      - A39
      - A30
      - A26
      - A12
      end: R17
      ugv_route:
      - R11
      - N12
      - R13
      - N14
      - N15
      - N16
      - R17
    - start: R17
      visits:
      - A16
      - A18
      - A19
      - A31
      - A28
      - A22
      - A25
      - A43
      - A38
      - A4
      end: R0
      ugv_route:
      - R17
      - N16
      - N15
      - N14
      - R13
      - N12
      - R11
      - N10
      - N9
      - R8
      - R7
      - R0
    - start: R0
      visits:
      - A0
      - A32
      - A33
      - A10
      - A29
      - A37
      end: R6
      ugv_route:
      - R0
      - N1
      - R2
      - N3
      - N4
      - R5
      - R6
    - start: R6
      visits:
      - A6
      - A11
      - A44
      - A5
      - A24
      - A15
      end: R6
      ugv_route:
      - R6
    - start: R6
      visits:
      - A2
      - A27
      end: R5
      ugv_route:
      - R6
      - R5
  U45G15-0002:
    mission_time_s: 20711.12197098284
    mission_time_min: 345.18536618304734
    lower_bound_s: 20711.12197098284
    status: optimal
    solver: exact
    bound_by: exact
    version: exact-4 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.1
    runtime_s: 104.009
    time_limit_s: 600.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-25T09:21:49Z'
    plan:
    - start: R17
      visits:
      - A42
      - A9
      - A2
      - A44
      end: R14
      ugv_route: []
    - start: R14
      visits:
      - A26
      - A27
      - A40
      - A11
      - A30
      - A39
      end: R17
      ugv_route: []
    - start: R17
      visits:
      - A6
      - A23
      - A0
      - A15
      end: R10
      ugv_route: []
    - start: R10
      visits:
      - A31
      - A16
      - A5
      - A10
      - A34
      - A17
      - A14
      - A35
      - A24
      - A12
      - A29
      end: R5
      ugv_route:
      - R10
      - R6
      - R5
    - start: R5
      visits:
      - A19
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A33
      - A43
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A7
      end: R3
      ugv_route: []
    - start: R3
      visits:
      - A41
      - A36
      - A4
      - A20
      end: R21
      ugv_route: []
    - start: R21
      visits:
      - A28
      - A32
      - A21
      - A13
      - A18
      end: R27
      ugv_route:
      - R21
      - R20
      - R23
      - R27
    - start: R27
      visits:
      - A38
      - A37
      - A1
      - A8
      - A22
      - A3
      - A25
      end: R27
      ugv_route:
      - R27
      - R23
      - R27
  U45G15-0003:
    mission_time_s: 15818.054225947226
    mission_time_min: 263.6342370991204
    lower_bound_s: 15818.054225947226
    status: optimal
    solver: toursplit
    bound_by: exact
    version: exact-4 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.1
    runtime_s: 41.15
    time_limit_s: 600.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-25T09:23:33Z'
    plan:
    - start: R2
      visits:
      - A39
      - A12
      - A41
      - A9
      - A16
      end: R6
      ugv_route:
      - R2
      - R3
      - R4
      - N5
      - R6
    - start: R6
      visits:
      - A19
      - A18
      - A40
      - A32
      - A0
      end: R6
      ugv_route:
      - R6
    - start: R6
      visits:
      - A15
      - A3
      - A33
      - A29
      - A25
      - A35
      - A30
      - A27
      - A28
      end: R12
      ugv_route:
      - R6
      - N5
      - R4
      - R3
      - R2
      - R1
      - R0
      - N7
      - R8
      - N9
      - N10
      - R11
      - R12
    - start: R12
      visits:
      - A38
      - A10
      - A1
      - A36
      end: R16
      ugv_route:
      - R12
      - R13
      - N14
      - N15
      - R16
    - start: R16
      visits:
      - A22
      - A2
      end: R17
      ugv_route:
      - R16
      - R17
    - start: R17
      visits:
      - A44
      - A26
      - A6
      - A8
      - A4
      - A37
      - A23
      - A31
      - A24
      end: R1
      ugv_route:
      - R17
      - R16
      - N15
      - N14
      - R13
      - R12
      - R11
      - N10
      - N9
      - R8
      - N7
      - R0
      - R1
    - start: R1
      visits:
      - A43
      - A34
      - A7
      - A11
      - A14
      - A5
      - A42
      end: R27
      ugv_route:
      - R1
      - R0
      - N18
      - R19
      - N20
      - N21
      - N22
      - N23
      - R24
      - N25
      - N26
      - R27
    - start: R27
      visits:
      - A20
      - A21
      - A17
      - A13
      end: R27
      ugv_route:
      - R27
  U45G15-0004:
    mission_time_s: 20978.541815435685
    mission_time_min: 349.64236359059475
    lower_bound_s: 20978.541815435685
    status: optimal
    solver: exact
    bound_by: exact
    version: exact-4 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.1
    runtime_s: 161.252
    time_limit_s: 600.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-25T09:24:14Z'
    plan:
    - start: R11
      visits:
      - A5
      - A16
      - A21
      - A22
      - A36
      end: R17
      ugv_route:
      - R11
      - R10
      - R17
    - start: R17
      visits:
      - A29
      - A6
      - A39
      end: R17
      ugv_route:
      - R17
      - R15
      - R17
    - start: R17
      visits:
      - A14
      - A7
      - A1
      - A43
      - A24
      - A32
      - A9
      end: R10
      ugv_route:
      - R17
      - R16
      - R9
      - R10
    - start: R10
      visits:
      - A13
      - A23
      - A37
      - A2
      - A44
      - A19
      - A11
      - A25
      end: R6
      ugv_route:
      - R10
      - R9
      - R6
    - start: R6
      visits:
      - A33
      - A8
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A40
      - A15
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A0
      end: R6
      ugv_route:
      - R6
      - R1
      - R6
    - start: R6
      visits:
      - A27
      - A35
      - A12
      - A20
      - A28
      - A38
      end: R20
      ugv_route:
      - R6
      - R1
      - R20
    - start: R20
      visits:
      - A42
      - A30
      - A17
      - A31
      - A10
      - A34
      end: R27
      ugv_route:
      - R20
      - R18
      - R21
      - R27
    - start: R27
      visits:
      - A4
      - A26
      - A3
      - A18
      - A41
      end: R27
      ugv_route:
      - R27
      - R21
      - R27
  U45G15-0005:
    mission_time_s: 20706.104093198377
    mission_time_min: 345.10173488663963
    lower_bound_s: 20486.25021549792
    status: timeout
    solver: toursplit
    bound_by: exact
    version: exact-4 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.1
    runtime_s: 573.538
    time_limit_s: 600.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-25T09:26:55Z'
    plan:
    - start: R0
      visits:
      - A38
      end: R7
      ugv_route:
      - R0
      - R7
    - start: R7
      visits:
      - A39
      - A42
      - A4
      - A20
      - A5
      end: R17
      ugv_route:
      - R7
      - N8
      - R9
      - R10
      - N11
      - N12
      - R13
      - R14
      - N15
      - N16
      - R17
    - start: R17
      visits:
      - A27
      end: R17
      ugv_route:
      - R17
    - start: R17
      visits:
      - A8
      - A1
      end: R17
      ugv_route:
      - R17
    - start: R17
      visits:
      - A36
      - A40
      - A37
      end: R13
      ugv_route:
      - R17
      - N16
      - N15
      - R14
      - R13
    - start: R13
      visits:
      - A16
      - A26
      - A28
      - A21
      - A18
      - A10
      - A41
      - A33
      end: R6
      ugv_route:
      - R13
      - N12
      - N11
      - R10
      - R9
      - N8
      - R7
      - R0
      - R1
      - N2
      - N3
      - N4
      - N5
      - R6
    - start: R6
      visits:
      - A23
      - A31
      - A13
      - A30
      end: R6
      ugv_route:
      - R6
    - start: R6
      visits:
      - A11
      - A43
      - A9
      - A29
      - A32
      end: R21
      ugv_route:
      - R6
      - N5
      - N4
      - N3
      - N2
      - R1
      - R0
      - N18
      - N19
      - R20
      - R21
    - start: R21
      visits:
      - A7
      - A0
      - A17
      - A24
      - A25
      - A3
      end: R27
      ugv_route:
      - R21
      - N22
      - R23
      - N24
      - R25
      - R26
      - R27
    - start: R27
      visits:
      - A2
      - A22
      - A34
      - A15
      - A6
      end: R27
      ugv_route:
      - R27
    - start: R27
      visits:
      - A12
      - A44
      - A14
      - A35
      - A19
      end: R25
      ugv_route:
      - R27
      - R26
      - R25
  U45G15-0006:
    mission_time_s: 18106.971460549772
    mission_time_min: 301.7828576758295
    lower_bound_s: 18106.971460549772
    status: optimal
    solver: exact
    bound_by: exact
    version: exact-4 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.1
    runtime_s: 54.293
    time_limit_s: 600.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-25T09:36:29Z'
    plan:
    - start: R6
      visits:
      - A5
      - A37
      - A4
      - A42
      - A21
      end: R6
      ugv_route:
      - R6
      - R4
      - R6
    - start: R6
      visits:
      - A30
      - A20
      - A16
      end: R4
      ugv_route: []
    - start: R4
      visits:
      - A2
      - A22
      - A6
      - A32
      - A3
      - A43
      end: R22
      ugv_route: []
    - start: R22
      visits:
      - A15
      - A28
      - A34
      - A38
      - A19
      - A0
      end: R27
      ugv_route:
      - R22
      - N23
      - R24
      - N25
      - R26
      - R27
    - start: R27
      visits:
      - A12
      - A26
      - A10
      - A24
      - A35
      end: R27
      ugv_route:
      - R27
      - R24
      - R27
    - start: R27
      visits:
      - A9
      - A27
      - A14
      - A17
      - A13
      - A41
      end: R7
      ugv_route:
      - R27
      - R24
      - R7
    - start: R7
      visits:
      - A36
      - A18
      - A8
      - A40
      - A44
      - A11
      - A39
      end: R10
      ugv_route:
      - R7
      - R19
      - R8
      - R10
    - start: R10
      visits:
      - A25
      - A29
      - A31
      - A1
      - A23
      end: R17
      ugv_route: []
    - start: R17
      visits:
      - A7
      - A33
      end: R17
      ugv_route:
      - R17
      - R16
      - R17
  U45G15-0007:
    mission_time_s: 17644.022454497117
    mission_time_min: 294.06704090828526
    lower_bound_s: 17644.022454497117
    status: optimal
    solver: exact
    bound_by: exact
    version: exact-4 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.1
    runtime_s: 48.523
    time_limit_s: 600.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-25T09:37:23Z'
    plan:
    - start: R4
      visits:
      - A27
      - A24
      - A14
      - A31
      - A10
      - A0
      - A37
      end: R27
      ugv_route: []
    - start: R27
      visits:
      - A15
      - A33
      - A20
      - A25
      - A26
      - A1
      end: R23
      ugv_route: []
    - start: R23
      visits:
      - A7
      - A36
      - A12
      - A6
      - A8
      - A30
      - A35
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A21
      - A5
      - A9
      - A39
      - A38
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A44
      - A43
      - A17
      - A19
      - A3
      - A23
      - R10
      end: R10
      ugv_route: []
    - start: R10
      visits:
      - A11
      - A22
      - A40
      end: R14
      ugv_route:
      - R10
      - R11
      - R14
    - start: R14
      visits:
      - A34
      - A29
      - A41
      - A16
      - A2
      end: R17
      ugv_route:
      - R14
      - R11
      - R10
      - R17
    - start: R17
      visits:
      - A18
      - A42
      - A4
      - A28
      end: R17
      ugv_route: []
    - start: R17
      visits:
      - A13
      - A32
      end: R17
      ugv_route: []
  U45G15-0008:
    mission_time_s: 19632.326473287416
    mission_time_min: 327.2054412214569
    lower_bound_s: 19632.326473287416
    status: optimal
    solver: exact
    bound_by: exact
    version: exact-4 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.1
    runtime_s: 75.57
    time_limit_s: 600.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-25T09:38:12Z'
    plan:
    - start: R27
      visits:
      - A7
      - A15
      - A35
      end: R27
      ugv_route:
      - R27
      - R24
      - R27
    - start: R27
      visits:
      - A24
      - A31
      - A6
      - A19
      - A17
      - A12
      - A27
      - A2
      end: R22
      ugv_route:
      - R27
      - R24
      - R19
      - R22
    - start: R22
      visits:
      - A43
      - A32
      - A30
      - A33
      end: R4
      ugv_route:
      - R22
      - R7
      - R1
      - R4
    - start: R4
      visits:
      - A42
      - A8
      - A40
      - A36
      - A29
      - A28
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A26
      - A10
      - A25
      - A13
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A14
      - A34
      - A20
      - A39
      end: R10
      ugv_route: []
    - start: R10
      visits:
      - A3
      - A37
      - A41
      - A18
      - A9
      - A22
      end: R15
      ugv_route: []
    - start: R15
      visits:
      - A5
      - A38
      - A21
      - A44
      end: R17
      ugv_route:
      - R15
      - R11
      - R17
    - start: R17
      visits:
      - A0
      - A4
      - A16
      - A1
      - A23
      - A11
      end: R17
      ugv_route: []
  U45G15-0009:
    mission_time_s: 17252.746572411168
    mission_time_min: 287.5457762068528
    lower_bound_s: 17252.746572411168
    status: optimal
    solver: exact
    bound_by: exact
    version: exact-4 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.1
    runtime_s: 108.252
    time_limit_s: 600.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-25T09:39:28Z'
    plan:
    - start: R4
      visits:
      - A28
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A2
      - A6
      - A36
      - A32
      end: R12
      ugv_route:
      - R6
      - R2
      - R12
    - start: R12
      visits:
      - A10
      - A22
      - A7
      - A21
      - A43
      - A24
      - A1
      end: R17
      ugv_route: []
    - start: R17
      visits:
      - A25
      - A40
      - A15
      - A18
      - A31
      end: R14
      ugv_route:
      - R17
      - R12
      - R14
    - start: R14
      visits:
      - A12
      - A42
      - A29
      - A11
      - A37
      - A41
      - A39
      end: R2
      ugv_route: []
    - start: R2
      visits:
      - A8
      - A30
      - A27
      - A3
      - A16
      - A19
      - A35
      - R21
      end: R21
      ugv_route:
      - R2
      - R5
      - R21
    - start: R21
      visits:
      - A34
      - A4
      - A14
      - A33
      end: R24
      ugv_route: []
    - start: R24
      visits:
      - A9
      - A44
      - A5
      - A20
      - A23
      - A26
      end: R27
      ugv_route:
      - R24
      - R23
      - R27
    - start: R27
      visits:
      - A17
      - A0
      - A13
      - A38
      end: R27
      ugv_route: []
