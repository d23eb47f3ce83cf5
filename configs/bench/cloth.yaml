# The cloth slab (scenes/media/cloth.xml, issue 21) with every method, at
# 64²: its lightcut frames reach the maximum cut on most pixels (the
# cluster bound takes transmittance as 1 while the fibers pass ~none of
# it), so a 128² frame of bdlc takes over 20 minutes here. The lightcut
# methods at 10^5 VPLs, 2 % error, max cut 20000, 4 eye paths; pt and bdpt
# over samples; one seed. The reference is bdpt in two halves of 256 spp
# (its noise is a tenth of bdlc's relMSE, not of bdpt's own, whose rows it
# refuses). About 30 minutes on 2 cores.
scenes:
  - name: cloth
    scene: ../../scenes/media/cloth.xml
    res: 64x64
    reference: {method: bdpt, spp: 512}
runs:
  - {method: vpl, vpls: 100000, eye_paths: [4]}
  - {method: bdlc, vpls: 100000, eye_paths: [4]}
  - {method: bdlc-kk, vpls: 100000, eye_paths: [4]}
  - {method: pt, spp: [64, 256]}
  - {method: bdpt, spp: [16, 64]}
seeds: 1
