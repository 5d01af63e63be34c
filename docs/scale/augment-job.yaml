# A Kubernetes Indexed Job for graspkit augment: one shard per completion index.
# Kubernetes gives each pod JOB_COMPLETION_INDEX; the count is given with --shard auto/N
# and must equal `completions`. The parts go to a shared volume; merge-job.yaml merges
# them once this Job has completed (kubectl wait --for=condition=complete job/graspkit-augment).
apiVersion: batch/v1
kind: Job
metadata:
  name: graspkit-augment
spec:
  completionMode: Indexed
  completions: 4
  parallelism: 4
  backoffLimitPerIndex: 2   # Kubernetes 1.28+; a retried index rewrites its own part (--overwrite)
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: augment
          image: registry.example.com/graspkit:latest
          resources:
            requests: {cpu: "2", memory: 4Gi}
          env:
            - {name: SRC, value: /data/datasets/tabletop/labelme}
            - {name: CONFIG, value: /data/configs/sorting_paper.yaml}
            - {name: OUT, value: /data/runs/tabletop-augment}
            - {name: SHARDS, value: "4"}
          command: ["sh", "-c"]
          args:
            - >-
              graspkit augment "$SRC" "$OUT/part-$JOB_COMPLETION_INDEX" --config "$CONFIG" --seed 7 --copies 4
              --to coco --threads 2 --shard "auto/$SHARDS" --overwrite --quiet
          volumeMounts:
            - {name: data, mountPath: /data}
      volumes:
        - name: data
          persistentVolumeClaim: {claimName: graspkit-data}
