# Two Services over the same pods:
#  - "ralign" is headless: it gives every replica of the StatefulSet a stable
#    name, ralign-0.ralign.<namespace>.svc.cluster.local, ralign-1.ralign...
#    A session lives in one replica's memory, so a client that opens one keeps
#    talking to that replica by that name (docker/README.md, "Finding the
#    replica that holds a session").
#  - "ralign-any" balances connections over the ready replicas: for health
#    checks and one-shot calls that hold no session across connections.
apiVersion: v1
kind: Service
metadata:
  name: ralign
  labels:
    app.kubernetes.io/name: ralign
spec:
  clusterIP: None
  selector:
    app.kubernetes.io/name: ralign
  ports:
    - name: grpc
      port: 50051
      targetPort: grpc
      appProtocol: grpc
---
apiVersion: v1
kind: Service
metadata:
  name: ralign-any
  labels:
    app.kubernetes.io/name: ralign
spec:
  type: ClusterIP
  selector:
    app.kubernetes.io/name: ralign
  ports:
    - name: grpc
      port: 50051
      targetPort: grpc
      appProtocol: grpc
