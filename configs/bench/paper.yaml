# The paper-analog sweep: the built-in scene (sharp Ward gloss) at 256², the
# lightcut methods at the paper's settings (configs/paper.yaml: 10^6 VPLs,
# 2 % error, max cut 20000) over eye paths, pt and bdpt over samples, four
# seeds each. About an hour on 2 cores, of which the reference takes 45 min.
scenes:
  - name: builtin
    scene: ""
    res: 256x256
    reference: {method: pt, spp: 16384}
runs:
  - {method: vpl, vpls: 1000000, error: 0.02, max_cut: 20000, eye_paths: [16, 64]}
  - {method: bdlc, vpls: 1000000, error: 0.02, max_cut: 20000, eye_paths: [16, 64]}
  - {method: bdlc-kk, vpls: 1000000, error: 0.02, max_cut: 20000, eye_paths: [16, 64]}
  - {method: pt, spp: [64, 256, 1024]}
  - {method: bdpt, spp: [16, 64, 256]}
seeds: 4
