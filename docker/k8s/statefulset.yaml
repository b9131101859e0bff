# ralign-server replicas with stable names (ralign-0, ralign-1, ...), so that
# a client can come back to the replica that holds its session. Sessions are
# held in memory only: no volume, and a replica that restarts has lost its
# sessions (clients see NOT_FOUND and open a new one).
#
# Resources, measured on the release build (docker/README.md, "Figures"):
# the server idles at 17 MiB RSS and one session on the paper's NACA0012
# grid (4,316 nodes, tracked through the 61-step pitching motion) adds
# 1.3-1.7 MiB (8 sessions: 30 MiB); a 67,445-node mesh adds about 0.6 KiB a
# node. The request covers --max-sessions 64 NACA0012-sized sessions
# (17 + 64 x 1.7 = 126 MiB); the limit leaves room for a few meshes of
# ~100k nodes and the messages that carry them. Size both for your meshes:
# about 17 MiB + sessions x 0.6 KiB x nodes. One alignment step runs on one
# thread; steps of different sessions run in parallel.
apiVersion: apps/v1
kind: StatefulSet
metadata:
  name: ralign
  labels:
    app.kubernetes.io/name: ralign
spec:
  serviceName: ralign
  replicas: 3
  podManagementPolicy: Parallel
  selector:
    matchLabels:
      app.kubernetes.io/name: ralign
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ralign
    spec:
      # The server's --shutdown-grace (10 s) plus a margin: on SIGTERM health
      # turns NOT_SERVING (the readiness probe takes the pod out of the
      # Services), running steps finish, and the server exits 0.
      terminationGracePeriodSeconds: 30
      automountServiceAccountToken: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      containers:
        - name: ralign-server
          # Built from docker/Dockerfile and pushed to your registry.
          image: ralign:latest
          imagePullPolicy: IfNotPresent
          args:
            - --listen=0.0.0.0:50051
            - --log-level=info
            - --max-sessions=64
            - --max-message-mb=256
            - --idle-timeout=3600
            - --shutdown-grace=10
          ports:
            - name: grpc
              containerPort: 50051
              protocol: TCP
          # Native gRPC probes (Kubernetes 1.24+) on grpc.health.v1.Health,
          # the whole server (service ""): SERVING until SIGTERM. They speak
          # plaintext only: with --tls-cert/--tls-key, add
          # --health-listen=0.0.0.0:50052 and probe port 50052 (which then
          # answers health checks only).
          startupProbe:
            grpc:
              port: 50051
            periodSeconds: 2
            failureThreshold: 30
          readinessProbe:
            grpc:
              port: 50051
            periodSeconds: 5
            timeoutSeconds: 3
            failureThreshold: 2
          livenessProbe:
            grpc:
              port: 50051
            periodSeconds: 10
            timeoutSeconds: 5
            failureThreshold: 3
          resources:
            requests:
              cpu: "1"
              memory: 128Mi
            limits:
              memory: 512Mi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
