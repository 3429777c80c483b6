# An SH batch as a Kubernetes Indexed Job: 16 completions, each pod one shard. Kubernetes gives the
# pod its index in JOB_COMPLETION_INDEX but not the count, so the count is written in the command
# (--shard auto/16, the same number as `completions`). The maps and the list (maps.txt) are on a
# shared volume; each pod writes its part there. When the Job is complete, run the merge, e.g.
#   kubectl wait --for=condition=complete job/probebake-sh --timeout=24h
#   kubectl run probebake-merge --rm -i --image=probebake:latest --overrides='...' -- \
#     probebake merge /data/parts/*.part -o /data/sh.jsonl
apiVersion: batch/v1
kind: Job
metadata:
  name: probebake-sh
spec:
  completionMode: Indexed
  completions: 16
  parallelism: 16
  backoffLimitPerIndex: 2
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: sh
          image: probebake:latest
          command: ["sh", "-c"]
          args:
            - mkdir -p /data/parts &&
              probebake sh @/data/maps.txt --json -q --shard auto/16 -o /data/parts/$JOB_COMPLETION_INDEX.part
          resources:
            requests: {cpu: "2", memory: 2Gi}
          volumeMounts:
            - {name: data, mountPath: /data}
      volumes:
        - name: data
          persistentVolumeClaim: {claimName: probebake-data}
