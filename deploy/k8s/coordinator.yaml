# The coordinator: builds the frame's shared data once, serves tiles to the
# workers, journals every accepted tile on its volume (a restarted pod
# resumes), and writes the frame there.
apiVersion: batch/v1
kind: Job
metadata:
  name: bdlc-coordinator
  labels: {app.kubernetes.io/name: bdlc, app.kubernetes.io/component: coordinator}
spec:
  backoffLimit: 6
  template:
    metadata:
      labels: {app.kubernetes.io/name: bdlc, app.kubernetes.io/component: coordinator}
    spec:
      restartPolicy: OnFailure
      containers:
        - name: coordinator
          image: bdlc:0.1.0
          # A restarted container resumes the journal when there is one.
          command: ["/bin/sh", "-c"]
          args:
            - >-
              resume=; [ -s /data/journal/tiles.journal ] && resume=--resume;
              exec bdlc coordinator /scene/scene.xml -c /scene/settings.yaml
              --listen 0.0.0.0:50051 --token-file /etc/bdlc/token
              --journal /data/journal $resume -o /data/frame.exr --stats /data/frame.json
          ports:
            - {name: wire, containerPort: 50051}
          readinessProbe:
            grpc: {port: 50051}
          resources:
            requests: {cpu: "2", memory: 4Gi}
          volumeMounts:
            - {name: token, mountPath: /etc/bdlc, readOnly: true}
            - {name: scene, mountPath: /scene, readOnly: true}
            - {name: data, mountPath: /data}
      securityContext: {runAsUser: 10001, fsGroup: 10001}
      volumes:
        # 0400: bdlc refuses a token file other users may read.
        - name: token
          secret: {secretName: bdlc-token, defaultMode: 0400}
        - name: scene
          configMap: {name: bdlc-scene}
        - name: data
          persistentVolumeClaim: {claimName: bdlc-frame}
---
apiVersion: v1
kind: Service
metadata:
  name: bdlc-coordinator
  labels: {app.kubernetes.io/name: bdlc}
spec:
  selector: {app.kubernetes.io/name: bdlc, app.kubernetes.io/component: coordinator}
  ports:
    - {name: wire, port: 50051, targetPort: wire}
---
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: bdlc-frame
spec:
  accessModes: [ReadWriteOnce]
  resources:
    requests: {storage: 1Gi}
