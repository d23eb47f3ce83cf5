# A sweep small enough for CI (well under 2 minutes on 2 cores): the built-in
# scene at 32², every method at two budgets, two seeds each.
scenes:
  - name: builtin
    scene: ""
    res: 32x32
    reference: {method: pt, spp: 4096}
runs:
  - method: pt
    spp: [16, 64]
  - method: bdpt
    spp: [4, 16]
  - method: vpl
    vpls: 20000
    eye_paths: [4, 16]
  - method: bdlc
    vpls: 20000
    eye_paths: [4, 16]
  - method: bdlc-kk
    vpls: 20000
    eye_paths: [4, 16]
seeds: 2
