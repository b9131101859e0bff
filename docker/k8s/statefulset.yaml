# ralign-server replicas with stable names (ralign-0, ralign-1, ...), so that
# a client can come back to the replica that holds its session. Each replica
# keeps its sessions in an SQLite database on its own volume (the
# volumeClaimTemplate "state", mounted at /var/lib/ralign, the server's
# --state-dir): a replica that restarts, or is rescheduled with its volume,
# restores every session, and its clients go on where they were.
#
# Memory: the server admits a session only while its estimated bytes
# (about 0.9 KiB a node at the peak of a step; server/README.md, "Memory")
# fit under --max-memory-mb with the server's own 32 MiB and one message of
# --max-message-mb. --max-memory-mb is the container's memory limit itself,
# passed by the downward API (RALIGN_MEMORY_LIMIT_MB below), so the two can
# never disagree: a mesh that would not fit is refused with
# RESOURCE_EXHAUSTED instead of the pod being OOM-killed with every session
# on it. Size limits.memory for your meshes; the request covers 64
# NACA0012-sized sessions at rest (17 MiB + 64 x 1.7 MiB). Uploads and
# downloads go in parts of 1 MiB, so --max-message-mb needs only to hold a
# step's reply (24 bytes a node with positions). One alignment step runs on
# one thread; steps of different sessions run in parallel.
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
        # The state volume is made writable for the image's group.
        fsGroup: 10001
        fsGroupChangePolicy: OnRootMismatch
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
            - --state-dir=/var/lib/ralign
            - --max-sessions=64
            - --max-memory-mb=$(RALIGN_MEMORY_LIMIT_MB)
            - --max-message-mb=32
            - --idle-timeout=3600
            - --stream-timeout=3600
            - --keepalive-time=60
            - --keepalive-timeout=20
            - --shutdown-grace=10
          env:
            # limits.memory in MiB: --max-memory-mb is the limit itself.
            - name: RALIGN_MEMORY_LIMIT_MB
              valueFrom:
                resourceFieldRef:
                  containerName: ralign-server
                  resource: limits.memory
                  divisor: 1Mi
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
          volumeMounts:
            - name: state
              mountPath: /var/lib/ralign
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
  # One volume a replica, kept when the pod restarts or moves: about 110
  # bytes a node (0.46 MiB a NACA0012 session: its mesh and its committed
  # state), and the database's write-ahead log (up to 64 MiB after a
  # checkpoint).
  volumeClaimTemplates:
    - metadata:
        name: state
      spec:
        accessModes: ["ReadWriteOnce"]
        resources:
          requests:
            storage: 2Gi
