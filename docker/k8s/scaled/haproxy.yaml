# HAProxy in front of the replicas: the one address clients use
# (ralign:50051), routing each session's calls to one replica by a
# consistent hash of the x-ralign-session header (docker/haproxy.cfg has
# the same rules with fixed replicas, for compose). The replicas are found
# by DNS on the headless Service ralign-replicas: up to 16 slots, filled
# and emptied as pods come and go.
apiVersion: v1
kind: ConfigMap
metadata:
  name: ralign-haproxy
  labels:
    app.kubernetes.io/name: ralign-haproxy
data:
  haproxy.cfg: |
    global
      maxconn 4096
    resolvers cluster
      parse-resolv-conf
      hold valid 5s
    defaults
      mode http
      log stdout format raw local0 warning
      timeout connect 1s
      timeout client 1h
      timeout server 1h
      timeout tunnel 1h
      retries 3
      option redispatch 1
      retry-on conn-failure
    frontend grpc
      bind :50051 proto h2
      default_backend replicas
    backend replicas
      balance hdr(x-ralign-session)
      hash-type consistent
      option httpchk GET /healthz
      http-check expect status 200
      default-server proto h2 check inter 500ms fall 2 rise 2 init-addr none resolvers cluster
      server-template r 16 "ralign-replicas.${POD_NAMESPACE}.svc.cluster.local:50051" check port 9464 check-proto h1
    listen stats
      bind :8404
      stats enable
      stats uri /
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: ralign-haproxy
  labels:
    app.kubernetes.io/name: ralign-haproxy
spec:
  # One proxy is enough for a 2-core node; more are fine, the hash is the
  # same in each.
  replicas: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: ralign-haproxy
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ralign-haproxy
    spec:
      automountServiceAccountToken: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 99
        seccompProfile:
          type: RuntimeDefault
      containers:
        - name: haproxy
          # Debian 12's haproxy 2.6, or the official image of that version.
          image: haproxy:2.6
          imagePullPolicy: IfNotPresent
          args: ["-f", "/etc/haproxy/haproxy.cfg", "-db"]
          env:
            - name: POD_NAMESPACE
              valueFrom:
                fieldRef:
                  fieldPath: metadata.namespace
          ports:
            - name: grpc
              containerPort: 50051
              protocol: TCP
            - name: stats
              containerPort: 8404
              protocol: TCP
          readinessProbe:
            tcpSocket:
              port: grpc
            periodSeconds: 5
          resources:
            requests:
              cpu: 100m
              memory: 64Mi
            limits:
              memory: 256Mi
          volumeMounts:
            - name: config
              mountPath: /etc/haproxy
              readOnly: true
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
      volumes:
        - name: config
          configMap:
            name: ralign-haproxy
---
# What clients connect to: one address for every session.
apiVersion: v1
kind: Service
metadata:
  name: ralign
  labels:
    app.kubernetes.io/name: ralign-haproxy
spec:
  type: ClusterIP
  selector:
    app.kubernetes.io/name: ralign-haproxy
  ports:
    - name: grpc
      port: 50051
      targetPort: grpc
      appProtocol: grpc
