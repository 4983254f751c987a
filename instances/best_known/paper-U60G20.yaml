family: paper
size: U60G20
about: 'Best-known plans of coroute.generate.paper(size, seed); instance name -> mission time, proven lower bound and how
  it was found (solver: who found the plan; bound_by: who proved the bound). Written by benchmarks/bench_exact.py; an entry
  is never replaced by a worse one.'
instances:
  U60G20-0000:
    mission_time_s: 24575.600139800255
    mission_time_min: 409.5933356633376
    lower_bound_s: 24575.600139800255
    status: optimal
    solver: exact
    bound_by: exact
    version: exact-4 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.1
    runtime_s: 360.62
    time_limit_s: 1200.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-25T09:41:43Z'
    plan:
    - start: R24
      visits:
      - A21
      - A47
      - A10
      - A55
      - A20
      - A43
      end: R27
      ugv_route: []
    - start: R27
      visits:
      - A49
      - A31
      - A36
      end: R24
      ugv_route: []
    - start: R24
      visits:
      - A25
      - A18
      - A39
      - A44
      - A34
      - A17
      - A5
      end: R5
      ugv_route:
      - R24
      - R0
      - R5
    - start: R5
      visits:
      - A52
      - A58
      - A45
      - A0
      - A40
      - A38
      - A54
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A32
      - A12
      - A27
      - A23
      end: R6
      ugv_route:
      - R6
      - R5
      - R6
    - start: R6
      visits:
      - A6
      - A16
      - A37
      - A3
      - A19
      end: R0
      ugv_route:
      - R6
      - R1
      - R19
      - R0
    - start: R0
      visits:
      - A53
      end: R7
      ugv_route: []
    - start: R7
      visits:
      - A28
      - A22
      - A50
      - A13
      - A48
      - A15
      end: R11
      ugv_route:
      - R7
      - R13
      - R11
    - start: R11
      visits:
      - A24
      - A4
      - A59
      - A51
      - A42
      - A1
      end: R15
      ugv_route: []
    - start: R15
      visits:
      - A9
      - A26
      - A7
      - A57
      - A33
      - A41
      end: R17
      ugv_route: []
    - start: R17
      visits:
      - A29
      - A30
      - A8
      - A35
      end: R17
      ugv_route:
      - R17
      - R11
      - R17
    - start: R17
      visits:
      - A56
      end: R17
      ugv_route: []
    - start: R17
      visits:
      - A11
      - A46
      - A2
      - A14
      end: R17
      ugv_route:
      - R17
      - R15
      - R17
  U60G20-0001:
    mission_time_s: 22161.804438262065
    mission_time_min: 369.36340730436774
    lower_bound_s: 22161.804438262065
    status: optimal
    solver: exact
    bound_by: exact
    version: exact-4 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.1
    runtime_s: 143.228
    time_limit_s: 1200.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-25T09:47:43Z'
    plan:
    - start: R13
      visits:
      - A31
      - A15
      - A33
      - A9
      - A54
      - A25
      end: R17
      ugv_route:
      - R13
      - R12
      - R16
      - R17
    - start: R17
      visits:
      - A46
      - A5
      - A19
      end: R16
      ugv_route: []
    - start: R16
      visits:
      - A57
      - A6
      - A26
      - A39
      - A55
      - A50
      - A49
      end: R2
      ugv_route:
      - R16
      - R9
      - R2
    - start: R2
      visits:
      - A8
      - A48
      - A59
      - A34
      - A51
      end: R6
      ugv_route:
      - R2
      - R19
      - R4
      - R6
    - start: R6
      visits:
      - A22
      - A44
      - A40
      - A52
      - A0
      - A10
      end: R6
      ugv_route:
      - R6
      - R4
      - R6
    - start: R6
      visits:
      - A4
      - A35
      - A53
      - A27
      end: R6
      ugv_route: []
    - start: R6
      visits:
      - A16
      - A41
      - A45
      end: R5
      ugv_route: []
    - start: R5
      visits:
      - A43
      - A23
      - A28
      - A14
      - A37
      - A7
      - A47
      - A32
      end: R22
      ugv_route:
      - R5
      - R18
      - R22
    - start: R22
      visits:
      - A42
      - A58
      end: R24
      ugv_route: []
    - start: R24
      visits:
      - A36
      - A20
      - A17
      - A30
      - A21
      - A3
      end: R26
      ugv_route:
      - R24
      - R27
      - R26
    - start: R26
      visits:
      - A12
      - A18
      - A11
      - A56
      - A38
      - A29
      - A24
      - A1
      - A13
      end: R10
      ugv_route:
      - R26
      - R0
      - R10
    - start: R10
      visits:
      - A2
      end: R10
      ugv_route: []
  U60G20-0002:
    mission_time_s: 23842.831383539957
    mission_time_min: 397.3805230589993
    lower_bound_s: 23573.06767349315
    status: timeout
    solver: toursplit
    bound_by: exact
    version: exact-4 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.1
    runtime_s: 1202.965
    time_limit_s: 1200.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-25T09:50:07Z'
    plan:
    - start: R20
      visits:
      - A58
      - A32
      - A9
      - A12
      - A57
      end: R25
      ugv_route:
      - R20
      - N21
      - R22
      - N23
      - R24
      - R25
    - start: R25
      visits:
      - A45
      - A54
      - A18
      - A7
      - A15
      - A38
      end: R27
      ugv_route:
      - R25
      - N26
      - R27
    - start: R27
      visits:
      - A43
      - A36
      - A48
      - A51
      - A34
      - A41
      - A24
      - A40
      - A16
      end: R2
      ugv_route:
      - R27
      - N26
      - R25
      - R24
      - N23
      - R22
      - N21
      - R20
      - N19
      - R18
      - N0
      - R1
      - R2
    - start: R2
      visits:
      - A0
      - A6
      - A20
      - A4
      - A37
      - A59
      end: R15
      ugv_route:
      - R2
      - R1
      - N0
      - R7
      - R8
      - N9
      - N10
      - R11
      - R12
      - N13
      - R14
      - R15
    - start: R15
      visits:
      - A35
      end: R17
      ugv_route:
      - R15
      - R16
      - R17
    - start: R17
      visits:
      - A56
      - A27
      - A10
      end: R17
      ugv_route:
      - R17
    - start: R17
      visits:
      - A52
      - A26
      - A42
      - A25
      - A14
      - A33
      - A2
      - A39
      end: R14
      ugv_route:
      - R17
      - R16
      - R15
      - R14
    - start: R14
      visits:
      - A55
      - A30
      - A1
      - A29
      - A49
      - A23
      - A53
      - A21
      - A13
      - A22
      end: R5
      ugv_route:
      - R14
      - N13
      - R12
      - R11
      - N10
      - N9
      - R8
      - R7
      - N0
      - R1
      - R2
      - R3
      - R4
      - R5
    - start: R5
      visits:
      - A47
      - A17
      - A31
      end: R6
      ugv_route:
      - R5
      - R6
    - start: R6
      visits:
      - A46
      end: R6
      ugv_route:
      - R6
    - start: R6
      visits:
      - A28
      - A11
      end: R6
      ugv_route:
      - R6
    - start: R6
      visits:
      - A3
      - A44
      - A5
      - A8
      - A50
      - A19
      end: R20
      ugv_route:
      - R6
      - R5
      - R4
      - R3
      - R2
      - R1
      - N0
      - R18
      - N19
      - R20
  U60G20-0003:
    mission_time_s: 20225.63829789489
    mission_time_min: 337.0939716315815
    lower_bound_s: 20225.63829789489
    status: optimal
    solver: exact
    bound_by: exact
    version: exact-4 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.1
    runtime_s: 407.488
    time_limit_s: 1200.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-25T10:10:29Z'
    plan:
    - start: R10
      visits:
      - A16
      - A20
      - A24
      - A50
      - A51
      - A5
      - A56
      - A47
      - A28
      end: R27
      ugv_route:
      - R10
      - R0
      - R24
      - R27
    - start: R27
      visits:
      - A49
      - A42
      - A57
      - A48
      - A4
      end: R24
      ugv_route: []
    - start: R24
      visits:
      - A9
      - A31
      end: R22
      ugv_route: []
    - start: R22
      visits:
      - A19
      - A58
      - A54
      - A33
      end: R19
      ugv_route:
      - R22
      - R27
      - R19
    - start: R19
      visits:
      - A41
      - A40
      - A3
      - A34
      - A55
      end: R3
      ugv_route: []
    - start: R3
      visits:
      - A43
      - A26
      - A11
      - A27
      - A8
      - A10
      - A25
      - A13
      end: R6
      ugv_route:
      - R3
      - N4
      - N5
      - R6
    - start: R6
      visits:
      - A59
      - A45
      - A35
      - A12
      - A17
      - A39
      - A44
      - A29
      - A32
      - A53
      - A37
      end: R9
      ugv_route:
      - R6
      - R0
      - R9
    - start: R9
      visits:
      - A15
      - A18
      - A0
      - A36
      - A2
      - A6
      - A14
      - A23
      - A38
      - A7
      end: R17
      ugv_route:
      - R9
      - R7
      - R11
      - R17
    - start: R17
      visits:
      - A1
      end: R17
      ugv_route:
      - R17
      - R11
      - R17
    - start: R17
      visits:
      - A52
      - A21
      - A46
      - A22
      - A30
      end: R17
      ugv_route:
      - R17
      - R14
      - R17
  U60G20-0004:
    mission_time_s: 21783.750059975
    mission_time_min: 363.0625009995833
    lower_bound_s: 21783.750059975
    status: optimal
    solver: exact
    bound_by: exact
    version: exact-4 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.1
    runtime_s: 451.245
    time_limit_s: 1200.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-25T10:17:17Z'
    plan:
    - start: R1
      visits:
      - A11
      - A14
      end: R27
      ugv_route:
      - R1
      - R21
      - R27
    - start: R27
      visits:
      - A50
      - A44
      - A41
      - A58
      - A52
      - A10
      - A45
      - A47
      - A36
      end: R27
      ugv_route:
      - R27
      - R21
      - R27
    - start: R27
      visits:
      - A12
      - A6
      - A23
      - A53
      - A15
      - A7
      - A31
      - A57
      - A59
      end: R23
      ugv_route:
      - R27
      - R24
      - R23
    - start: R23
      visits:
      - A2
      - A56
      - A18
      - A34
      - A55
      - A32
      - A13
      - A19
      end: R6
      ugv_route:
      - R23
      - R4
      - R6
    - start: R6
      visits:
      - A25
      - A43
      - A3
      - A27
      - A38
      end: R6
      ugv_route:
      - R6
      - R4
      - R6
    - start: R6
      visits:
      - A46
      - A16
      - A1
      - A0
      - A29
      - A21
      - A24
      - A54
      - A8
      end: R11
      ugv_route:
      - R6
      - R4
      - R11
    - start: R11
      visits:
      - A39
      - A20
      - A17
      - A40
      - A42
      - A9
      - A4
      - A49
      - A33
      end: R17
      ugv_route: []
    - start: R17
      visits:
      - A37
      - A26
      - A28
      - A30
      end: R17
      ugv_route: []
    - start: R17
      visits:
      - A22
      end: R17
      ugv_route: []
    - start: R17
      visits:
      - A48
      - A51
      - A35
      - A5
      end: R13
      ugv_route: []
