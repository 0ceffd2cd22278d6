# A video rendered by a Kubernetes Indexed Job: pod k (JOB_COMPLETION_INDEX, from 0) renders
# shard k+1 of 4 into a volume the pods share; a second Job joins the chunks. The image is
# your project's (Node 20, Chromium, `npm ci` done): see docs/sharding.md.
# Run: kubectl apply -f k8s-render-job.yaml; kubectl wait --for=condition=complete job/raylab-render;
# then the join Job below. Every pod's log shows its frames done and an ETA.
apiVersion: batch/v1
kind: Job
metadata:
  name: raylab-render
spec:
  completionMode: Indexed
  completions: 4
  parallelism: 4
  backoffLimitPerIndex: 1
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: shard
          image: registry.example.com/my-scenes:latest
          workingDir: /app
          env:
            - name: SHARDS
              value: "4"
          command: ["bash", "-c"]
          args:
            - |
              set -euo pipefail
              # shard: one of SHARDS, from JOB_COMPLETION_INDEX
              npx raylab render scenes/scene.glsl --size 1280x720 --fps 30 --frames 0:120 \
                --shard "$((JOB_COMPLETION_INDEX + 1))/$SHARDS" -o "/out/chunks/part-$JOB_COMPLETION_INDEX.webm"
          resources:
            requests: { cpu: "2", memory: 4Gi }
          volumeMounts:
            - { name: out, mountPath: /out }
      volumes:
        - name: out
          persistentVolumeClaim: { claimName: raylab-out } # ReadWriteMany
---
apiVersion: batch/v1
kind: Job
metadata:
  name: raylab-join
spec:
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: join
          image: registry.example.com/my-scenes:latest
          workingDir: /app
          command: ["bash", "-c"]
          args:
            - |
              set -euo pipefail
              # join: the chunks, without encoding again
              npx raylab render --join /out/chunks -o /out/scene.webm
          volumeMounts:
            - { name: out, mountPath: /out }
      volumes:
        - name: out
          persistentVolumeClaim: { claimName: raylab-out }
