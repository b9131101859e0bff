# A PostgreSQL 15 for trying the scaled set-up: one replica, its data on a
# volume, and the Secret ralign-state the replicas read their --state-url
# from. In production point that Secret at your own database instead and
# leave this file out (the replicas create their tables, ralign_*, when
# missing). Change the password before applying.
apiVersion: v1
kind: Secret
metadata:
  name: ralign-state
  labels:
    app.kubernetes.io/name: ralign-postgres
type: Opaque
stringData:
  password: change-me
  url: postgresql://ralign:change-me@ralign-postgres:5432/ralign
---
apiVersion: apps/v1
kind: StatefulSet
metadata:
  name: ralign-postgres
  labels:
    app.kubernetes.io/name: ralign-postgres
spec:
  serviceName: ralign-postgres
  replicas: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: ralign-postgres
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ralign-postgres
    spec:
      automountServiceAccountToken: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 999
        runAsGroup: 999
        fsGroup: 999
        seccompProfile:
          type: RuntimeDefault
      containers:
        - name: postgres
          image: postgres:15
          imagePullPolicy: IfNotPresent
          env:
            - name: POSTGRES_USER
              value: ralign
            - name: POSTGRES_DB
              value: ralign
            - name: POSTGRES_PASSWORD
              valueFrom:
                secretKeyRef:
                  name: ralign-state
                  key: password
            - name: PGDATA
              value: /var/lib/postgresql/data/pgdata
          ports:
            - name: postgres
              containerPort: 5432
              protocol: TCP
          readinessProbe:
            exec:
              command: ["pg_isready", "-U", "ralign", "-d", "ralign"]
            periodSeconds: 5
          resources:
            requests:
              cpu: 500m
              memory: 256Mi
            limits:
              memory: 1Gi
          volumeMounts:
            - name: data
              mountPath: /var/lib/postgresql/data
          securityContext:
            allowPrivilegeEscalation: false
            capabilities:
              drop: ["ALL"]
  # About 110 bytes a node a session (its mesh and committed state) and
  # PostgreSQL's WAL.
  volumeClaimTemplates:
    - metadata:
        name: data
      spec:
        accessModes: ["ReadWriteOnce"]
        resources:
          requests:
            storage: 4Gi
---
apiVersion: v1
kind: Service
metadata:
  name: ralign-postgres
  labels:
    app.kubernetes.io/name: ralign-postgres
spec:
  selector:
    app.kubernetes.io/name: ralign-postgres
  ports:
    - name: postgres
      port: 5432
      targetPort: postgres
