# ralign-server replicas that share one PostgreSQL store (--state-url): a
# Deployment, since no replica owns a volume any more. Any replica serves
# any session: HAProxy (haproxy.yaml) sends every call of a session to one
# replica by its x-ralign-session header, and when that replica goes away
# the next one the hash gives takes the session over from the store, with
# its windows and commits (docs/scale-out.md). Scale with
# `kubectl scale deployment/ralign-replica --replicas=N`: sessions of a
# removed replica are taken over by the others at their next call.
#
# The store's URL comes from the Secret ralign-state (key url), e.g.
#   kubectl create secret generic ralign-state \
#     --from-literal=url='postgresql://ralign:PASSWORD@db.example:5432/ralign'
# postgres.yaml runs a PostgreSQL for trying it, with a Secret to match.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: ralign-replica
  labels:
    app.kubernetes.io/name: ralign-replica
spec:
  replicas: 3
  selector:
    matchLabels:
      app.kubernetes.io/name: ralign-replica
  strategy:
    type: RollingUpdate
    rollingUpdate:
      maxUnavailable: 1
      maxSurge: 1
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ralign-replica
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/port: "9464"
        prometheus.io/path: /metrics
    spec:
      # --shutdown-grace (10 s) and a margin: on SIGTERM /healthz and gRPC
      # health answer draining, HAProxy takes the replica out, steps in
      # flight finish, new ones are refused with UNAVAILABLE (the clients
      # retry, and reach the replica that takes the session over).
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
          image: ralign:latest
          imagePullPolicy: IfNotPresent
          args:
            - --listen=0.0.0.0:50051
            - --metrics-listen=0.0.0.0:9464
            - --log-level=info
            - --max-sessions=64
            - --max-memory-mb=$(RALIGN_MEMORY_LIMIT_MB)
            - --max-message-mb=32
            - --idle-timeout=3600
            - --stream-timeout=3600
            - --shutdown-grace=10
          env:
            # --state-url's value, read from the environment so that the
            # password stays out of the pod's command line.
            - name: RALIGN_STATE_URL
              valueFrom:
                secretKeyRef:
                  name: ralign-state
                  key: url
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
            - name: metrics
              containerPort: 9464
              protocol: TCP
          startupProbe:
            grpc:
              port: 50051
            periodSeconds: 2
            failureThreshold: 30
          readinessProbe:
            httpGet:
              path: /healthz
              port: metrics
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
---
# Headless: its DNS name lists every ready replica, which HAProxy's
# server-template resolves (haproxy.yaml).
apiVersion: v1
kind: Service
metadata:
  name: ralign-replicas
  labels:
    app.kubernetes.io/name: ralign-replica
spec:
  clusterIP: None
  selector:
    app.kubernetes.io/name: ralign-replica
  ports:
    - name: grpc
      port: 50051
      targetPort: grpc
      appProtocol: grpc
    - name: metrics
      port: 9464
      targetPort: metrics
