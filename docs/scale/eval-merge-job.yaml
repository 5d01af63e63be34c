# The merge of eval-job.yaml's parts, run after that Job completed.
apiVersion: batch/v1
kind: Job
metadata:
  name: graspkit-eval-merge
spec:
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: registry.example.com/graspkit:latest
          env:
            - {name: OUT, value: /data/runs/model-a/eval}
          command: ["sh", "-c"]
          args:
            - graspkit merge "$OUT"/part-*.json --out "$OUT/report.json" --overwrite
          volumeMounts:
            - {name: data, mountPath: /data}
      volumes:
        - name: data
          persistentVolumeClaim: {claimName: graspkit-data}
