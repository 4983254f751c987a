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
  U75G25-0001:
    mission_time_s: 22748.167862942126
    mission_time_min: 379.13613104903544
    lower_bound_s: 22088.17686750142
    status: timeout
    solver: toursplit
    bound_by: exact
    version: exact-4 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.1
    runtime_s: 1215.03
    time_limit_s: 1200.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-25T09:29:12Z'
    plan:
    - start: R18
      visits:
      - A47
      - A64
      - A59
      - A6
      - A62
      - A26
      - A66
      - A45
      - A1
      - A32
      - A12
      end: R16
      ugv_route:
      - R18
      - R0
      - R7
      - R8
      - R9
      - R10
      - R11
      - R12
      - R13
      - R14
      - R15
      - R16
    - start: R16
      visits:
      - A19
      - A43
      - A30
      - A57
      - A40
      - A33
      - A28
      - A3
      - A65
      end: R17
      ugv_route:
      - R16
      - R17
    - start: R17
      visits:
      - A22
      - A39
      - A29
      end: R17
      ugv_route:
      - R17
    - start: R17
      visits:
      - A52
      - A18
      - A0
      - A49
      - A34
      - A51
      - A70
      - A63
      end: R13
      ugv_route:
      - R17
      - R16
      - R15
      - R14
      - R13
    - start: R13
      visits:
      - A7
      - A44
      end: R11
      ugv_route:
      - R13
      - R12
      - R11
    - start: R11
      visits:
      - A50
      - A61
      - A4
      - A23
      - A71
      - A37
      - A31
      - A13
      - A41
      - A9
      end: R6
      ugv_route:
      - R11
      - R10
      - R9
      - R8
      - R7
      - R0
      - R1
      - R2
      - N3
      - R4
      - N5
      - R6
    - start: R6
      visits:
      - A42
      - A21
      - A56
      - A68
      - A58
      end: R6
      ugv_route:
      - R6
    - start: R6
      visits:
      - A24
      - A53
      - A11
      - A20
      - A35
      - A54
      end: R2
      ugv_route:
      - R6
      - N5
      - R4
      - N3
      - R2
    - start: R2
      visits:
      - A67
      - A69
      - A46
      - A2
      - A48
      - A38
      end: R27
      ugv_route:
      - R2
      - R1
      - R0
      - R18
      - R19
      - R20
      - R21
      - R22
      - R23
      - R24
      - R25
      - N26
      - R27
    - start: R27
      visits:
      - A36
      - A16
      - A5
      - A27
      end: R27
      ugv_route:
      - R27
    - start: R27
      visits:
      - A60
      - A10
      - A17
      - A73
      - A74
      - A8
      - A14
      end: R21
      ugv_route:
      - R27
      - N26
      - R25
      - R24
      - R23
      - R22
      - R21
    - start: R21
      visits:
      - A55
      - A25
      - A15
      - A72
      end: R23
      ugv_route:
      - R21
      - R22
      - R23
  U75G25-0002:
    mission_time_s: 25635.0984245157
    mission_time_min: 427.25164040859505
    lower_bound_s: 25261.190183820734
    status: timeout
    solver: toursplit
    bound_by: exact
    version: exact-4 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.1
    runtime_s: 1207.61
    time_limit_s: 1200.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-25T09:49:27Z'
    plan:
    - start: R11
      visits:
      - A12
      - A68
      - A16
      - A7
      - A30
      - A21
      end: R17
      ugv_route:
      - R11
      - R12
      - R13
      - R14
      - R15
      - R16
      - R17
    - start: R17
      visits:
      - A27
      - A20
      end: R17
      ugv_route:
      - R17
    - start: R17
      visits:
      - A58
      - A74
      - A18
      - A63
      - A13
      end: R17
      ugv_route:
      - R17
    - start: R17
      visits:
      - A32
      - A19
      - A67
      - A64
      - A23
      end: R16
      ugv_route:
      - R17
      - R16
    - start: R16
      visits:
      - A26
      - A41
      - A65
      - A6
      - A29
      - A45
      - A22
      - A1
      - A69
      - A71
      end: R9
      ugv_route:
      - R16
      - R15
      - R14
      - R13
      - R12
      - R11
      - N10
      - R9
    - start: R9
      visits:
      - A10
      - A37
      - A46
      - A57
      - A33
      - A72
      - A51
      - A52
      end: R6
      ugv_route:
      - R9
      - R8
      - N7
      - R0
      - R1
      - R2
      - R3
      - R4
      - R5
      - R6
    - start: R6
      visits:
      - A60
      - A9
      - A66
      end: R6
      ugv_route:
      - R6
    - start: R6
      visits:
      - A24
      - A5
      - A0
      - A39
      - A73
      - A62
      end: R4
      ugv_route:
      - R6
      - R5
      - R4
    - start: R4
      visits:
      - A56
      - A44
      - A4
      - A43
      - A40
      - A34
      - A15
      - A14
      - A47
      end: R21
      ugv_route:
      - R4
      - R3
      - R2
      - R1
      - R0
      - R18
      - R19
      - R20
      - R21
    - start: R21
      visits:
      - A8
      - A2
      - A50
      - A11
      - A53
      - A42
      - A36
      end: R27
      ugv_route:
      - R21
      - N22
      - R23
      - R24
      - R25
      - R26
      - R27
    - start: R27
      visits:
      - A59
      end: R27
      ugv_route:
      - R27
    - start: R27
      visits:
      - A31
      - A25
      - A17
      end: R27
      ugv_route:
      - R27
    - start: R27
      visits:
      - A54
      - A55
      - A38
      - A3
      - A28
      - A49
      - A70
      - A48
      - A35
      - A61
      end: R25
      ugv_route:
      - R27
      - R26
      - R25
  U75G25-0003:
    mission_time_s: 24959.067670193195
    mission_time_min: 415.9844611698866
    lower_bound_s: 24959.067670193195
    status: optimal
    solver: exact
    bound_by: exact
    version: exact-4 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.1
    runtime_s: 287.12
    time_limit_s: 1200.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-25T10:09:54Z'
    plan:
    - start: R27
      visits:
      - A53
      - A69
      - A48
      - A55
      - A12
      end: R27
      ugv_route: []
    - start: R27
      visits:
      - A29
      - A72
      - A39
      - A40
      - A17
      end: R27
      ugv_route: []
    - start: R27
      visits:
      - A5
      - A38
      - A60
      - A67
      - A10
      end: R25
      ugv_route:
      - R27
      - R26
      - R25
    - start: R25
      visits:
      - A74
      - A54
      - A31
      - A41
      - A43
      - A23
      - A59
      - A47
      - A49
      - A52
      end: R22
      ugv_route:
      - R25
      - R23
      - R22
    - start: R22
      visits:
      - A71
      - A9
      - A3
      - A73
      - A32
      - A63
      end: R4
      ugv_route:
      - R22
      - R18
      - R0
      - R4
    - start: R4
      visits:
      - A8
      - A0
      - A27
      - A57
      - A68
      - A44
      end: R6
      ugv_route:
      - R4
      - R18
      - R6
    - start: R6
      visits:
      - A58
      - A26
      - A51
      - A6
      - A66
      end: R4
      ugv_route:
      - R6
      - R1
      - R4
    - start: R4
      visits:
      - A34
      - A36
      - A2
      - A42
      - A30
      - A65
      - A37
      - A4
      end: R9
      ugv_route:
      - R4
      - R7
      - R9
    - start: R9
      visits:
      - A70
      - A24
      - A33
      - A22
      end: R12
      ugv_route: []
    - start: R12
      visits:
      - A14
      - A1
      - A61
      - A50
      - A62
      - A11
      - A64
      end: R17
      ugv_route:
      - R12
      - R11
      - R17
    - start: R17
      visits:
      - A16
      - A15
      - A20
      - A35
      - A25
      end: R17
      ugv_route:
      - R17
      - R12
      - R17
    - start: R17
      visits:
      - A45
      - A19
      - A7
      - A13
      - A18
      - A28
      - A46
      - A56
      - A21
      end: R14
      ugv_route:
      - R17
      - R10
      - R14
  U75G25-0004:
    mission_time_s: 24977.767537248674
    mission_time_min: 416.2961256208112
    lower_bound_s: 24522.566695752084
    status: timeout
    solver: toursplit
    bound_by: exact
    version: exact-4 (coroute 0.1.0)
    backends: ortools 9.15.6755 (SCIP), highspy 1.16.1
    runtime_s: 1200.213
    time_limit_s: 1200.0
    machine: vm (x86_64, CPython 3.11.7)
    date: '2026-12-25T10:14:41Z'
    plan:
    - start: R8
      visits:
      - A17
      - A44
      - A7
      - A31
      - A0
      - A39
      - A51
      - A13
      - A21
      end: R27
      ugv_route:
      - R8
      - N7
      - R0
      - R18
      - R19
      - R20
      - R21
      - R22
      - R23
      - R24
      - R25
      - R26
      - R27
    - start: R27
      visits:
      - A45
      - A38
      - A37
      - A27
      - A49
      end: R27
      ugv_route:
      - R27
    - start: R27
      visits:
      - A40
      - A35
      - A65
      - A67
      - A46
      - A15
      end: R27
      ugv_route:
      - R27
    - start: R27
      visits:
      - A52
      - A60
      - A72
      - A26
      - A64
      end: R22
      ugv_route:
      - R27
      - R26
      - R25
      - R24
      - R23
      - R22
    - start: R22
      visits:
      - A59
      - A55
      - A29
      - A62
      - A5
      - A1
      - A22
      - A25
      - A28
      end: R6
      ugv_route:
      - R22
      - R21
      - R20
      - R19
      - R18
      - R0
      - N1
      - R2
      - R3
      - R4
      - R5
      - R6
    - start: R6
      visits:
      - A20
      - A33
      - A53
      - A50
      - A41
      end: R6
      ugv_route:
      - R6
    - start: R6
      visits:
      - A68
      - A11
      - A69
      - A23
      - A3
      - A30
      end: R6
      ugv_route:
      - R6
    - start: R6
      visits:
      - A70
      - A34
      - A9
      - A14
      - A61
      end: R4
      ugv_route:
      - R6
      - R5
      - R4
    - start: R4
      visits:
      - A16
      - A57
      - A63
      - A19
      - A10
      - A2
      - A36
      - A12
      end: R9
      ugv_route:
      - R4
      - R3
      - R2
      - N1
      - R0
      - N7
      - R8
      - R9
      - R10
      - R9
    - start: R9
      visits:
      - A6
      end: R9
      ugv_route:
      - R9
    - start: R9
      visits:
      - A8
      - A42
      - A47
      - A32
      - A73
      - A74
      - A24
      - A71
      end: R17
      ugv_route:
      - R9
      - R10
      - R11
      - R12
      - R13
      - R14
      - R15
      - N16
      - R17
    - start: R17
      visits:
      - A43
      - A48
      - A58
      - A54
      - A4
      - A18
      - A56
      - A66
      end: R15
      ugv_route:
      - R17
      - N16
      - R15
