family: paper
size: U45G15
about: 'Best-known plans of coroute.generate.paper(size, seed); instance name -> mission time, proven lower bound and how
  it was found (solver: who found the plan; bound_by: who proved the bound). Written by benchmarks/bench_exact.py; an entry
  is never replaced by a worse one.'
instances:
  U45G15-0000:
    mission_time_s: 14848.252136373494
    mission_time_min: 247.47086893955824
    lower_bound_s: 14848.252136373494
    status: optimal
    solver: toursplit
    bound_by: exact
    version: exact-3 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.0
    runtime_s: 82.54
    time_limit_s: 300.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-15T21:20:35Z'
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
      ugv_route:
      - R6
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
      ugv_route:
      - R6
      - R5
      - R4
      - R3
      - N2
      - R1
      - R0
      - N18
      - N19
      - R20
      - N21
      - R22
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
      - N23
      - R24
      - N25
      - N26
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
      - N26
      - N25
      - R24
      - N23
      - R22
      - N21
      - R20
      - N19
      - N18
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
      - R0
      - N7
      - N8
      - R9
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
      - R10
      - N11
      - R12
      - N13
      - N14
      - N15
      - R16
      - R17
  U45G15-0001:
    mission_time_s: 16458.36833781338
    mission_time_min: 274.3061389635563
    lower_bound_s: 15549.132395389706
    status: timeout
    solver: toursplit
    bound_by: exact
    version: exact-3 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.0
    runtime_s: 310.443
    time_limit_s: 300.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-15T21:21:58Z'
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
      - A43
      - A27
      - A2
      end: R6
      ugv_route:
      - R11
      - N10
      - N9
      - R8
      - R7
      - R0
      - N1
      - R2
      - N3
      - N4
      - R5
      - R6
    - start: R6
      visits:
      - A15
      - A24
      - A5
      - A44
      - A11
      - A6
      end: R6
      ugv_route:
      - R6
    - start: R6
      visits:
      - A37
      - A29
      - A10
      - A33
      - A32
      - A0
      end: R0
      ugv_route:
      - R6
      - R5
      - N4
      - N3
      - R2
      - N1
      - R0
    - start: R0
      visits:
      - A4
      - A38
      - A25
      - A22
      - A28
      - A31
      - A19
      - A18
      - A16
      end: R17
      ugv_route:
      - R0
      - R7
      - R8
      - N9
      - N10
      - R11
      - N12
      - R13
      - N14
      - N15
      - N16
      - R17
    - start: R17
      visits:
      - A12
      - A26
      - A30
      - A39
      end: R17
      ugv_route:
      - R17
  U45G15-0002:
    mission_time_s: 20711.12197098284
    mission_time_min: 345.18536618304734
    lower_bound_s: 20711.12197098284
    status: optimal
    solver: toursplit
    bound_by: exact
    version: exact-3 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.0
    runtime_s: 112.82
    time_limit_s: 300.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-15T21:27:09Z'
    plan:
    - start: R17
      visits:
      - A39
      - A30
      - A11
      - A40
      - A27
      - A26
      end: R14
      ugv_route:
      - R17
      - R16
      - N15
      - R14
    - start: R14
      visits:
      - A44
      - A2
      - A9
      - A42
      end: R17
      ugv_route:
      - R14
      - N15
      - R16
      - R17
    - start: R17
      visits:
      - A6
      - A23
      - A0
      - A15
      end: R10
      ugv_route:
      - R17
      - R16
      - N15
      - R14
      - N13
      - R12
      - N11
      - R10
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
      - N9
      - R8
      - N7
      - N0
      - R1
      - N2
      - R3
      - N4
      - R5
    - start: R5
      visits:
      - A19
      end: R6
      ugv_route:
      - R5
      - R6
    - start: R6
      visits:
      - A43
      - A33
      end: R6
      ugv_route:
      - R6
    - start: R6
      visits:
      - A7
      end: R3
      ugv_route:
      - R6
      - R5
      - N4
      - R3
    - start: R3
      visits:
      - A41
      - A36
      - A4
      - A20
      end: R21
      ugv_route:
      - R3
      - N2
      - R1
      - N0
      - N18
      - N19
      - R20
      - R21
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
      - R22
      - R23
      - N24
      - N25
      - N26
      - R27
    - start: R27
      visits:
      - A25
      - A3
      - A22
      - A8
      - A1
      - A37
      - A38
      end: R27
      ugv_route:
      - R27
  U45G15-0003:
    mission_time_s: 15818.054225947226
    mission_time_min: 263.6342370991204
    lower_bound_s: 15818.054225947226
    status: optimal
    solver: toursplit
    bound_by: exact
    version: exact-3 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.0
    runtime_s: 66.497
    time_limit_s: 300.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-15T21:29:01Z'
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
      - A13
      - A17
      - A21
      - A20
      end: R27
      ugv_route:
      - R27
  U45G15-0004:
    mission_time_s: 21062.65429110563
    mission_time_min: 351.04423818509383
    lower_bound_s: 20682.48824596357
    status: timeout
    solver: exact
    bound_by: exact
    version: exact-3 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.0
    runtime_s: 301.545
    time_limit_s: 300.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-15T21:30:08Z'
    plan:
    - start: R11
      visits:
      - A5
      - A37
      - A16
      - A21
      - A22
      - A36
      end: R17
      ugv_route: []
    - start: R17
      visits:
      - A39
      - A6
      - A29
      end: R17
      ugv_route: []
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
      ugv_route: []
    - start: R10
      visits:
      - A13
      - A23
      - A11
      - A2
      - A19
      - A44
      - A40
      end: R6
      ugv_route:
      - R10
      - R9
      - R7
      - R18
      - R1
      - R6
    - start: R6
      visits:
      - A8
      - A33
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A0
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A15
      - A40
      - A25
      end: R1
      ugv_route:
      - R6
      - R7
      - R1
    - start: R1
      visits:
      - A27
      - A35
      - A12
      - A20
      - A28
      - A38
      end: R21
      ugv_route:
      - R1
      - R7
      - R21
    - start: R21
      visits:
      - A42
      - A30
      - A17
      - A31
      - A10
      - A34
      end: R27
      ugv_route:
      - R21
      - N22
      - N23
      - N24
      - N25
      - R26
      - R27
    - start: R27
      visits:
      - A4
      - A26
      - A3
      - A18
      - A41
      end: R27
      ugv_route: []
