# The media scenes (scenes/media, issue 21) at 128², every method: the fog
# box lit by a spot through slats (homogeneous fog, σ_t = 1 m⁻¹, albedo
# 0.8; HG g = 0, 0.5, 0.9, and RGB extinction) and the smoke plume (a
# procedural .vol). References: bdpt, its two halves giving their own
# noise. The lightcut methods at 10^5 VPLs, 2 % error, max cut 20000; pt
# and bdpt over samples; two seeds. About 45 minutes on 2 cores.
scenes:
  - name: fog-g0
    scene: ../../scenes/media/fog-box-g0.xml
    res: 128x128
    reference: {method: bdpt, spp: 2048}
  - name: fog-g05
    scene: ../../scenes/media/fog-box-g05.xml
    res: 128x128
    reference: {method: bdpt, spp: 2048}
  - name: fog-g09
    scene: ../../scenes/media/fog-box-g09.xml
    res: 128x128
    reference: {method: bdpt, spp: 2048}
  - name: fog-rgb
    scene: ../../scenes/media/fog-box-rgb.xml
    res: 128x128
    reference: {method: bdpt, spp: 2048}
  - name: smoke
    scene: ../../scenes/media/smoke.xml
    res: 128x128
    reference: {method: bdpt, spp: 2048}
runs:
  - {method: vpl, vpls: 100000, eye_paths: [2, 8]}
  - {method: bdlc, vpls: 100000, eye_paths: [2, 8]}
  - {method: bdlc-kk, vpls: 100000, eye_paths: [2, 8]}
  - {method: pt, spp: [64, 256, 1024]}
  - {method: bdpt, spp: [16, 64, 256]}
seeds: 2
