# The experiment CLI in a container, for the Indexed Job (experiment-job.yaml): Node and the
# repository's sources, no browser. Build from the repository's root:
#   docker build -f deploy/kubernetes/Dockerfile -t walker-experiment:0.1.0 .
# Runs `npm run experiment`'s program as the container's own process (PID 1 is node, which saves a
# run's progress on the SIGTERM that Kubernetes sends before it stops a pod); arguments are the
# experiment's (--config NAME --shard I/N --runs DIR …).
FROM node:20-bookworm-slim
WORKDIR /walker
COPY package.json package-lock.json ./
# Dev dependencies too: tsx runs the TypeScript sources. No browser is downloaded (playwright-core fetches none).
RUN npm ci --no-audit --no-fund && npm cache clean --force
COPY tsconfig.json ./
COPY src ./src
COPY workers ./workers
USER node
ENTRYPOINT ["node", "--import", "tsx", "src/cli/experiment.ts"]
CMD ["--list"]
