# Two public scenes from ../shared/scenes (skipped with a message when that
# folder is absent): the classic Cornell box with its light turned to the
# ceiling (lit indirectly), and the envmap-lit material preview. 128², every
# method, four seeds; references from bdpt (the box) and pt (the preview).
scenes:
  - name: cbox
    scene: ../../../shared/scenes/cbox-mitsuba06/cbox.xml
    res: 128x128
    reference: {method: bdpt, spp: 8192}
  - name: matpreview
    scene: ../../../shared/scenes/matpreview/matpreview.xml
    res: 128x128
    reference: {method: pt, spp: 32768}
runs:
  - {method: vpl, eye_paths: [16, 64]}
  - {method: bdlc, eye_paths: [16, 64]}
  - {method: bdlc-kk, eye_paths: [16, 64]}
  - {method: pt, spp: [64, 256, 1024]}
  - {method: bdpt, spp: [16, 64, 256]}
seeds: 4
