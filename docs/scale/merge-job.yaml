# The merge of augment-job.yaml's parts, run after that Job completed.
apiVersion: batch/v1
kind: Job
metadata:
  name: graspkit-merge
spec:
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: registry.example.com/graspkit:latest
          env:
            - {name: OUT, value: /data/runs/tabletop-augment}
          command: ["sh", "-c"]
          args:
            - graspkit merge "$OUT"/part-* --out "$OUT/merged" --overwrite
          volumeMounts:
            - {name: data, mountPath: /data}
      volumes:
        - name: data
          persistentVolumeClaim: {claimName: graspkit-data}
