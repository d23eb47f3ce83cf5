# A fast look with the VPL method: fewer VPLs and eye paths, looser cuts.
method: vpl
vpls: 100000
eye_paths: 8
error: 0.05
max_cut: 2000
