# The workers: an Indexed Job of identical pods. Tiles come from leases,
# never from the index (a pod that dies loses no tile: its lease expires
# and another pod renders it). Each exits 0 when the frame is done.
apiVersion: batch/v1
kind: Job
metadata:
  name: bdlc-workers
  labels: {app.kubernetes.io/name: bdlc, app.kubernetes.io/component: worker}
spec:
  completionMode: Indexed
  completions: 8
  parallelism: 8
  backoffLimit: 24
  template:
    metadata:
      labels: {app.kubernetes.io/name: bdlc, app.kubernetes.io/component: worker}
    spec:
      restartPolicy: OnFailure
      containers:
        - name: worker
          image: bdlc:0.1.0
          command: ["bdlc-worker"]
          args: ["--coordinator", "bdlc-coordinator:50051", "--token-file", "/etc/bdlc/token",
                 "--cache", "/cache", "--give-up", "300"]
          resources:
            requests: {cpu: "8", memory: 4Gi}
          volumeMounts:
            - {name: token, mountPath: /etc/bdlc, readOnly: true}
            - {name: cache, mountPath: /cache}
      securityContext: {runAsUser: 10001, fsGroup: 10001}
      volumes:
        - name: token
          secret: {secretName: bdlc-token, defaultMode: 0400}
        - name: cache
          emptyDir: {}
