# Fast look at a scene: few samples, short paths.
method: pt
spp: 16
max_depth: 6
