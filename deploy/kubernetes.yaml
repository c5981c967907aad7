# Generated from scl/microgrid.scd by
#   ied scl compose scl/microgrid.scd --format kubernetes --lan-parent eth1 -o deploy/kubernetes.yaml
# edit the SCD (or its generator) and regenerate, not this file (a test compares the two).
# The fleet of docker-compose.yml on Kubernetes with Multus: not run here (no
# cluster on these machines); docs/multi-host.md says what it needs and what breaks.
#
# - NetworkAttachmentDefinition `substation`: macvlan on each node's NIC `eth1`, which must
#   carry the substation LAN and nothing else (raw GOOSE/SV go wherever it is plugged in).
#   No IPAM: GOOSE and SV are Ethernet frames, not IP.
# - One Deployment per relay (replicas 1, Recreate) and one Pod for the grid, each with the
#   compose service's command on `net1` (the pod's second interface, from the annotation
#   k8s.v1.cni.cncf.io/networks) and NET_RAW/NET_ADMIN for its raw socket.
#   shareProcessNamespace: the pause process is PID 1 (compose's `init: true`), so SIGTERM
#   stops the IED. Status sockets are per pod (emptyDir), and the relays' readiness probe is
#   `ied status`.
# - The image: push the Dockerfile's build to a registry the nodes pull from and set it
#   here (`ied:latest` is what compose builds); the SCD and configs are the image's.
#
# The grid's compose wait (for every relay's status socket) cannot see other pods' sockets,
# so start the relays first and the grid once they are ready:
#   kubectl apply -f deploy/kubernetes.yaml -l 'app.kubernetes.io/component!=grid'
#   kubectl wait --for=condition=Ready pod -l app.kubernetes.io/component=relay --timeout=10m
#   kubectl apply -f deploy/kubernetes.yaml -l app.kubernetes.io/component=grid
#   kubectl logs -f grid
---
apiVersion: k8s.cni.cncf.io/v1
kind: NetworkAttachmentDefinition
metadata:
  name: substation
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: network
    app.kubernetes.io/instance: substation
spec:
  config: '{"cniVersion": "0.3.1", "name": "substation", "type": "macvlan", "master": "eth1", "mode":
    "bridge", "ipam": {}}'
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r12
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r12
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r12
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r12
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R12
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R12
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r21
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r21
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r21
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r21
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R21
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R21
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r15
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r15
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r15
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r15
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R15
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R15
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r51
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r51
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r51
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r51
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R51
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R51
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r23
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r23
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r23
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r23
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R23
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R23
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r32
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r32
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r32
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r32
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R32
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R32
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r24
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r24
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r24
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r24
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R24
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R24
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r42
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r42
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r42
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r42
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R42
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R42
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r25
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r25
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r25
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r25
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R25
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R25
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r52
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r52
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r52
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r52
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R52
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R52
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r34
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r34
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r34
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r34
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R34
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R34
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r43
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r43
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r43
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r43
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R43
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R43
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r45
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r45
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r45
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r45
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R45
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R45
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r54
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r54
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r54
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r54
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R54
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R54
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r47
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r47
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r47
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r47
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R47
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R47
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r74
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r74
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r74
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r74
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R74
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R74
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r49
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r49
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r49
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r49
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R49
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R49
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r94
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r94
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r94
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r94
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R94
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R94
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r56
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r56
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r56
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r56
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R56
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R56
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r65
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r65
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r65
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r65
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R65
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R65
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r611
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r611
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r611
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r611
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R611
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R611
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r116
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r116
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r116
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r116
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R116
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R116
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r612
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r612
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r612
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r612
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R612
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R612
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r126
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r126
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r126
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r126
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R126
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R126
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r613
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r613
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r613
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r613
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R613
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R613
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r136
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r136
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r136
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r136
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R136
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R136
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r78
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r78
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r78
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r78
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R78
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R78
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r87
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r87
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r87
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r87
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R87
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R87
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r79
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r79
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r79
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r79
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R79
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R79
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r97
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r97
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r97
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r97
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R97
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R97
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r910
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r910
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r910
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r910
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R910
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R910
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r109
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r109
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r109
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r109
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R109
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R109
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r914
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r914
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r914
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r914
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R914
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R914
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r149
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r149
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r149
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r149
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R149
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R149
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r1011
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r1011
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r1011
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r1011
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R1011
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R1011
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r1110
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r1110
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r1110
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r1110
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R1110
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R1110
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r1213
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r1213
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r1213
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r1213
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R1213
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R1213
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r1312
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r1312
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r1312
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r1312
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R1312
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R1312
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r1314
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r1314
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r1314
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r1314
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R1314
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R1314
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: r1413
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: relay
    app.kubernetes.io/instance: r1413
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: ied
      app.kubernetes.io/component: relay
      app.kubernetes.io/instance: r1413
  template:
    metadata:
      labels:
        app.kubernetes.io/name: ied
        app.kubernetes.io/component: relay
        app.kubernetes.io/instance: r1413
      annotations:
        k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
    spec:
      shareProcessNamespace: true
      restartPolicy: Always
      terminationGracePeriodSeconds: 5
      containers:
      - name: ied
        image: ied:latest
        imagePullPolicy: IfNotPresent
        args:
        - relay
        - --scl
        - scl/microgrid.scd
        - --ied
        - R1413
        - --iface
        - net1
        - --allow-root-namespace
        securityContext:
          capabilities:
            add:
            - NET_RAW
            - NET_ADMIN
        volumeMounts:
        - name: run
          mountPath: /run/ied
        readinessProbe:
          exec:
            command:
            - ied
            - status
            - R1413
          periodSeconds: 2
      volumes:
      - name: run
        emptyDir:
          medium: Memory
---
apiVersion: v1
kind: Pod
metadata:
  name: grid
  labels:
    app.kubernetes.io/name: ied
    app.kubernetes.io/component: grid
    app.kubernetes.io/instance: grid
  annotations:
    k8s.v1.cni.cncf.io/networks: '[{"name": "substation", "interface": "net1"}]'
spec:
  shareProcessNamespace: true
  restartPolicy: Never
  terminationGracePeriodSeconds: 5
  containers:
  - name: ied
    image: ied:latest
    imagePullPolicy: IfNotPresent
    args:
    - grid
    - --scl
    - scl/microgrid.scd
    - --iface
    - net1
    - --allow-root-namespace
    - --scenario
    - configs/scenarios/l12-pole-pole.yaml
    - --rate
    - '1000'
    securityContext:
      capabilities:
        add:
        - NET_RAW
        - NET_ADMIN
    volumeMounts:
    - name: run
      mountPath: /run/ied
  volumes:
  - name: run
    emptyDir:
      medium: Memory
