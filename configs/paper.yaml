# The settings of Walter, Khungurn & Bala 2012 (§7): 1 M VPLs, 64 eye paths
# per pixel, 2 % lightcut error, maximum cut 20000, C_clamp = L_a / (800 I_avg),
# C_D = 1. Image size comes from the scene (512×512 for the built-in one).
method: vpl
vpls: 1000000
eye_paths: 64
error: 0.02
max_cut: 20000
clamp: auto
c_d: 1
cut: pixel   # one multidimensional cut per pixel over (gather tree x light tree), §5
