# The frame's token. Replace the value, or make it from random bytes:
#   kubectl create secret generic bdlc-token --from-literal=token=$(head -c 32 /dev/urandom | od -An -tx1 | tr -d ' \n')
apiVersion: v1
kind: Secret
metadata:
  name: bdlc-token
type: Opaque
stringData:
  token: replace-me-with-a-random-token
