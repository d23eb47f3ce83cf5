# The public kitchen (skipped with a message when ../shared/scenes is
# absent) at 128², against a path-traced reference: vpl and bdlc with and
# without VPLs where the camera looks (vpl_importance off / on; auto leaves
# it off under the clamp), at the paper's 10^6 VPLs, beside pt and bdpt.
# About 1.5 hours on 2 cores; docs/kitchen has a run's figures, and why
# its pt reference cannot rank the lightcut methods here.
scenes:
  - name: kitchen
    scene: ../../../shared/scenes/kitchen/kitchen.xml
    res: 128x128
    reference: {method: pt, spp: 16384}
runs:
  - {method: vpl, vpl_importance: "off", eye_paths: [4, 16]}
  - {method: vpl, vpl_importance: "on", eye_paths: [4, 16]}
  - {method: bdlc, vpl_importance: "off", eye_paths: [4, 16]}
  - {method: bdlc, vpl_importance: "on", eye_paths: [4, 16]}
  - {method: pt, spp: [64, 256, 1024]}
  - {method: bdpt, spp: [16, 64, 256]}
seeds: 2
