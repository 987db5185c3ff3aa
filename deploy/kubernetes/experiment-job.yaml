# A sweep as a Kubernetes Indexed Job: pod I runs shard I/N of the config (N = completions = SHARDS),
# all pods writing to one ReadWriteMany volume; the last pod to finish writes summary.json there.
#   kubectl apply -f deploy/kubernetes/experiment-job.yaml
#   kubectl wait --for=condition=complete --timeout=24h job/walker-sweep
# A pod that fails or is evicted is replaced with one of the same index (backoffLimitPerIndex, from
# Kubernetes 1.29 on; older clusters: backoffLimit), which resumes that shard's runs from their files. To run another config or shard count, edit the
# config in args, and completions, parallelism and SHARDS together (the repository's tests check
# that they agree).
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: walker-runs
  labels:
    app.kubernetes.io/name: walker
spec:
  accessModes: [ReadWriteMany]
  resources:
    requests:
      storage: 1Gi
---
apiVersion: batch/v1
kind: Job
metadata:
  name: walker-sweep
  labels:
    app.kubernetes.io/name: walker
spec:
  completionMode: Indexed
  completions: 30
  parallelism: 30
  backoffLimitPerIndex: 3
  template:
    metadata:
      labels:
        app.kubernetes.io/name: walker
    spec:
      restartPolicy: Never
      # The image runs as user node (1000); the volume is made writable for its group.
      securityContext:
        runAsUser: 1000
        runAsGroup: 1000
        fsGroup: 1000
      # Time to save the current run after the SIGTERM (it takes well under a second).
      terminationGracePeriodSeconds: 30
      containers:
        - name: experiment
          image: walker-experiment:0.1.0
          imagePullPolicy: IfNotPresent
          env:
            - name: SHARDS
              value: "30"
          # JOB_COMPLETION_INDEX is set by the Job controller in every pod of an Indexed Job.
          args:
            - --config
            - thesis-30-seeds
            - --shard
            - $(JOB_COMPLETION_INDEX)/$(SHARDS)
            - --runs
            - /runs
            - --workers
            - "2"
          resources:
            requests:
              cpu: "2"
              memory: 1Gi
            limits:
              cpu: "2"
              memory: 2Gi
          volumeMounts:
            - name: runs
              mountPath: /runs
      volumes:
        - name: runs
          persistentVolumeClaim:
            claimName: walker-runs
