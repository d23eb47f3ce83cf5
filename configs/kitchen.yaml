# The public kitchen (../shared/scenes/kitchen: Mitsuba 0.6, ~1 M triangles,
# bitmaps, a masked blind, sunsky at 9 AM through the windows) at the
# paper's settings (Walter, Khungurn & Bala 2012, §7): 512², 1 M VPLs, 64 eye
# paths per pixel, 2 % lightcut error, maximum cut 20000, automatic clamp.
#   bdlc render ../shared/scenes/kitchen/kitchen.xml -c configs/kitchen.yaml
# VPLs where the camera looks (vpl_importance: auto) turn on here: most
# light paths end on the house's outer walls.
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
