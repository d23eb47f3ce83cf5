# The public kitchen (../shared/scenes/kitchen: Mitsuba 0.6, ~1 M triangles,
# bitmaps, a masked blind, sunsky at 9 AM through the windows) at the
# paper's settings (Walter, Khungurn & Bala 2012, §7): 512², 1 M VPLs, 64 eye
# paths per pixel, 2 % lightcut error, maximum cut 20000, automatic clamp.
#   bdlc render ../shared/scenes/kitchen/kitchen.xml -c configs/kitchen.yaml
# VPLs where the camera looks stay off (auto, under the clamp): measured
# here, they gave the same noise for 45 s more of VPL pass (docs/kitchen).
# Clusters of sky and sun VPLs within 30° of each other are estimated by
# each VPS's own representative instead of refined (infinite_leaf,
# render_settings.h): the walls hide most of the sky, which its bounds
# cannot know. At 128² and 16 eye paths it made the pixel pass 2.3× faster
# for a relMSE change of 0.005 (docs/kitchen).
method: bdlc
width: 512
height: 512
vpls: 1000000
eye_paths: 64
error: 0.02
max_cut: 20000
clamp: auto
c_d: 1
cut: pixel
vpl_importance: auto
infinite_leaf: 30
