# Three boxes, the project's own scenes: the diffuse Cornell box under its
# ceiling light, the same box lit only indirectly (its light turned to the
# ceiling), and a sharp-glossy box (glossy floor and back wall, rough gold
# blocks). The lightcut methods at the paper's settings (10^6 VPLs, 2 %
# error, max cut 20000) over eye paths; pt and bdpt over samples; four
# seeds. About 45 minutes on 2 cores, half of it the references (kept in
# the reference cache for later sweeps of the same build).
scenes:
  - name: cornell
    scene: ../../scenes/hard-lighting/ceiling-light.xml
    res: 128x128
    reference: {method: pt, spp: 16384}
  - name: indirect
    scene: ../../scenes/hard-lighting/indirect-light.xml
    res: 128x128
    reference: {method: bdpt, spp: 8192}
  - name: glossy
    scene: ../../scenes/boxes/glossy-box.xml
    res: 96x96
    reference: {method: pt, spp: 16384}
runs:
  - {method: vpl, eye_paths: [4, 16]}
  - {method: bdlc, eye_paths: [4, 16]}
  - {method: bdlc-kk, eye_paths: [4, 16]}
  - {method: pt, spp: [64, 256, 1024]}
  - {method: bdpt, spp: [16, 64, 256]}
seeds: 4
