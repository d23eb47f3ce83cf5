# The `bdlc-worker` executable arrives with the distributed renderer; until
# then tiles are rendered in-process by `bdlc render`.
