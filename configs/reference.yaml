# Unbiased reference for error measurements (bdlc compare): many samples,
# unbounded paths (the scene's own max_depth still applies unless set here).
method: pt
spp: 4096
rr_depth: 8
