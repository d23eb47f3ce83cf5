# The subsurface scenes (scenes/subsurface, issue 22) at 128², every method:
# the Cornell box with the Stanford bunny (from ../shared/scenes/models) in
# a milky and in a jade-like material, the milky one lit only indirectly,
# a translucent panel lit from behind,
# and two spheres about the size of their profiles' radius. References:
# two halves (pt for the directly lit boxes, bdpt for the indirectly lit
# one — 16384 spp, so that bdlc's 8e-4 is measured — and the backlit
# panel), their noise from each other. The lightcut methods at 10^5 VPLs, 2 % error, max cut
# 20000 (bdlc also with one exit per subsurface entry instead of the
# default 4); pt and bdpt over samples; two seeds. Region errors over the
# bunny: `bdlc compare --mask` with scenes/subsurface/bunny-mask.xml.
scenes:
  - name: bunny-milk
    scene: ../../scenes/subsurface/bunny-box.xml
    res: 128x128
    reference: {method: pt, spp: 8192}
  - name: bunny-jade
    scene: ../../scenes/subsurface/bunny-jade.xml
    res: 128x128
    reference: {method: pt, spp: 8192}
  - name: bunny-indirect
    scene: ../../scenes/subsurface/bunny-indirect.xml
    res: 128x128
    reference: {method: bdpt, spp: 16384}
  - name: backlit-slab
    scene: ../../scenes/subsurface/backlit-slab.xml
    res: 128x128
    reference: {method: bdpt, spp: 4096}
  - name: small-object
    scene: ../../scenes/subsurface/small-object.xml
    res: 128x128
    reference: {method: pt, spp: 8192}
runs:
  - {method: vpl, vpls: 100000, eye_paths: [4, 16]}
  - {method: bdlc, vpls: 100000, eye_paths: [4, 16]}
  - {method: bdlc, vpls: 100000, subsurface_exits: 1, eye_paths: [4, 16]}
  - {method: bdlc-kk, vpls: 100000, eye_paths: [4, 16]}
  - {method: pt, spp: [64, 256, 1024]}
  - {method: bdpt, spp: [16, 64, 256]}
seeds: 2
