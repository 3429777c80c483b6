# A probe bake as a Kubernetes Indexed Job: 16 completions, each pod one shard of the probes.
# Kubernetes gives the pod its index in JOB_COMPLETION_INDEX but not the count, so the count is
# written in the command (--shard auto/16, the same number as `completions`). The scene, the bake
# description and its sky are on a shared volume; each pod writes its part there. When the Job is
# complete, merge (it fills probes inside geometry and writes the one-process probe file), e.g.
#   kubectl wait --for=condition=complete job/probebake-probes --timeout=24h
#   kubectl run probebake-merge --rm -i --image=probebake:latest --overrides='...' -- \
#     probebake merge /data/parts/*.part -o /data/level.json
apiVersion: batch/v1
kind: Job
metadata:
  name: probebake-probes
spec:
  completionMode: Indexed
  completions: 16
  parallelism: 16
  backoffLimitPerIndex: 2
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: probes
          image: probebake:latest
          command: ["sh", "-c"]
          args:
            - mkdir -p /data/parts &&
              probebake probes /data/level.glb --bake /data/level_bake.json -q -j 4 --shard auto/16
              -o /data/parts/$JOB_COMPLETION_INDEX.part
          resources:
            requests: {cpu: "4", memory: 4Gi}
          volumeMounts:
            - {name: data, mountPath: /data}
      volumes:
        - name: data
          persistentVolumeClaim: {claimName: probebake-data}
