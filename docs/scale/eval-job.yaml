# A Kubernetes Indexed Job for graspkit eval: one shard per completion index, each writing
# its part; eval-merge-job.yaml merges them once this Job has completed.
apiVersion: batch/v1
kind: Job
metadata:
  name: graspkit-eval
spec:
  completionMode: Indexed
  completions: 10
  parallelism: 10
  backoffLimitPerIndex: 2   # Kubernetes 1.28+; a retried index rewrites its own part (--overwrite)
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: eval
          image: registry.example.com/graspkit:latest
          resources:
            requests: {cpu: "2", memory: 8Gi}
          env:
            - {name: GT, value: /data/datasets/val2017/annotations/instances_val2017.json}
            - {name: DET, value: /data/runs/model-a/detections.json}
            - {name: OUT, value: /data/runs/model-a/eval}
            - {name: SHARDS, value: "10"}
          command: ["sh", "-c"]
          args:
            - >-
              mkdir -p "$OUT" && graspkit eval --gt "$GT" --det "$DET" --metric coco --threads 2
              --shard "auto/$SHARDS" --partial "$OUT/part-$JOB_COMPLETION_INDEX.json" --overwrite
          volumeMounts:
            - {name: data, mountPath: /data}
      volumes:
        - name: data
          persistentVolumeClaim: {claimName: graspkit-data}
