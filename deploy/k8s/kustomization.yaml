# kubectl apply -k deploy/k8s   (after: kubectl create configmap bdlc-scene
#   --from-file=scene.xml=SCENE.xml --from-file=settings.yaml=CONFIG.yaml)
resources:
  - token-secret.yaml
  - coordinator.yaml
  - workers.yaml
